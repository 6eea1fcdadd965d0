// body.pose: trunk segments, limbs and tool -> the Pose of body/skeleton.h.
//
// Rotations: waist, chest and head take their segment's; each limb's bones get
// body::setLimbPose (two_bone_ik.h: hinge = unit(upper x lower), rest hinge -x for
// elbows, +x for knees; a straight limb uses its segment's rest hinge). Wrists and
// ankles have no DOF of their own in the paper's model: they take the lower bone's
// rotation.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/two_bone_ik.h"
#include "graph/node_spec.h"

namespace kg::nodes {
namespace {


class PoseAssemblerNode final : public SpecNode<PoseAssemblerNode> {
public:
    // Per limb (body::Limb order) a mid joint then an end joint, from leftElbow.
    struct In {
        enum { waist, chest, tool, leftElbow, leftWrist, rightElbow, rightWrist, leftKnee, leftAnkle, rightKnee, rightAnkle, body };
    };
    static NodeSpec<PoseAssemblerNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& waist = io.input<Transform>(In::waist);
        const Transform& chest = io.input<Transform>(In::chest);
        const Transform& tool = io.input<Transform>(In::tool);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        Pose& pose = io.output<Pose>(0);
        body::setTrunkPose(pose, waist, chest, chest.apply(b.head_cs), tool, b.toolLength);
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::Limb limb = body::Limb(l);
            const Transform& seg = body::isArm(limb) ? chest : waist;
            body::setLimbPose(pose, limb, seg, seg.apply(b.limbRoot_ls(limb)), io.input<Vec3>(In::leftElbow + 2 * l),
                              io.input<Vec3>(In::leftWrist + 2 * l));
        }
    }
};

NodeSpec<PoseAssemblerNode> PoseAssemblerNode::spec()
{
    return NodeSpec<PoseAssemblerNode>("body.pose", "Pose Assembler", "Body",
                                       "Trunk segments, elbows/wrists/knees/ankles and the tool -> the skeleton's Pose (world).")
        .in<Transform>(In::waist, "waist")
        .in<Transform>(In::chest, "chest")
        .in<Transform>(In::tool, "tool")
        .in<Vec3>(In::leftElbow, "left_elbow")
        .in<Vec3>(In::leftWrist, "left_wrist")
        .in<Vec3>(In::rightElbow, "right_elbow")
        .in<Vec3>(In::rightWrist, "right_wrist")
        .in<Vec3>(In::leftKnee, "left_knee")
        .in<Vec3>(In::leftAnkle, "left_ankle")
        .in<Vec3>(In::rightKnee, "right_knee")
        .in<Vec3>(In::rightAnkle, "right_ankle")
        .in<body::BodyDimensions>(In::body, "body")
        .out<Pose>(0, "pose", "Joint world transforms in body::Joint order.");
}

} // namespace

NodeTypeInfo poseAssemblerNodeType() { return PoseAssemblerNode::spec().info(); }

} // namespace kg::nodes
