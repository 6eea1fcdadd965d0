// body.yaw_state: the paper's front / left / right state machine.
//
// yaw = the segment's Ry (Euler YXZ) minus the reference yaw (captured on the first
// frame of a run in mode "calibrate", or the `reference` parameter), wrapped to
// (-180, 180] degrees; positive turns towards the performer's left. State: front
// while |yaw| < threshold; left above +threshold, right below -threshold, with a
// hysteresis band (leaving a state needs the yaw `hysteresis` degrees past the
// threshold the other way) so noise at the threshold does not flicker.
// travel: 1 = toward the side (|yaw| growing), 2 = toward the front (|yaw|
// shrinking), judged on the yaw rate low-passed with time constant 50 ms and a
// deadband of 5 deg/s (inside it the last travel holds); 0 before any motion.
#include "body_nodes.h"

#include "body/euler.h"
#include "graph/graph_context.h"
#include "graph/node_spec.h"

#include <cmath>
#include <numbers>

namespace kg::nodes {
namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;
const char* kLabels[] = {"front", "left", "right"};

enum class Mode { Calibrate, Fixed };
constexpr EnumName<Mode> kModes[] = {{Mode::Calibrate, "calibrate"}, {Mode::Fixed, "fixed"}};

struct YawState {
    bool initialised = false;
    double reference = 0, lastYaw = 0, rate = 0;
    int state = 0, travel = 0;
};

class YawStateNode final : public SpecNode<YawStateNode, YawState>, public StateLabelSource {
public:
    struct Out { enum { state, yaw, travel, yawRate }; };
    static NodeSpec<YawStateNode> spec();

    QStringList stateLabels(int output) const override
    {
        return output == Out::state ? QStringList{kLabels[0], kLabels[1], kLabels[2]} : QStringList{};
    }

    void process(const FrameContext& f, const PortIO& io) override
    {
        YawState& st = state_;
        const double ry = body::eulerYXZFromQuat(io.input<Transform>(0).rotation).ry * kToDeg;
        if (!st.initialised) {
            st.reference = mode_ == Mode::Calibrate ? ry : fixedReference_;
            st.lastYaw = std::remainder(ry - st.reference, 360.0);
            st.initialised = true;
        }
        const double yaw = std::remainder(ry - st.reference, 360.0);
        if (f.dt > 0) {
            const double raw = std::remainder(yaw - st.lastYaw, 360.0) / f.dt;
            const double a = f.dt / (0.05 + f.dt);
            st.rate += a * (raw - st.rate);
        }
        st.lastYaw = yaw;
        const double h = hysteresis_;
        switch (st.state) {
        case 0:
            if (yaw > threshold_ + h)
                st.state = 1;
            else if (yaw < -threshold_ - h)
                st.state = 2;
            break;
        case 1:
            if (yaw < threshold_ - h)
                st.state = yaw < -threshold_ - h ? 2 : 0;
            break;
        case 2:
            if (yaw > -threshold_ + h)
                st.state = yaw > threshold_ + h ? 1 : 0;
            break;
        }
        if (std::abs(st.rate) > 5.0 && std::abs(yaw) > 1e-9)
            st.travel = (yaw * st.rate > 0) ? 1 : 2;
        State& s = io.output<State>(Out::state);
        s.value = st.state;
        s.setLabel(kLabels[st.state]);
        io.output<Scalar>(Out::yaw) = yaw;
        io.output<Scalar>(Out::travel) = st.travel;
        io.output<Scalar>(Out::yawRate) = st.rate;
    }

private:
    double threshold_ = 30, hysteresis_ = 2, fixedReference_ = 0;
    Mode mode_ = Mode::Calibrate;
};

NodeSpec<YawStateNode> YawStateNode::spec()
{
    using N = YawStateNode;
    return NodeSpec<N>("body.yaw_state", "Yaw State", "Body",
                       "front / left / right from the segment's yaw about its calibration heading (+-threshold, with "
                       "hysteresis), and the direction of travel for the regression's transitions.")
        .in<Transform>(0, "segment", "Shoulder (upper body) or waist (lower body) segment.")
        .out<State>(Out::state, "state", "0 front, 1 left, 2 right (labels front/left/right).")
        .out<Scalar>(Out::yaw, "yaw", "Degrees from the reference, + to the left.")
        .out<Scalar>(Out::travel, "travel", "0 none yet, 1 toward the side, 2 toward the front.")
        .out<Scalar>(Out::yawRate, "yaw_rate", "Degrees per second, low-passed (50 ms).")
        .scalar("threshold", &N::threshold_, 30.0, {1.0, 90.0}, "deg", "Half-width of the front state.")
        .scalar("hysteresis", &N::hysteresis_, 2.0, {0.0, 20.0}, "deg", "How far past a threshold a change needs.")
        .choice("mode", &N::mode_, kModes, Mode::Calibrate, "Reference heading: first frame, or `reference`.")
        .scalar("reference", &N::fixedReference_, 0.0, {-180.0, 180.0}, "deg", "Reference heading in fixed mode.");
}

} // namespace

NodeTypeInfo yawStateNodeType() { return YawStateNode::spec().info(); }

} // namespace kg::nodes
