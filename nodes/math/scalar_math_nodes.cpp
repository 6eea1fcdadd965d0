// Scalar arithmetic. A non-finite result (division by zero, sqrt of a negative) is
// replaced by 0 and flagged as the node's problem, so one bad sample cannot poison
// everything downstream.
#include "nodes/basic/basic_nodes.h"

#include "graph/node_spec.h"

#include <cmath>
#include <numbers>

namespace kg::nodes {
namespace {

enum class BinaryOp { Add, Subtract, Multiply, Divide, Min, Max, Power, Atan2, Modulo };
constexpr EnumName<BinaryOp> kBinaryOps[] = {
    {BinaryOp::Add, "add"}, {BinaryOp::Subtract, "subtract"}, {BinaryOp::Multiply, "multiply"},
    {BinaryOp::Divide, "divide"}, {BinaryOp::Min, "min"}, {BinaryOp::Max, "max"},
    {BinaryOp::Power, "power"}, {BinaryOp::Atan2, "atan2"}, {BinaryOp::Modulo, "modulo"}};

enum class UnaryOp { Negate, Abs, Sqrt, Sin, Cos, Tan, DegToRad, RadToDeg, Floor, Sign };
constexpr EnumName<UnaryOp> kUnaryOps[] = {
    {UnaryOp::Negate, "negate"}, {UnaryOp::Abs, "abs"}, {UnaryOp::Sqrt, "sqrt"}, {UnaryOp::Sin, "sin"},
    {UnaryOp::Cos, "cos"}, {UnaryOp::Tan, "tan"}, {UnaryOp::DegToRad, "deg_to_rad"},
    {UnaryOp::RadToDeg, "rad_to_deg"}, {UnaryOp::Floor, "floor"}, {UnaryOp::Sign, "sign"}};

template <typename N>
class Finite : public SpecNode<N> {
protected:
    double guard(double y) noexcept
    {
        if (std::isfinite(y)) {
            this->clearProblem();
            return y;
        }
        this->reportProblem("non-finite result replaced by 0");
        return 0.0;
    }
};

class BinaryNode final : public Finite<BinaryNode> {
public:
    struct In { enum { a, b }; };
    static NodeSpec<BinaryNode> spec()
    {
        return NodeSpec<BinaryNode>("math.scalar", "Math", "Math",
                                    "out = a <op> b. atan2 is atan2(a, b) in radians; modulo is fmod.")
            .in<Scalar>(In::a, "a")
            .in<Scalar>(In::b, "b")
            .out<Scalar>(0, "out")
            .choice("op", &BinaryNode::op_, kBinaryOps, BinaryOp::Add, "The operation.")
            .scalar("a", nullptr, 0.0, {}, {}, "a while its input is not connected.")
            .scalar("b", nullptr, 0.0, {}, {}, "b while its input is not connected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const double a = io.input<Scalar>(In::a), b = io.input<Scalar>(In::b);
        double y = 0.0;
        switch (op_) {
        case BinaryOp::Add: y = a + b; break;
        case BinaryOp::Subtract: y = a - b; break;
        case BinaryOp::Multiply: y = a * b; break;
        case BinaryOp::Divide: y = a / b; break;
        case BinaryOp::Min: y = std::min(a, b); break;
        case BinaryOp::Max: y = std::max(a, b); break;
        case BinaryOp::Power: y = std::pow(a, b); break;
        case BinaryOp::Atan2: y = std::atan2(a, b); break;
        case BinaryOp::Modulo: y = std::fmod(a, b); break;
        }
        io.output<Scalar>(0) = guard(y);
    }

private:
    BinaryOp op_ = BinaryOp::Add;
};

class UnaryNode final : public Finite<UnaryNode> {
public:
    static NodeSpec<UnaryNode> spec()
    {
        return NodeSpec<UnaryNode>("math.unary", "Math (unary)", "Math", "out = op(x). Trigonometry in radians.")
            .in<Scalar>(0, "x")
            .out<Scalar>(0, "out")
            .choice("op", &UnaryNode::op_, kUnaryOps, UnaryOp::Negate, "The operation.")
            .scalar("x", nullptr, 0.0, {}, {}, "x while its input is not connected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const double x = io.input<Scalar>(0);
        double y = 0.0;
        switch (op_) {
        case UnaryOp::Negate: y = -x; break;
        case UnaryOp::Abs: y = std::abs(x); break;
        case UnaryOp::Sqrt: y = std::sqrt(x); break;
        case UnaryOp::Sin: y = std::sin(x); break;
        case UnaryOp::Cos: y = std::cos(x); break;
        case UnaryOp::Tan: y = std::tan(x); break;
        case UnaryOp::DegToRad: y = x * std::numbers::pi / 180.0; break;
        case UnaryOp::RadToDeg: y = x * 180.0 / std::numbers::pi; break;
        case UnaryOp::Floor: y = std::floor(x); break;
        case UnaryOp::Sign: y = (x > 0) - (x < 0); break;
        }
        io.output<Scalar>(0) = guard(y);
    }

private:
    UnaryOp op_ = UnaryOp::Negate;
};

class MulAddNode final : public Finite<MulAddNode> {
public:
    struct In { enum { a, b, c }; };
    static NodeSpec<MulAddNode> spec()
    {
        return NodeSpec<MulAddNode>("math.muladd", "Multiply-Add", "Math", "out = a * b + c.")
            .in<Scalar>(In::a, "a")
            .in<Scalar>(In::b, "b")
            .in<Scalar>(In::c, "c")
            .out<Scalar>(0, "out")
            .scalar("a", nullptr, 0.0, {}, {}, "a while unconnected.")
            .scalar("b", nullptr, 1.0, {}, {}, "b while unconnected.")
            .scalar("c", nullptr, 0.0, {}, {}, "c while unconnected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Scalar>(0) = guard(io.input<Scalar>(In::a) * io.input<Scalar>(In::b) + io.input<Scalar>(In::c));
    }
};

} // namespace

std::vector<NodeTypeInfo> scalarMathNodeTypes()
{
    return {BinaryNode::spec().info(), UnaryNode::spec().info(), MulAddNode::spec().info()};
}

} // namespace kg::nodes
