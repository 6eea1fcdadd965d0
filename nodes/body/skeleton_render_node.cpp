// body.skeleton_render: the sink that hands each frame to viewers through the named
// pose channel (pose_channel.h, view_frame.h). The viewport draws at display rate,
// independent of the tracker rate. Every input but `pose` is optional: an unconnected
// ghost draws no truth, an unconnected tracker no triad, an unconnected `*_reached`
// flags nothing (its parameter, 1, stands in), an unconnected state shows no label.
// Also outputs the joint count for probes.
#include "body_nodes.h"

#include "graph/node_spec.h"
#include "pose_channel.h"

namespace kg::nodes {
namespace {

const char* const kLimbNames[ViewFrame::kLimbCount] = {"left_arm", "right_arm", "left_leg", "right_leg"};

class SkeletonRenderNode final : public SpecNode<SkeletonRenderNode> {
public:
    struct In {
        enum {
            pose, ghost, shoulderTracker, waistTracker, toolTracker, leftPlanted, rightPlanted,
            firstTarget,                                  // 4 Vec3, body::Limb order
            firstReached = firstTarget + ViewFrame::kLimbCount,   // 4 Scalar
            upperState = firstReached + ViewFrame::kLimbCount, lowerState, phase
        };
    };
    static NodeSpec<SkeletonRenderNode> spec();

    void process(const FrameContext& f, const PortIO& io) override
    {
        ViewFrame& v = frame_;
        v.pose = io.input<Pose>(In::pose);
        v.ghost = io.input<Pose>(In::ghost);
        for (int t = 0; t < ViewFrame::kTrackerCount; ++t) {
            const TrackerSample& s = io.input<TrackerSample>(In::shoulderTracker + t);
            v.trackers[size_t(t)] = s.pose;
            v.trackerValid[size_t(t)] = s.valid;
        }
        v.planted[ViewFrame::LeftFoot] = io.input<Scalar>(In::leftPlanted) > 0.5;
        v.planted[ViewFrame::RightFoot] = io.input<Scalar>(In::rightPlanted) > 0.5;
        for (int l = 0; l < ViewFrame::kLimbCount; ++l) {
            v.targets[size_t(l)] = io.input<Vec3>(In::firstTarget + l);
            v.reached[size_t(l)] = io.input<Scalar>(In::firstReached + l) > 0.5;
        }
        v.upperState = io.input<State>(In::upperState);
        v.lowerState = io.input<State>(In::lowerState);
        v.phase = io.input<State>(In::phase);
        v.frame = f.frame;
        v.time = f.time;
        v.rate = f.rate;
        channel_->publish(v);
        io.output<Scalar>(0) = v.pose.jointCount;
    }

private:
    bool configured(QString*) override
    {
        channel_ = poseChannel(channelName_);
        return true;
    }

    QString channelName_;
    std::shared_ptr<PoseChannel> channel_;
    ViewFrame frame_;   // assembled here, then copied into the channel (no stack copy of 4 KB)
};

NodeSpec<SkeletonRenderNode> SkeletonRenderNode::spec()
{
    NodeSpec<SkeletonRenderNode> s("body.skeleton_render", "Skeleton Render", "Body",
                                   "Publishes the pose, its truth, trackers, feet, IK flags and states to viewers "
                                   "on a named channel (lock-free, latest wins).");
    s.in<Pose>(In::pose, "pose", "Reconstructed pose, world metres.")
        .in<Pose>(In::ghost, "ghost", "Ground truth (mocap), drawn translucent beside the pose.")
        .in<TrackerSample>(In::shoulderTracker, "shoulder_tracker", "Drawn as a triad.")
        .in<TrackerSample>(In::waistTracker, "waist_tracker")
        .in<TrackerSample>(In::toolTracker, "tool_tracker")
        .in<Scalar>(In::leftPlanted, "left_planted", "1: the left foot is planted (marked).")
        .in<Scalar>(In::rightPlanted, "right_planted");
    for (int l = 0; l < ViewFrame::kLimbCount; ++l)
        s.in<Vec3>(In::firstTarget + l, QStringLiteral("%1_target").arg(QLatin1String(kLimbNames[l])),
                   QStringLiteral("IK target of the %1, world metres.").arg(QString::fromLatin1(kLimbNames[l]).replace('_', ' ')));
    for (int l = 0; l < ViewFrame::kLimbCount; ++l) {
        const QString name = QStringLiteral("%1_reached").arg(QLatin1String(kLimbNames[l]));
        s.in<Scalar>(In::firstReached + l, name, QStringLiteral("The IK's reached output: 0 flags the target."))
            .scalar(name, nullptr, 1.0, {0.0, 1.0}, {}, QStringLiteral("Stands in while the port is unconnected."));
    }
    s.in<State>(In::upperState, "upper_state", "Shown in the HUD (front / left / right).")
        .in<State>(In::lowerState, "lower_state")
        .in<State>(In::phase, "phase", "Swing phase (backswing / downswing), shown in the HUD.")
        .out<Scalar>(0, "joints", "Joint count of the published pose.")
        .string("channel", &SkeletonRenderNode::channelName_, QStringLiteral("main"), "Channel name viewers subscribe to.");
    return s;
}

} // namespace

NodeTypeInfo skeletonRenderNodeType() { return SkeletonRenderNode::spec().info(); }

} // namespace kg::nodes
