// body.foot_lock: fixed floor contacts for the feet (METHOD.md: the feet are fixed).
//
// Calibration: mode "calibrate" plants each ankle, on the first frame of a run, at
// the body's calibration stance: the point below its hip at floor_y + the body's
// ankle height, plus the body's stanceOffset turned with the waist's heading (a
// zero offset -- the default body -- puts the feet straight below the hips; a
// body measured from mocap carries the take's staggered stance); mode "fixed" uses
// the left_foot / right_foot parameters. Re-planting (real takes step): when a hip gets
// farther from its planted ankle than reach * (thigh + shank) -- or, for a foot
// whose calibrated stance is already that far (a staggered rear foot), than its
// calibrated distance + margin -- the foot steps: it
// moves over step_time seconds (smoothstep) to the point below the hip plus its
// calibrated offset from the hip, turned with the waist's yaw. While stepping the
// foot is reported not planted. State (planted points, step progress) is carried
// across plan swaps.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/euler.h"
#include "graph/node_spec.h"

#include <algorithm>

namespace kg::nodes {
namespace {

enum class Mode { Calibrate, Fixed };
constexpr EnumName<Mode> kModes[] = {{Mode::Calibrate, "calibrate"}, {Mode::Fixed, "fixed"}};

struct FootLockState {
    bool initialised = false;
    std::array<Vec3, 2> planted{Vec3::Zero(), Vec3::Zero()}, offset{Vec3::Zero(), Vec3::Zero()},
        from{Vec3::Zero(), Vec3::Zero()}, to{Vec3::Zero(), Vec3::Zero()};
    std::array<double, 2> stepLeft{0, 0}, limit{0, 0};
};

class FootLockNode final : public SpecNode<FootLockNode, FootLockState> {
public:
    struct In { enum { waist, body }; };
    struct Out { enum { leftFoot, rightFoot, leftPlanted, rightPlanted }; };
    static NodeSpec<FootLockNode> spec();

    void process(const FrameContext& f, const PortIO& io) override
    {
        const Transform& waist = io.input<Transform>(In::waist);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        const double yaw = body::eulerYXZFromQuat(waist.rotation).ry;
        const Quat yawOnly(Eigen::AngleAxisd(yaw, Vec3::UnitY()));
        for (int s = 0; s < 2; ++s) {
            const Vec3 hip = waist.apply(b.limbRoot_ls(s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg));
            const Vec3 below(hip.x(), floorY_ + b.ankleHeight, hip.z());
            const double leg = b.thigh[size_t(s)] + b.shank[size_t(s)];
            if (!state_.initialised) {
                state_.planted[size_t(s)] = calibrate_ ? below + yawOnly * b.stanceOffset[size_t(s)] : fixed_[size_t(s)];
                state_.offset[size_t(s)] = yawOnly.conjugate() * (state_.planted[size_t(s)] - below);
                state_.stepLeft[size_t(s)] = 0;
                // A stance that already stretches the leg (a staggered rear foot)
                // must not step at once: the foot steps only when the hip gets
                // `margin` farther than it was in the stance.
                state_.limit[size_t(s)] = std::max(reach_ * leg, (hip - state_.planted[size_t(s)]).norm() + margin_);
            }
            if (state_.stepLeft[size_t(s)] <= 0 && replant_ && (hip - state_.planted[size_t(s)]).norm() > state_.limit[size_t(s)]) {
                state_.from[size_t(s)] = state_.planted[size_t(s)];
                state_.to[size_t(s)] = below + yawOnly * state_.offset[size_t(s)];
                state_.stepLeft[size_t(s)] = std::max(stepTime_, 1e-6);
            }
            bool planted = true;
            if (state_.stepLeft[size_t(s)] > 0) {
                state_.stepLeft[size_t(s)] -= f.dt;
                const double u = std::clamp(1.0 - state_.stepLeft[size_t(s)] / std::max(stepTime_, 1e-6), 0.0, 1.0);
                const double w = u * u * (3 - 2 * u);
                state_.planted[size_t(s)] = state_.from[size_t(s)] + w * (state_.to[size_t(s)] - state_.from[size_t(s)]);
                planted = state_.stepLeft[size_t(s)] <= 0;
            }
            io.output<Vec3>(Out::leftFoot + s) = state_.planted[size_t(s)];
            io.output<Scalar>(Out::leftPlanted + s) = planted ? 1.0 : 0.0;
        }
        state_.initialised = true;
    }

private:
    bool configured(QString*) override
    {
        calibrate_ = mode_ == Mode::Calibrate;
        fixed_ = {leftFoot_, rightFoot_};
        return true;
    }

    Mode mode_ = Mode::Calibrate;
    Vec3 leftFoot_ = Vec3::Zero(), rightFoot_ = Vec3::Zero();
    bool calibrate_ = true, replant_ = true;
    std::array<Vec3, 2> fixed_{};
    double floorY_ = 0, reach_ = 0.97, stepTime_ = 0.3, margin_ = 0.03;
};

NodeSpec<FootLockNode> FootLockNode::spec()
{
    using N = FootLockNode;
    return NodeSpec<N>("body.foot_lock", "Foot Lock", "Body",
                       "Planted ankle targets: the body's calibration stance on the first frame (or fixed), re-planted "
                       "with a short step when a hip moves beyond reach * leg length.")
        .in<Transform>(In::waist, "waist", "Waist segment.")
        .in<body::BodyDimensions>(In::body, "body")
        .out<Vec3>(Out::leftFoot, "left_foot", "Left ankle target, world metres.")
        .out<Vec3>(Out::rightFoot, "right_foot")
        .out<Scalar>(Out::leftPlanted, "left_planted", "1 planted, 0 stepping.")
        .out<Scalar>(Out::rightPlanted, "right_planted")
        .choice("mode", &N::mode_, kModes, Mode::Calibrate, "Where the feet start.")
        .vec3("left_foot", &N::leftFoot_, Vec3(0.09, 0.08, 0), {-10.0, 10.0}, "m", "Left ankle in fixed mode.")
        .vec3("right_foot", &N::rightFoot_, Vec3(-0.09, 0.08, 0), {-10.0, 10.0}, "m", "Right ankle in fixed mode.")
        .scalar("floor_y", &N::floorY_, 0.0, {-10.0, 10.0}, "m", "Floor height in calibrate mode.")
        .scalar("reach", &N::reach_, 0.97, {0.5, 1.0}, {}, "Fraction of leg length beyond which a foot steps.")
        .scalar("margin", &N::margin_, 0.03, {0.0, 0.5}, "m",
                "A foot whose stance already exceeds reach steps when the hip gets this much farther.")
        .scalar("step_time", &N::stepTime_, 0.3, {0.0, 2.0}, "s", "Duration of a step.")
        .boolean("replant", &N::replant_, true, "Step when a hip gets out of reach.");
}

} // namespace

NodeTypeInfo footLockNodeType() { return FootLockNode::spec().info(); }

} // namespace kg::nodes
