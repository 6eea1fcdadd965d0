// Vector nodes: build, split, combine, measure.
#include "nodes/basic/basic_nodes.h"

#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

enum class VecOp { Add, Subtract, Cross, Multiply, Min, Max };
constexpr EnumName<VecOp> kVecOps[] = {{VecOp::Add, "add"}, {VecOp::Subtract, "subtract"}, {VecOp::Cross, "cross"},
                                       {VecOp::Multiply, "multiply"}, {VecOp::Min, "min"}, {VecOp::Max, "max"}};

struct XYZ { enum { x, y, z }; };
struct AB { enum { a, b }; };

class ComposeVec3 final : public SpecNode<ComposeVec3> {
public:
    static NodeSpec<ComposeVec3> spec()
    {
        return NodeSpec<ComposeVec3>("vec3.compose", "Compose Vec3", "Vector", "(x, y, z) -> vector.")
            .in<Scalar>(XYZ::x, "x")
            .in<Scalar>(XYZ::y, "y")
            .in<Scalar>(XYZ::z, "z")
            .out<Vec3>(0, "out")
            .scalar("x", nullptr, 0, {}, {}, "x while unconnected.")
            .scalar("y", nullptr, 0, {}, {}, "y while unconnected.")
            .scalar("z", nullptr, 0, {}, {}, "z while unconnected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Vec3>(0) = Vec3(io.input<Scalar>(XYZ::x), io.input<Scalar>(XYZ::y), io.input<Scalar>(XYZ::z));
    }
};

class DecomposeVec3 final : public SpecNode<DecomposeVec3> {
public:
    static NodeSpec<DecomposeVec3> spec()
    {
        return NodeSpec<DecomposeVec3>("vec3.decompose", "Decompose Vec3", "Vector", "vector -> (x, y, z).")
            .in<Vec3>(0, "in")
            .out<Scalar>(XYZ::x, "x")
            .out<Scalar>(XYZ::y, "y")
            .out<Scalar>(XYZ::z, "z");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Vec3& v = io.input<Vec3>(0);
        io.output<Scalar>(XYZ::x) = v.x();
        io.output<Scalar>(XYZ::y) = v.y();
        io.output<Scalar>(XYZ::z) = v.z();
    }
};

class Vec3Binary final : public SpecNode<Vec3Binary> {
public:
    static NodeSpec<Vec3Binary> spec()
    {
        return NodeSpec<Vec3Binary>("vec3.math", "Vector Math", "Vector",
                                    "out = a <op> b (multiply, min, max per component).")
            .in<Vec3>(AB::a, "a")
            .in<Vec3>(AB::b, "b")
            .out<Vec3>(0, "out")
            .choice("op", &Vec3Binary::op_, kVecOps, VecOp::Add, "The operation.")
            .vec3("a", nullptr, Vec3::Zero(), {}, "a while unconnected.")
            .vec3("b", nullptr, Vec3::Zero(), {}, "b while unconnected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Vec3& a = io.input<Vec3>(AB::a);
        const Vec3& b = io.input<Vec3>(AB::b);
        Vec3& out = io.output<Vec3>(0);
        switch (op_) {
        case VecOp::Add: out = a + b; break;
        case VecOp::Subtract: out = a - b; break;
        case VecOp::Cross: out = a.cross(b); break;
        case VecOp::Multiply: out = a.cwiseProduct(b); break;
        case VecOp::Min: out = a.cwiseMin(b); break;
        case VecOp::Max: out = a.cwiseMax(b); break;
        }
    }

private:
    VecOp op_ = VecOp::Add;
};

class Vec3Scale final : public SpecNode<Vec3Scale> {
public:
    struct In { enum { v, s }; };
    static NodeSpec<Vec3Scale> spec()
    {
        return NodeSpec<Vec3Scale>("vec3.scale", "Scale Vec3", "Vector", "out = v * s.")
            .in<Vec3>(In::v, "v")
            .in<Scalar>(In::s, "s")
            .out<Vec3>(0, "out")
            .scalar("s", nullptr, 1.0, {}, {}, "s while unconnected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Vec3>(0) = io.input<Vec3>(In::v) * io.input<Scalar>(In::s);
    }
};

class Vec3Measure final : public SpecNode<Vec3Measure> {
public:
    struct Out { enum { dot, length, distance }; };
    static NodeSpec<Vec3Measure> spec()
    {
        return NodeSpec<Vec3Measure>("vec3.measure", "Measure Vec3", "Vector", "dot(a, b), |a| and |a - b|.")
            .in<Vec3>(AB::a, "a")
            .in<Vec3>(AB::b, "b")
            .out<Scalar>(Out::dot, "dot")
            .out<Scalar>(Out::length, "length")
            .out<Scalar>(Out::distance, "distance");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Vec3& a = io.input<Vec3>(AB::a);
        const Vec3& b = io.input<Vec3>(AB::b);
        io.output<Scalar>(Out::dot) = a.dot(b);
        io.output<Scalar>(Out::length) = a.norm();
        io.output<Scalar>(Out::distance) = (a - b).norm();
    }
};

// A zero vector has no direction: the output keeps the last good direction and the
// node reports the problem.
struct NormalizeState {
    Vec3 last = Vec3::UnitX();
};

class Vec3Normalize final : public SpecNode<Vec3Normalize, NormalizeState> {
public:
    static NodeSpec<Vec3Normalize> spec()
    {
        return NodeSpec<Vec3Normalize>("vec3.normalize", "Normalize Vec3", "Vector",
                                       "v / |v|; holds the last direction for a zero vector.")
            .in<Vec3>(0, "v")
            .out<Vec3>(0, "out");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Vec3& v = io.input<Vec3>(0);
        const double n = v.norm();
        if (n > 1e-12 && std::isfinite(n)) {
            state_.last = v / n;
            clearProblem();
        } else {
            reportProblem("zero or non-finite vector; holding the last direction");
        }
        io.output<Vec3>(0) = state_.last;
    }
};

} // namespace

std::vector<NodeTypeInfo> vec3NodeTypes()
{
    return {ComposeVec3::spec().info(), DecomposeVec3::spec().info(), Vec3Binary::spec().info(),
            Vec3Scale::spec().info(),   Vec3Measure::spec().info(),   Vec3Normalize::spec().info()};
}

} // namespace kg::nodes
