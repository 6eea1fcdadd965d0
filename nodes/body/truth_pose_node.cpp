// body.truth_pose: the mocap ground truth as a Pose, from a take's joint trackers
// (capture/virtual_capture.h: left_shoulder ... right_ankle sit on the true mocap
// joints) and the waist, chest and tool segments -- the same construction as the
// virtual capture's truth, so a viewer can draw it beside the reconstruction (the
// viewport's ghost) and per-joint errors can be read. Positions are the trackers';
// bone rotations as body.pose makes them (body::setLimbPose); head and tool tip from
// the body dimensions. Any joint tracker without a valid sample this frame: the
// output pose is empty (jointCount 0) and `valid` is 0, so nothing stale is drawn.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/two_bone_ik.h"
#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

using body::Joint;

class TruthPoseNode final : public SpecNode<TruthPoseNode> {
public:
    // Per limb (body::Limb order) root, mid and end trackers, from firstJoint.
    struct In {
        enum { waist, chest, tool, firstJoint, body = firstJoint + 3 * body::kLimbCount };
    };
    struct Out {
        enum { pose, valid };
    };
    static NodeSpec<TruthPoseNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        Pose& pose = io.output<Pose>(Out::pose);
        for (int j = 0; j < 3 * body::kLimbCount; ++j) {
            if (!io.input<TrackerSample>(In::firstJoint + j).valid) {
                pose.jointCount = 0;
                io.output<Scalar>(Out::valid) = 0.0;
                return;
            }
        }
        const Transform& waist = io.input<Transform>(In::waist);
        const Transform& chest = io.input<Transform>(In::chest);
        const Transform& tool = io.input<Transform>(In::tool);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        body::setTrunkPose(pose, waist, chest, chest.apply(b.head_cs), tool, b.toolLength);
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::Limb limb = body::Limb(l);
            auto at = [&](int k) { return io.input<TrackerSample>(In::firstJoint + 3 * l + k).pose.position; };
            body::setLimbPose(pose, limb, body::isArm(limb) ? chest : waist, at(0), at(1), at(2));
        }
        io.output<Scalar>(Out::valid) = 1.0;
    }
};

NodeSpec<TruthPoseNode> TruthPoseNode::spec()
{
    NodeSpec<TruthPoseNode> s("body.truth_pose", "Mocap Truth Pose", "Body",
                              "The mocap truth as a Pose, from a take's joint trackers (for the viewport's ghost).");
    s.in<Transform>(In::waist, "waist", "Waist segment.")
        .in<Transform>(In::chest, "chest", "Chest (shoulder) segment.")
        .in<Transform>(In::tool, "tool", "Tool segment.");
    for (int l = 0; l < body::kLimbCount; ++l) {
        const body::LimbJoints j = body::limbJoints(body::Limb(l));
        int k = 0;
        for (Joint joint : {j.root, j.mid, j.end})
            s.in<TrackerSample>(In::firstJoint + 3 * l + k++, QLatin1String(body::jointName(joint)),
                                QStringLiteral("Tracker on the true joint (a take's joint tracker)."));
    }
    s.in<body::BodyDimensions>(In::body, "body")
        .out<Pose>(Out::pose, "pose", "Joint world transforms in body::Joint order; empty without all joint trackers.")
        .out<Scalar>(Out::valid, "valid", "1 when every joint tracker had a sample this frame.");
    return s;
}

} // namespace

NodeTypeInfo truthPoseNodeType() { return TruthPoseNode::spec().info(); }

} // namespace kg::nodes
