// Constant sources. Their value is a parameter, baked in at compile time.
#include "basic_nodes.h"

#include "body/euler.h"
#include "graph/node_spec.h"

#include <numbers>

namespace kg::nodes {
namespace {

class ScalarConstant final : public SpecNode<ScalarConstant> {
public:
    static NodeSpec<ScalarConstant> spec()
    {
        return NodeSpec<ScalarConstant>("const.scalar", "Constant", "Constants", "A fixed number.")
            .out<Scalar>(0, "value")
            .scalar("value", &ScalarConstant::value_, 0.0, {}, {}, "The value.");
    }
    void process(const FrameContext&, const PortIO& io) override { io.output<Scalar>(0) = value_; }

private:
    Scalar value_ = 0;
};

class Vec3Constant final : public SpecNode<Vec3Constant> {
public:
    static NodeSpec<Vec3Constant> spec()
    {
        return NodeSpec<Vec3Constant>("const.vec3", "Constant Vec3", "Constants", "A fixed vector.")
            .out<Vec3>(0, "value")
            .vec3("value", &Vec3Constant::value_, Vec3::Zero(), {}, "The vector.");
    }
    void process(const FrameContext&, const PortIO& io) override { io.output<Vec3>(0) = value_; }

private:
    Vec3 value_ = Vec3::Zero();
};

class TransformConstant final : public SpecNode<TransformConstant> {
public:
    static NodeSpec<TransformConstant> spec()
    {
        return NodeSpec<TransformConstant>(
                   "const.transform", "Constant Transform", "Constants",
                   "A fixed transform from a position and Euler angles (YXZ order, degrees; see transform.compose).")
            .out<Transform>(0, "value", "World frame, metres.")
            .vec3("position", &TransformConstant::position_, Vec3::Zero(), "m", "Translation.")
            .vec3("rotation", &TransformConstant::rotationDeg_, Vec3::Zero(), "deg",
                  "Rx, Ry, Rz in degrees, applied as Ry * Rx * Rz.");
    }
    void process(const FrameContext&, const PortIO& io) override { io.output<Transform>(0) = value_; }

private:
    bool configured(QString*) override
    {
        const Vec3& deg = rotationDeg_;
        constexpr double k = std::numbers::pi / 180.0;
        value_.position = position_;
        value_.rotation = body::quatFromEulerYXZ({deg.x() * k, deg.y() * k, deg.z() * k});
        return true;
    }

    Vec3 position_ = Vec3::Zero(), rotationDeg_ = Vec3::Zero();
    Transform value_;
};

} // namespace

std::vector<NodeTypeInfo> constantNodeTypes()
{
    return {ScalarConstant::spec().info(), Vec3Constant::spec().info(), TransformConstant::spec().info()};
}

} // namespace kg::nodes
