// Rigid transform arithmetic. Frames: a Transform maps its local frame into its
// parent's (p_parent = R p_ls + t).
#include "nodes/basic/basic_nodes.h"

#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

struct AB { enum { a, b }; };

class Multiply final : public SpecNode<Multiply> {
public:
    static NodeSpec<Multiply> spec()
    {
        return NodeSpec<Multiply>("transform.multiply", "Multiply Transforms", "Transform",
                                  "out = a * b (b expressed in a's frame).")
            .in<Transform>(AB::a, "a")
            .in<Transform>(AB::b, "b")
            .out<Transform>(0, "out");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Transform>(0) = io.input<Transform>(AB::a) * io.input<Transform>(AB::b);
    }
};

class Inverse final : public SpecNode<Inverse> {
public:
    static NodeSpec<Inverse> spec()
    {
        return NodeSpec<Inverse>("transform.inverse", "Invert Transform", "Transform", "out = in^-1.")
            .in<Transform>(0, "in")
            .out<Transform>(0, "out");
    }
    void process(const FrameContext&, const PortIO& io) override { io.output<Transform>(0) = io.input<Transform>(0).inverse(); }
};

class Relative final : public SpecNode<Relative> {
public:
    static NodeSpec<Relative> spec()
    {
        return NodeSpec<Relative>("transform.relative", "Relative Transform", "Transform",
                                  "out = a^-1 * b: b in a's local frame.")
            .in<Transform>(AB::a, "a")
            .in<Transform>(AB::b, "b")
            .out<Transform>(0, "out");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Transform>(0) = io.input<Transform>(AB::a).inverse() * io.input<Transform>(AB::b);
    }
};

class Apply final : public SpecNode<Apply> {
public:
    struct In { enum { transform, p }; };
    struct Out { enum { point, direction }; };
    static NodeSpec<Apply> spec()
    {
        return NodeSpec<Apply>("transform.apply", "Apply Transform", "Transform", "point = T * p; direction = R * p.")
            .in<Transform>(In::transform, "transform")
            .in<Vec3>(In::p, "p", "A point (or direction) in the transform's local frame.")
            .out<Vec3>(Out::point, "point")
            .out<Vec3>(Out::direction, "direction")
            .vec3("p", nullptr, Vec3::Zero(), "m", "p while unconnected.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& t = io.input<Transform>(In::transform);
        io.output<Vec3>(Out::point) = t.apply(io.input<Vec3>(In::p));
        io.output<Vec3>(Out::direction) = t.rotation * io.input<Vec3>(In::p);
    }
};

} // namespace

std::vector<NodeTypeInfo> transformNodeTypes()
{
    return {Multiply::spec().info(), Inverse::spec().info(), Relative::spec().info(), Apply::spec().info()};
}

} // namespace kg::nodes
