// body.regression_inputs: the regression variables themselves, for probes and
// training graphs: Tx, Ty, Tz (metres) and Rx, Ry, Rz (degrees, Euler YXZ) of the
// shoulder, waist and tool segments, exactly as body.regression_swivel computes
// them (body::channelsOf): relative to the first frame of the run (the calibration
// pose) with origin "calibration", or absolute. Outputs are named like the
// variables of a regression set ("tool_ty" is the variable "tool.ty").
// State: the calibration channels, captured on the first frame after reset() and
// carried across plan swaps.
#include "body_nodes.h"

#include "body/regression.h"
#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

enum class Origin { Calibration, Absolute };
constexpr EnumName<Origin> kOrigins[] = {{Origin::Calibration, "calibration"}, {Origin::Absolute, "absolute"}};

struct CalibrationState {
    bool calibrated = false;
    body::ChannelValues calibration;
};

class RegressionInputsNode final : public SpecNode<RegressionInputsNode, CalibrationState> {
public:
    struct In { enum { shoulder, waist, tool }; };   // body::kTrackerCount segments
    // Outputs: tracker t's channel c (Tx..Rz) is output t * body::kChannelCount + c.
    static NodeSpec<RegressionInputsNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        const std::array<Transform, body::kTrackerCount> segs{io.input<Transform>(In::shoulder), io.input<Transform>(In::waist),
                                                              io.input<Transform>(In::tool)};
        const body::ChannelValues absolute = body::channelsOf(segs, nullptr);
        if (!state_.calibrated) {
            state_.calibration = absolute;
            state_.calibrated = true;
        }
        const body::ChannelValues x = origin_ == Origin::Calibration ? body::relativeChannels(absolute, state_.calibration) : absolute;
        for (int t = 0; t < body::kTrackerCount; ++t)
            for (int c = 0; c < body::kChannelCount; ++c)
                io.output<Scalar>(t * body::kChannelCount + c) = x.v[size_t(t)][size_t(c)];
    }

private:
    Origin origin_ = Origin::Calibration;
};

NodeSpec<RegressionInputsNode> RegressionInputsNode::spec()
{
    NodeSpec<RegressionInputsNode> s(
        "body.regression_inputs", "Regression Inputs", "Body",
        "The 18 regression variables (Tx..Rz of shoulder, waist, tool), as body.regression_swivel sees them.");
    s.in<Transform>(In::shoulder, "shoulder", "Shoulder (chest) segment.")
        .in<Transform>(In::waist, "waist", "Waist segment.")
        .in<Transform>(In::tool, "tool", "Tool segment.");
    int index = 0;
    for (const char* tracker : {"shoulder", "waist", "tool"})
        for (const char* ch : {"tx", "ty", "tz", "rx", "ry", "rz"}) {
            const bool angle = ch[0] == 'r';
            s.out<Scalar>(index++, QStringLiteral("%1_%2").arg(QLatin1String(tracker), QLatin1String(ch)),
                          angle ? "Degrees (Euler YXZ)." : "Metres.");
        }
    return s.choice("origin", &RegressionInputsNode::origin_, kOrigins, Origin::Calibration,
                    "Relative to the first frame (a set with origin calibration) or absolute.");
}

} // namespace

NodeTypeInfo regressionInputsNodeType() { return RegressionInputsNode::spec().info(); }

} // namespace kg::nodes
