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
#include "nodes/node_helpers.h"

#include <algorithm>

namespace kg::nodes {
namespace {

class FootLockNode final : public Node {
public:
    bool configure(const ParamValues& p, QString*) override
    {
        calibrate_ = p.string("mode") == QLatin1String("calibrate");
        fixed_ = {p.vec3("left_foot"), p.vec3("right_foot")};
        floorY_ = p.scalar("floor_y");
        reach_ = p.scalar("reach");
        stepTime_ = p.scalar("step_time");
        replant_ = p.boolean("replant");
        margin_ = p.scalar("margin");
        return true;
    }
    void reset() override { initialised_ = false; }
    void adoptState(Node& previous) override
    {
        auto& o = static_cast<FootLockNode&>(previous);
        initialised_ = o.initialised_;
        planted_ = o.planted_;
        offset_ = o.offset_;
        from_ = o.from_;
        to_ = o.to_;
        stepLeft_ = o.stepLeft_;
        limit_ = o.limit_;
    }
    void process(const FrameContext& f, const PortIO& io) override
    {
        const Transform& waist = io.input<Transform>(0);
        const auto& b = io.input<body::BodyDimensions>(1);
        const double yaw = eulerYXZFromQuat(waist.rotation).ry;
        const Quat yawOnly(Eigen::AngleAxisd(yaw, Vec3::UnitY()));
        for (int s = 0; s < 2; ++s) {
            const Vec3 hip = waist.apply(b.limbRoot_local(s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg));
            const Vec3 below(hip.x(), floorY_ + b.ankleHeight, hip.z());
            const double leg = b.thigh[size_t(s)] + b.shank[size_t(s)];
            if (!initialised_) {
                planted_[size_t(s)] = calibrate_ ? below + yawOnly * b.stanceOffset[size_t(s)] : fixed_[size_t(s)];
                offset_[size_t(s)] = yawOnly.conjugate() * (planted_[size_t(s)] - below);
                stepLeft_[size_t(s)] = 0;
                // A stance that already stretches the leg (a staggered rear foot)
                // must not step at once: the foot steps only when the hip gets
                // `margin` farther than it was in the stance.
                limit_[size_t(s)] = std::max(reach_ * leg, (hip - planted_[size_t(s)]).norm() + margin_);
            }
            if (stepLeft_[size_t(s)] <= 0 && replant_ && (hip - planted_[size_t(s)]).norm() > limit_[size_t(s)]) {
                from_[size_t(s)] = planted_[size_t(s)];
                to_[size_t(s)] = below + yawOnly * offset_[size_t(s)];
                stepLeft_[size_t(s)] = std::max(stepTime_, 1e-6);
            }
            bool planted = true;
            if (stepLeft_[size_t(s)] > 0) {
                stepLeft_[size_t(s)] -= f.dt;
                const double u = std::clamp(1.0 - stepLeft_[size_t(s)] / std::max(stepTime_, 1e-6), 0.0, 1.0);
                const double w = u * u * (3 - 2 * u);
                planted_[size_t(s)] = from_[size_t(s)] + w * (to_[size_t(s)] - from_[size_t(s)]);
                planted = stepLeft_[size_t(s)] <= 0;
            }
            io.output<Vec3>(s) = planted_[size_t(s)];
            io.output<Scalar>(2 + s) = planted ? 1.0 : 0.0;
        }
        initialised_ = true;
    }

private:
    bool calibrate_ = true, replant_ = true, initialised_ = false;
    std::array<Vec3, 2> fixed_{}, planted_{}, offset_{}, from_{}, to_{};
    std::array<double, 2> stepLeft_{0, 0}, limit_{0, 0};
    double floorY_ = 0, reach_ = 0.97, stepTime_ = 0.3, margin_ = 0.03;
};

} // namespace


NodeTypeInfo footLockNodeType()
{
    NodeTypeInfo t;
    t.typeName = "body.foot_lock";
    t.displayName = "Foot Lock";
    t.category = "Body";
    t.description = "Planted ankle targets: the body's calibration stance on the first frame (or fixed), re-planted "
                    "with a short step when a hip moves beyond reach * leg length.";
    t.inputs = {port("waist", typeId<Transform>(), "Waist segment."), port("body", typeId<body::BodyDimensions>())};
    t.outputs = {port("left_foot", typeId<Vec3>(), "Left ankle target, world metres."), port("right_foot", typeId<Vec3>()),
                 port("left_planted", typeId<Scalar>(), "1 planted, 0 stepping."), port("right_planted", typeId<Scalar>())};
    ParamSpec replant;
    replant.name = "replant";
    replant.type = ParamType::Bool;
    replant.defaultValue = true;
    replant.description = "Step when a hip gets out of reach.";
    t.params = {enumParam("mode", {"calibrate", "fixed"}, "calibrate", "Where the feet start."),
                vec3Param("left_foot", Vec3(0.09, 0.08, 0), "m", "Left ankle in fixed mode."),
                vec3Param("right_foot", Vec3(-0.09, 0.08, 0), "m", "Right ankle in fixed mode."),
                unboundedScalarParam("floor_y", 0.0, "m", "Floor height in calibrate mode."),
                scalarParam("reach", 0.97, 0.5, 1.0, {}, "Fraction of leg length beyond which a foot steps."),
                scalarParam("margin", 0.03, 0.0, 0.5, "m",
                            "A foot whose stance already exceeds reach steps when the hip gets this much farther."),
                scalarParam("step_time", 0.3, 0.0, 2.0, "s", "Duration of a step."),
                replant};
    t.create = factory<FootLockNode>();
    return t;
}

} // namespace kg::nodes
