// time.clock: the frame's number and time.
#include "basic_nodes.h"

#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

class ClockNode final : public SpecNode<ClockNode> {
public:
    struct Out { enum { time, frame, dt }; };
    static NodeSpec<ClockNode> spec();

    void process(const FrameContext& f, const PortIO& io) override
    {
        io.output<Scalar>(Out::time) = f.time * speed_ + offset_;
        io.output<Scalar>(Out::frame) = double(f.frame);
        io.output<Scalar>(Out::dt) = f.dt * speed_;
    }

private:
    double speed_ = 1.0;
    double offset_ = 0.0;
};

NodeSpec<ClockNode> ClockNode::spec()
{
    return NodeSpec<ClockNode>("time.clock", "Clock", "Time",
                               "Frame time (scaled and offset), frame number and frame interval.")
        .out<Scalar>(Out::time, "time", "Seconds: frame time * speed + offset.")
        .out<Scalar>(Out::frame, "frame", "Frame number since the start of the run.")
        .out<Scalar>(Out::dt, "dt", "Seconds since the previous frame, times speed.")
        .scalar("speed", &ClockNode::speed_, 1.0, {-1000.0, 1000.0}, {}, "Time scale.")
        .scalar("offset", &ClockNode::offset_, 0.0, {-1e6, 1e6}, "s", "Added to the scaled time.");
}

} // namespace

std::vector<NodeTypeInfo> clockNodeTypes() { return {ClockNode::spec().info()}; }

} // namespace kg::nodes
