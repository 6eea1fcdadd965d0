// body.swing_phase: the golf state machine (backswing / downswing) from the tool's
// turn about the swing plane's normal and its acceleration in its own frame
// (body/swing_phase.h documents the method, the filters and the hysteresis).
// Parameters added after version 1 (criterion, reversal_rate, min_rise) take their
// defaults when a file lacks them; the older ones keep their meaning (the paper's
// criterion: criterion = acceleration), so no type version. Its state output feeds
// body.regression_swivel like a yaw state.
// The classifier's filters and phase are carried across plan swaps when the
// parameters are unchanged; a parameter edit restarts it (in backswing).
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/swing_phase.h"
#include "graph/graph_context.h"
#include "graph/node_spec.h"

namespace kg::nodes {
namespace {

constexpr EnumName<body::SwingCriterion> kCriteria[] = {{body::SwingCriterion::Reversal, "reversal"},
                                                        {body::SwingCriterion::Acceleration, "acceleration"},
                                                        {body::SwingCriterion::Either, "either"}};

bool sameParams(const body::SwingPhaseParams& a, const body::SwingPhaseParams& b)
{
    return a.pointOffset == b.pointOffset && a.forwardAxis == b.forwardAxis && a.velocityCutoffHz == b.velocityCutoffHz
        && a.smoothCutoffHz == b.smoothCutoffHz && a.enterAcceleration == b.enterAcceleration
        && a.enterVelocity == b.enterVelocity && a.enterDwellMs == b.enterDwellMs && a.restSpeed == b.restSpeed
        && a.exitDwellMs == b.exitDwellMs && a.minDownswingMs == b.minDownswingMs && a.reversalRate == b.reversalRate
        && a.minRise == b.minRise && a.criterion == b.criterion;
}

struct SwingState {
    body::SwingPhaseParams used;
    body::SwingPhaseClassifier classifier{body::SwingPhaseParams{}};
    bool configured = false;
};

class SwingPhaseNode final : public SpecNode<SwingPhaseNode, SwingState>, public StateLabelSource {
public:
    struct In { enum { tool, body }; };
    struct Out { enum { state, travel, forwardAcceleration, forwardVelocity }; };
    static NodeSpec<SwingPhaseNode> spec();

    QStringList stateLabels(int output) const override
    {
        if (output != Out::state)
            return {};
        return {body::swingPhaseName(body::SwingPhase::Backswing), body::swingPhaseName(body::SwingPhase::Downswing)};
    }

    void adoptState(Node& previous) override
    {
        auto& o = static_cast<SwingPhaseNode&>(previous);
        if (o.state_.configured && sameParams(o.params_, params_))
            state_ = o.state_;
    }
    void process(const FrameContext& f, const PortIO& io) override
    {
        SwingState& st = state_;
        const auto& b = io.input<body::BodyDimensions>(In::body);
        if (!st.configured) {
            st.used = params_;
            if (st.used.pointOffset <= 0)
                st.used.pointOffset = b.toolLength;
            st.classifier = body::SwingPhaseClassifier(st.used);   // trivially copyable: no allocation
            st.configured = true;
        }
        const body::SwingPhase phase = st.classifier.update(io.input<Transform>(In::tool), f.dt > 0 ? f.dt : 1.0 / 120.0);
        State& s = io.output<State>(Out::state);
        s.value = int(phase);
        s.setLabel(body::swingPhaseName(phase));
        io.output<Scalar>(Out::travel) = 0.0;
        io.output<Scalar>(Out::forwardAcceleration) = st.classifier.forwardAcceleration();
        io.output<Scalar>(Out::forwardVelocity) = st.classifier.forwardVelocity();
    }

private:
    bool configured(QString* error) override
    {
        params_ = body::SwingPhaseParams{};
        params_.pointOffset = pointOffset_;   // 0: the body's tool length, set on the first frame
        params_.forwardAxis = forwardAxis_;
        params_.smoothCutoffHz = cutoff_;
        params_.enterAcceleration = enterAcceleration_;
        params_.enterVelocity = enterVelocity_;
        params_.restSpeed = restSpeed_;
        params_.exitDwellMs = exitDwell_;
        params_.criterion = criterion_;
        params_.reversalRate = reversalRate_;
        params_.minRise = minRise_;
        body::SwingPhaseParams check = params_;
        if (check.pointOffset <= 0)
            check.pointOffset = 1.0;
        if (!check.valid()) {
            *error = QStringLiteral("parameters out of range (forward_axis must not be zero)");
            return false;
        }
        return true;
    }

    double pointOffset_ = 0, cutoff_ = 0, enterAcceleration_ = 0, enterVelocity_ = 0, restSpeed_ = 0, exitDwell_ = 0;
    double reversalRate_ = 0, minRise_ = 0;
    body::SwingCriterion criterion_ = body::SwingCriterion::Reversal;
    Vec3 forwardAxis_ = Vec3::Zero();
    body::SwingPhaseParams params_;
};

NodeSpec<SwingPhaseNode> SwingPhaseNode::spec()
{
    using N = SwingPhaseNode;
    const body::SwingPhaseParams d;
    return NodeSpec<N>("body.swing_phase", "Swing Phase", "Body",
                       "Golf backswing / downswing: the downswing starts when the tool turns back about the swing "
                       "plane's normal (estimated from the backswing), or when its acceleration and velocity point "
                       "forward in its own frame (the paper's criterion); filtered, with hysteresis "
                       "(see body/swing_phase.h).")
        .in<Transform>(In::tool, "tool", "Tool (club) segment.")
        .in<body::BodyDimensions>(In::body, "body")
        .out<State>(Out::state, "state", "0 backswing, 1 downswing (labels backswing/downswing).")
        .out<Scalar>(Out::travel, "travel", "Always 0 (golf formulas do not split by travel).")
        .out<Scalar>(Out::forwardAcceleration, "forward_acceleration", "m/s^2 along forward_axis, tool frame, filtered.")
        .out<Scalar>(Out::forwardVelocity, "forward_velocity", "m/s along forward_axis, tool frame, filtered.")
        .choice("criterion", &N::criterion_, kCriteria, d.criterion,
                "What starts the downswing: the turn back about the swing plane's normal (reversal), the paper's "
                "acceleration direction with enter_acceleration / enter_velocity (acceleration), or the first of both.")
        .scalar("point_offset", &N::pointOffset_, 0.0, {0.0, 3.0}, "m", "Point on the shaft (0: the clubhead, the tool length).")
        .vec3("forward_axis", &N::forwardAxis_, d.forwardAxis, {}, "Downswing direction of travel in the tool frame.")
        .scalar("cutoff", &N::cutoff_, d.smoothCutoffHz, {0.5, 60.0}, "Hz", "Acceleration low-pass (-3 dB).")
        .scalar("enter_acceleration", &N::enterAcceleration_, d.enterAcceleration, {0.0, 1000.0}, "m/s^2",
                "Forward acceleration to enter the downswing.")
        .scalar("enter_velocity", &N::enterVelocity_, d.enterVelocity, {0.0, 50.0}, "m/s", "Forward speed to enter the downswing.")
        .scalar("rest_speed", &N::restSpeed_, d.restSpeed, {0.0, 50.0}, "m/s", "Speed below which the swing has ended.")
        .scalar("exit_dwell", &N::exitDwell_, d.exitDwellMs, {0.0, 2000.0}, "ms", "How long at rest before backswing again.")
        .scalar("reversal_rate", &N::reversalRate_, d.reversalRate, {0.0, 2000.0}, "deg/s",
                "Turn back about the swing plane's normal that starts the downswing.")
        .scalar("min_rise", &N::minRise_, d.minRise, {0.0, 5.0}, "m",
                "Rise of the point above its lowest (address) before a turn back counts (0: any).");
}

} // namespace

NodeTypeInfo swingPhaseNodeType() { return SwingPhaseNode::spec().info(); }

} // namespace kg::nodes
