// body.foot_lock: floor contacts for the feet (METHOD.md: the feet are fixed), and
// the feet's frames; with a foot sensor per shoe, the sensed ankles.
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
// calibrated offset from the hip, turned with the waist's yaw (stance_turns, the
// default) or as calibrated in the world (stance_turns = false: better on a turn in
// place, worse on a lunge; docs/accuracy.md). While stepping the foot is reported
// not planted.
//
// Foot sensors (optional inputs left_ankle / right_ankle, TrackerSample, world): a
// usable sample (valid, finite: body/foot_sensor.h) gives the ankle target
// directly, sensor pose applied to sensor_offset (metres in the sensor's frame, the
// left foot's; the right foot mirrors x; 0 for the virtual capture, whose sensors
// sit on the ankle joint), calibrated on the sensor's first usable sample (the
// calibration pose) as sensor_calibration says (body/foot_sensor.h): none (as
// given), floor (moved vertically so the ankle is at floor_y + the body's ankle
// height: a sensor on the shoe, its horizontal lever measured or 0) or stance (the
// ankle where the calibration stance puts it: nothing measured). The
// foot then counts as planted while the sensed ankle is slower than planted_speed.
// A sensor present on the first frame also gives the calibration stance (the offset
// from the hip and the step limit above). Unconnected, invalid or not finite: the
// rule above. A sensor that drops out leaves the foot where it last put it, and the
// re-plant rule carries on from there; when it comes back the foot moves to it over
// step_time (smoothstep; not planted meanwhile) instead of jumping.
//
// Foot frames (left_foot_frame / right_foot_frame, world): origin = the ankle
// target, +z the foot's forward axis, +y up. With a sensor: the sensor's rotation
// times an offset calibrated on its first usable sample so that the frame then
// equals the pelvis heading frame (the waist's yaw only: the run starts in the
// calibration pose). Without one: the pelvis heading frame of the moment the foot
// was last placed (calibration; a step turns it, with the step's smoothstep weight,
// to the pelvis heading at its landing), so a foot that has not stepped keeps its
// heading while the pelvis turns. After a dropout the last sensed frame is held
// until a step turns it.
//
// Without sensors every output but the frames is exactly what the node gave before
// it had sensor inputs. State (planted points, step progress, headings, the
// sensors' calibration and blend) is carried across plan swaps.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/euler.h"
#include "body/foot_sensor.h"
#include "graph/node_spec.h"

#include <algorithm>

namespace kg::nodes {
namespace {

enum class Mode { Calibrate, Fixed };
constexpr EnumName<Mode> kModes[] = {{Mode::Calibrate, "calibrate"}, {Mode::Fixed, "fixed"}};
using body::FootSensorCalibration;
constexpr EnumName<FootSensorCalibration> kSensorCalibrations[] = {
    {FootSensorCalibration::None, "none"}, {FootSensorCalibration::Floor, "floor"}, {FootSensorCalibration::Stance, "stance"}};

struct FootLockState {
    bool initialised = false;
    std::array<Vec3, 2> planted{Vec3::Zero(), Vec3::Zero()}, offset{Vec3::Zero(), Vec3::Zero()},
        from{Vec3::Zero(), Vec3::Zero()}, to{Vec3::Zero(), Vec3::Zero()};
    std::array<double, 2> stepLeft{0, 0}, limit{0, 0};
    std::array<Quat, 2> heading{Quat::Identity(), Quat::Identity()}, headingFrom{Quat::Identity(), Quat::Identity()};
    std::array<body::FootSensorTrack, 2> sensor{};
    Quat calibrationYaw = Quat::Identity();   // the pelvis heading on the first frame
};

class FootLockNode final : public SpecNode<FootLockNode, FootLockState> {
public:
    struct In { enum { waist, body, leftAnkle, rightAnkle }; };
    struct Out { enum { leftFoot, rightFoot, leftPlanted, rightPlanted, leftFootFrame, rightFootFrame }; };
    static NodeSpec<FootLockNode> spec();

    void process(const FrameContext& f, const PortIO& io) override
    {
        const Transform& waist = io.input<Transform>(In::waist);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        const double yaw = body::eulerYXZFromQuat(waist.rotation).ry;
        const Quat yawOnly(Eigen::AngleAxisd(yaw, Vec3::UnitY()));
        bool poisoned = false;   // a sample marked valid that is not finite
        for (int s = 0; s < 2; ++s) {
            const Vec3 hip = waist.apply(b.limbRoot_ls(s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg));
            const Vec3 below(hip.x(), floorY_ + b.ankleHeight, hip.z());
            const double leg = b.thigh[size_t(s)] + b.shank[size_t(s)];
            const TrackerSample& sample = io.input<TrackerSample>(In::leftAnkle + s);
            const bool sensed = body::footSensorUsable(sample);
            poisoned = poisoned || (sample.valid && !sensed);
            const Vec3 stance = below + yawOnly * b.stanceOffset[size_t(s)];
            body::FootSensorTrack& track = state_.sensor[size_t(s)];
            if (sensed)
                body::updateFootSensorOffset(track, sensorCalibration_, sample.pose, body::footSensorOffset(sensorOffset_, s),
                                             stance, floorY_ + b.ankleHeight);
            if (!state_.initialised) {
                state_.planted[size_t(s)] = sensed ? sample.pose.rotation.normalized() * track.offset + sample.pose.position
                                          : calibrate_ ? stance
                                                       : fixed_[size_t(s)];
                state_.offset[size_t(s)] = yawOnly.conjugate() * (state_.planted[size_t(s)] - below);
                state_.stepLeft[size_t(s)] = 0;
                state_.heading[size_t(s)] = yawOnly;
                state_.calibrationYaw = yawOnly;
                // A stance that already stretches the leg (a staggered rear foot)
                // must not step at once: the foot steps only when the hip gets
                // `margin` farther than it was in the stance.
                state_.limit[size_t(s)] = std::max(reach_ * leg, (hip - state_.planted[size_t(s)]).norm() + margin_);
            }
            bool planted = true;
            if (sensed) {
                const body::FootSensorFrame r = body::followFootSensor(
                    track, sample.pose, yawOnly, state_.planted[size_t(s)],
                    state_.heading[size_t(s)], state_.initialised, f.dt, stepTime_, plantedSpeed_);
                state_.planted[size_t(s)] = r.ankle;
                state_.heading[size_t(s)] = r.rotation;
                state_.stepLeft[size_t(s)] = 0;
                planted = r.planted;
            } else {
                body::loseFootSensor(track);
                if (state_.stepLeft[size_t(s)] <= 0 && replant_ && (hip - state_.planted[size_t(s)]).norm() > state_.limit[size_t(s)]) {
                    state_.from[size_t(s)] = state_.planted[size_t(s)];
                    state_.to[size_t(s)] = below + (stanceTurns_ ? yawOnly : state_.calibrationYaw) * state_.offset[size_t(s)];
                    state_.headingFrom[size_t(s)] = state_.heading[size_t(s)];
                    state_.stepLeft[size_t(s)] = std::max(stepTime_, 1e-6);
                }
                if (state_.stepLeft[size_t(s)] > 0) {
                    state_.stepLeft[size_t(s)] -= f.dt;
                    const double u = std::clamp(1.0 - state_.stepLeft[size_t(s)] / std::max(stepTime_, 1e-6), 0.0, 1.0);
                    const double w = u * u * (3 - 2 * u);
                    state_.planted[size_t(s)] = state_.from[size_t(s)] + w * (state_.to[size_t(s)] - state_.from[size_t(s)]);
                    // The heading turns with the step to the pelvis's at its landing.
                    state_.heading[size_t(s)] = state_.headingFrom[size_t(s)].slerp(w, yawOnly).normalized();
                    planted = state_.stepLeft[size_t(s)] <= 0;
                }
            }
            io.output<Vec3>(Out::leftFoot + s) = state_.planted[size_t(s)];
            io.output<Scalar>(Out::leftPlanted + s) = planted ? 1.0 : 0.0;
            io.output<Transform>(Out::leftFootFrame + s) = Transform{state_.planted[size_t(s)], state_.heading[size_t(s)]};
        }
        state_.initialised = true;
        if (poisoned)
            reportProblem("foot sensor sample not finite; using the planting rule");
        else
            clearProblem();
    }

private:
    bool configured(QString*) override
    {
        calibrate_ = mode_ == Mode::Calibrate;
        fixed_ = {leftFoot_, rightFoot_};
        return true;
    }

    // The parameters: configure() writes each from the spec below (its default when
    // the graph does not set it), so the defaults live there only; zero until then.
    Mode mode_{};
    Vec3 leftFoot_ = Vec3::Zero(), rightFoot_ = Vec3::Zero();
    bool replant_ = false, stanceTurns_ = false;
    Vec3 sensorOffset_ = Vec3::Zero();
    FootSensorCalibration sensorCalibration_{};
    double floorY_ = 0, reach_ = 0, stepTime_ = 0, margin_ = 0, plantedSpeed_ = 0;
    // Derived in configured().
    bool calibrate_ = false;
    std::array<Vec3, 2> fixed_{};
};

NodeSpec<FootLockNode> FootLockNode::spec()
{
    using N = FootLockNode;
    return NodeSpec<N>("body.foot_lock", "Foot Lock", "Body",
                       "Planted ankle targets: the body's calibration stance on the first frame (or fixed), re-planted "
                       "with a short step when a hip moves beyond reach * leg length; or, with a foot sensor on the "
                       "shoe, the sensed ankle. Also the feet's frames (+z forward, +y up).")
        .in<Transform>(In::waist, "waist", "Waist segment.")
        .in<body::BodyDimensions>(In::body, "body")
        .in<TrackerSample>(In::leftAnkle, "left_ankle",
                           "Optional foot sensor on the left shoe (world). Unconnected, invalid or not finite: "
                           "the planting rule.")
        .in<TrackerSample>(In::rightAnkle, "right_ankle", "Optional foot sensor on the right shoe.")
        .out<Vec3>(Out::leftFoot, "left_foot", "Left ankle target, world metres.")
        .out<Vec3>(Out::rightFoot, "right_foot")
        .out<Scalar>(Out::leftPlanted, "left_planted",
                     "1 planted, 0 stepping (with a sensor: 0 while the sensed ankle is faster than planted_speed).")
        .out<Scalar>(Out::rightPlanted, "right_planted")
        .out<Transform>(Out::leftFootFrame, "left_foot_frame",
                        "Left foot frame, world: origin the ankle target, +z forward, +y up (the sensor's "
                        "orientation, or the pelvis heading when the foot was placed).")
        .out<Transform>(Out::rightFootFrame, "right_foot_frame")
        .choice("mode", &N::mode_, kModes, Mode::Calibrate, "Where the feet start.")
        .vec3("left_foot", &N::leftFoot_, Vec3(0.09, 0.08, 0), {-10.0, 10.0}, "m", "Left ankle in fixed mode.")
        .vec3("right_foot", &N::rightFoot_, Vec3(-0.09, 0.08, 0), {-10.0, 10.0}, "m", "Right ankle in fixed mode.")
        .scalar("floor_y", &N::floorY_, 0.0, {-10.0, 10.0}, "m", "Floor height in calibrate mode.")
        .scalar("reach", &N::reach_, 0.97, {0.5, 1.0}, {}, "Fraction of leg length beyond which a foot steps.")
        .scalar("margin", &N::margin_, 0.03, {0.0, 0.5}, "m",
                "A foot whose stance already exceeds reach steps when the hip gets this much farther.")
        .scalar("step_time", &N::stepTime_, 0.3, {0.0, 2.0}, "s", "Duration of a step.")
        .boolean("replant", &N::replant_, true, "Step when a hip gets out of reach.")
        .boolean("stance_turns", &N::stanceTurns_, true,
                 "A re-planted foot lands at its calibrated offset from the hip turned with the pelvis (else as calibrated, in the world).")
        .vec3("sensor_offset", &N::sensorOffset_, Vec3::Zero(), {-1.0, 1.0}, "m",
              "The left ankle in the left foot sensor's frame (the right foot mirrors x). 0: the sensor on the ankle "
              "joint (virtual capture); a real sensor on the shoe needs its offset measured, or sensor_calibration.")
        .choice("sensor_calibration", &N::sensorCalibration_, kSensorCalibrations, FootSensorCalibration::None,
                "How a foot sensor's offset is set on its first sample (the calibration pose): none (sensor_offset as "
                "given), floor (moved vertically so the ankle is at floor_y + the body's ankle height; the horizontal "
                "lever as given), stance (the ankle where the calibration stance puts it). Taken at the run's start: "
                "a change applies from the next run (stop and start it).")
        .scalar("planted_speed", &N::plantedSpeed_, 0.3, {0.0, 10.0}, "m/s",
                "With a sensor: the foot is planted while the sensed ankle is slower than this.");
}

} // namespace

NodeTypeInfo footLockNodeType() { return FootLockNode::spec().info(); }

} // namespace kg::nodes
