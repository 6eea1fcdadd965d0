// body.tool_grip: the hand targets on the tool. Tool frame: origin at the butt, +y
// along the shaft; the hands sit at the body's grip distances along +y.
#include "body_nodes.h"

#include "body/body_value.h"
#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

class ToolGripNode final : public SpecNode<ToolGripNode> {
public:
    struct In { enum { tool, body }; };
    struct Out { enum { leftHand, rightHand, tip }; };
    static NodeSpec<ToolGripNode> spec()
    {
        return NodeSpec<ToolGripNode>("body.tool_grip", "Tool Grip", "Body",
                                      "Left and right hand targets at the body's grip distances along the tool's +y; the tip.")
            .in<Transform>(In::tool, "tool", "Tool segment (origin at the butt, +y to the tip).")
            .in<body::BodyDimensions>(In::body, "body")
            .out<Vec3>(Out::leftHand, "left_hand", "World, metres.")
            .out<Vec3>(Out::rightHand, "right_hand")
            .out<Vec3>(Out::tip, "tip");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& tool = io.input<Transform>(In::tool);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        io.output<Vec3>(Out::leftHand) = tool.apply(Vec3(0, b.grip[0], 0));
        io.output<Vec3>(Out::rightHand) = tool.apply(Vec3(0, b.grip[1], 0));
        io.output<Vec3>(Out::tip) = tool.apply(Vec3(0, b.toolLength, 0));
    }
};

} // namespace

NodeTypeInfo toolGripNodeType() { return ToolGripNode::spec().info(); }

} // namespace kg::nodes
