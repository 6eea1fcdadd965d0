// tracker.split: a tracker sample's pose, position and validity as separate wires
// (e.g. a mocap joint tracker as an IK target or root). An invalid sample holds the
// last valid pose.
#include "nodes/body/body_nodes.h"

#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

struct LastPose {
    Transform last;
};

class TrackerSplitNode final : public SpecNode<TrackerSplitNode, LastPose> {
public:
    struct Out { enum { pose, position, valid, timestamp }; };
    static NodeSpec<TrackerSplitNode> spec()
    {
        return NodeSpec<TrackerSplitNode>("tracker.split", "Split Tracker", "Sources",
                                          "TrackerSample -> pose, position, valid, timestamp (holds the last valid pose).")
            .in<TrackerSample>(0, "sample")
            .out<Transform>(Out::pose, "pose")
            .out<Vec3>(Out::position, "position", "World, metres.")
            .out<Scalar>(Out::valid, "valid", "1 or 0.")
            .out<Scalar>(Out::timestamp, "timestamp", "Seconds.");
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const TrackerSample& s = io.input<TrackerSample>(0);
        const bool ok = s.valid && s.pose.position.allFinite() && s.pose.rotation.coeffs().allFinite();
        if (ok)
            state_.last = s.pose;
        io.output<Transform>(Out::pose) = state_.last;
        io.output<Vec3>(Out::position) = state_.last.position;
        io.output<Scalar>(Out::valid) = ok ? 1.0 : 0.0;
        io.output<Scalar>(Out::timestamp) = s.timestamp;
    }
};

} // namespace

NodeTypeInfo trackerSplitNodeType() { return TrackerSplitNode::spec().info(); }

} // namespace kg::nodes
