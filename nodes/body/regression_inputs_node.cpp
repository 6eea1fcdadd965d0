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
#include "nodes/node_helpers.h"

namespace kg::nodes {
namespace {

class RegressionInputsNode final : public Node {
public:
    bool configure(const ParamValues& p, QString*) override
    {
        relative_ = p.string("origin") == QLatin1String("calibration");
        return true;
    }
    void reset() override { calibrated_ = false; }
    void adoptState(Node& previous) override
    {
        auto& o = static_cast<RegressionInputsNode&>(previous);
        calibrated_ = o.calibrated_;
        calibration_ = o.calibration_;
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        const std::array<Transform, body::kTrackerCount> segs{io.input<Transform>(0), io.input<Transform>(1),
                                                              io.input<Transform>(2)};
        const body::ChannelValues absolute = body::channelsOf(segs, nullptr);
        if (!calibrated_) {
            calibration_ = absolute;
            calibrated_ = true;
        }
        const body::ChannelValues x = relative_ ? body::relativeChannels(absolute, calibration_) : absolute;
        for (int t = 0; t < body::kTrackerCount; ++t)
            for (int c = 0; c < body::kChannelCount; ++c)
                io.output<Scalar>(t * body::kChannelCount + c) = x.v[size_t(t)][size_t(c)];
    }

private:
    bool relative_ = true, calibrated_ = false;
    body::ChannelValues calibration_;
};

} // namespace

NodeTypeInfo regressionInputsNodeType()
{
    const TypeId T = typeId<Transform>();
    NodeTypeInfo t;
    t.typeName = "body.regression_inputs";
    t.displayName = "Regression Inputs";
    t.category = "Body";
    t.description = "The 18 regression variables (Tx..Rz of shoulder, waist, tool), as body.regression_swivel sees them.";
    t.inputs = {port("shoulder", T, "Shoulder (chest) segment."), port("waist", T, "Waist segment."),
                port("tool", T, "Tool segment.")};
    for (const char* tracker : {"shoulder", "waist", "tool"})
        for (const char* ch : {"tx", "ty", "tz", "rx", "ry", "rz"}) {
            const bool angle = ch[0] == 'r';
            t.outputs.push_back(port(QStringLiteral("%1_%2").arg(QLatin1String(tracker), QLatin1String(ch)),
                                     typeId<Scalar>(), angle ? "Degrees (Euler YXZ)." : "Metres."));
        }
    t.params = {enumParam("origin", {"calibration", "absolute"}, "calibration",
                          "Relative to the first frame (a set with origin calibration) or absolute.")};
    t.create = factory<RegressionInputsNode>();
    return t;
}

} // namespace kg::nodes
