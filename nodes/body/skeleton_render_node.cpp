// body.skeleton_render: the sink that hands each frame's pose to viewers through
// the named pose channel (pose_channel.h). The viewport draws at display rate,
// independent of the tracker rate. Also passes the pose through for probes.
#include "body_nodes.h"

#include "graph/node_spec.h"
#include "pose_channel.h"

namespace kg::nodes {
namespace {

class SkeletonRenderNode final : public SpecNode<SkeletonRenderNode> {
public:
    static NodeSpec<SkeletonRenderNode> spec()
    {
        return NodeSpec<SkeletonRenderNode>("body.skeleton_render", "Skeleton Render", "Body",
                                            "Publishes the pose to viewers on a named channel (lock-free, latest wins).")
            .in<Pose>(0, "pose")
            .out<Scalar>(0, "joints", "Joint count of the published pose.")
            .string("channel", &SkeletonRenderNode::channelName_, QStringLiteral("main"),
                    "Channel name viewers subscribe to.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const Pose& pose = io.input<Pose>(0);
        channel_->publish(pose);
        io.output<Scalar>(0) = pose.jointCount;
    }

private:
    bool configured(QString*) override
    {
        channel_ = poseChannel(channelName_);
        return true;
    }

    QString channelName_;
    std::shared_ptr<PoseChannel> channel_;
};

} // namespace

NodeTypeInfo skeletonRenderNodeType() { return SkeletonRenderNode::spec().info(); }

} // namespace kg::nodes
