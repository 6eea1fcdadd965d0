// body.pole_swivel: a geometric swivel rule, no fitting (the "heuristic" baseline of
// kinegraph-cli eval). Each limb's mid joint is put in the plane through the limb
// axis (root -> effector) that contains a pole direction; the output is that
// plane's UA (phi of swivel.h minus the body's calibration swivel), so it drops in
// where body.regression_swivel's outputs go.
//
// Poles (world, unit):
//   knees (METHOD.md §8: between the planted foot's forward axis and the pelvis's):
//     pole = unit(w * foot + (1 - w) * pelvis), w = foot_weight, pelvis = the waist's
//     +z made horizontal, foot = the foot's heading: the pelvis heading, turned
//     outward by toe_out, as it was when the foot was last placed. A foot counts as
//     moving while its target moves faster than step_speed; then its heading turns
//     toward the pelvis's with time constant follow_time (continuous: no jump when a
//     step starts), and it is kept within max_foot_turn of the pelvis heading
//     (180: unbounded, the default). (The three trackers carry no foot orientation, so the foot's
//     forward axis is the heading the pelvis had when the foot landed.) That is
//     foot_heading = memory, the default. With foot_heading = frame the foot is the
//     +z axis of the left_foot_frame / right_foot_frame input (body.foot_lock's foot
//     frame: a foot sensor's orientation, or the pelvis heading when the foot was
//     placed), as it is (not made horizontal); toe_out, step_speed and
//     follow_time then do not apply.
//   elbows: the elbow hangs: pole = unit(world down + arm_out * the chest's outward
//     axis (+x for the left arm, -x for the right)).
// A pole (nearly) along the limb axis gives no plane: the last frame's UA is held.
// Zero (zero): UA = phi - the body's calibration swivel (body, the default), or
// phi - this rule's own phi on the first frame that gives a plane (first_frame:
// 0 there; the run starts in the calibration pose), on every limb.
// Roots: the body's limb roots on the segments, or the root inputs with
// root_from = input (as body.two_bone_ik). State (foot headings, last targets, last
// UA) is carried across plan swaps.
//
// Ports: the swivel estimators' interface (swivel_estimator.h: SwivelIn, SwivelOut).
// Reads the shoulder and waist segments, the effector targets (left_hand ..
// right_foot), body, the limb roots (left_shoulder .. right_hip, with
// root_from = input only) and the foot frames (with foot_heading = frame only);
// upper_state, upper_travel, lower_state, lower_travel and
// tool are accepted unread, so this node can replace a body.regression_swivel (and
// back) with every wire kept. upper_blend / lower_blend: the progress of the
// hand-over blend below (the arms' and the legs' slowest, 0..1), 1 when settled,
// and always 1 when this node replaced nothing.
//
// Replacing another swivel estimator (a body.regression_swivel swapped for this node
// under the same id, GraphDocument::replaceNode): the first frame's outputs start a
// blend from that node's last outputs, exactly as body.regression_swivel blends a
// formula switch (offset = its last output - this node's UA, decaying linearly to
// zero over `blend_frames` frames or `blend_ms` ms). Otherwise nothing is blended.
#include "body_nodes.h"
#include "swivel_estimator.h"

#include "body/body_value.h"
#include "body/swivel.h"
#include "body/swivel_features.h"
#include "graph/node_spec.h"
#include "root_from.h"

#include <cmath>
#include <numbers>

namespace kg::nodes {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

enum class FootHeading { Memory, Frame };
constexpr EnumName<FootHeading> kFootHeadings[] = {{FootHeading::Memory, "memory"}, {FootHeading::Frame, "frame"}};
enum class Zero { Body, FirstFrame };
constexpr EnumName<Zero> kZeros[] = {{Zero::Body, "body"}, {Zero::FirstFrame, "first_frame"}};

struct PoleState {
    bool initialised = false;
    std::array<Vec3, 2> footHeading{Vec3::UnitZ(), Vec3::UnitZ()}, lastFoot{Vec3::Zero(), Vec3::Zero()};
    std::array<double, 4> ua{0, 0, 0, 0};       // the rule's UA (held when there is no plane)
    std::array<double, 4> phi0{0, 0, 0, 0};     // zero = first_frame: the rule's first phi, degrees
    std::array<bool, 4> havePhi0{false, false, false, false};
    std::array<double, 4> output{0, 0, 0, 0};   // what was output: ua, blended after a swap
    SwivelHandOver handOver;                    // from a replaced estimator's last outputs
};

class PoleSwivelNode final : public SpecNode<PoleSwivelNode, PoleState>, public SwivelEstimator {
public:
    // Limb-indexed ports follow body::Limb order (left arm, right arm, left leg, right leg).
    using In = SwivelIn;
    using Out = SwivelOut;
    static NodeSpec<PoleSwivelNode> spec();

    void adoptForeignState(Node& previous) override { state_.handOver.adopt(previous); }
    std::array<double, 4> lastSwivels() const noexcept override { return state_.output; }
    bool hasSwivels() const noexcept override { return state_.initialised; }

    void process(const FrameContext& f, const PortIO& io) override
    {
        const Transform& chest = io.input<Transform>(In::shoulder);
        const Transform& waist = io.input<Transform>(In::waist);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        const Vec3 pelvis = body::horizontalUnit(waist.rotation * Vec3::UnitZ(), Vec3::UnitZ());
        for (int s = 0; s < 2; ++s) {
            const Vec3& foot = io.input<Vec3>(In::leftFoot + s);
            const double out = s == 0 ? toeOut_ : -toeOut_;   // left foot turns to +x (left)
            const Vec3 turned = Quat(Eigen::AngleAxisd(out, Vec3::UnitY())) * pelvis;
            Vec3& heading = state_.footHeading[size_t(s)];
            heading = !state_.initialised ? turned
                                          : body::followFootHeading(heading, turned, (foot - state_.lastFoot[size_t(s)]).norm(),
                                                                    f.dt, stepSpeed_, followTime_);
            // Never farther from the pelvis heading than max_foot_turn (180: no bound).
            const double away = std::atan2(turned.cross(heading).y(), turned.dot(heading));
            if (std::abs(away) > maxFootTurn_)
                heading = Quat(Eigen::AngleAxisd(away > 0 ? maxFootTurn_ : -maxFootTurn_, Vec3::UnitY())) * turned;
            state_.lastFoot[size_t(s)] = foot;
        }
        state_.initialised = true;
        double progress[2] = {1.0, 1.0};   // arms, legs
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::Limb limb = body::Limb(l);
            const bool arm = body::isArm(limb);
            const int side = int(body::sideOf(limb));
            const Transform& seg = arm ? chest : waist;
            const Vec3 root = rootFrom_ == RootFrom::Input ? io.input<Vec3>(In::leftShoulder + l) : seg.apply(b.limbRoot_ls(limb));
            const Vec3& end = io.input<Vec3>(In::leftHand + l);
            Vec3 pole;
            if (arm) {
                const Vec3 outward = seg.rotation * Vec3(side == 0 ? 1.0 : -1.0, 0, 0);
                pole = Vec3(0, -1, 0) + armOut_ * outward;
            } else if (frameHeading_) {
                const Vec3 foot = io.input<Transform>(In::leftFootFrame + side).rotation * Vec3::UnitZ();
                pole = footWeight_ * foot + (1.0 - footWeight_) * pelvis;
            } else {
                pole = footWeight_ * state_.footHeading[size_t(side)] + (1.0 - footWeight_) * pelvis;
            }
            double phi = 0.0;
            if (body::poleSwivelAngle(limb, root, end, pole, seg.rotation, &phi)) {   // no plane: the last UA is held
                if (zeroFirstFrame_) {
                    if (!state_.havePhi0[size_t(l)]) {
                        state_.phi0[size_t(l)] = phi / kDeg;
                        state_.havePhi0[size_t(l)] = true;
                    }
                    state_.ua[size_t(l)] = std::remainder(phi / kDeg - state_.phi0[size_t(l)], 360.0);
                } else {
                    state_.ua[size_t(l)] = std::remainder(phi / kDeg - b.calibrationSwivel[size_t(l)], 360.0);
                }
            }
            double w = 0.0;
            state_.output[size_t(l)] = state_.handOver.apply(l, state_.ua[size_t(l)], blendLength_, byTime_ ? f.dt : 1.0, &w);
            progress[arm ? 0 : 1] = std::min(progress[arm ? 0 : 1], 1.0 - w);
            io.output<Scalar>(Out::leftArm + l) = state_.output[size_t(l)];
        }
        io.output<Scalar>(Out::upperBlend) = progress[0];
        io.output<Scalar>(Out::lowerBlend) = progress[1];
        state_.handOver.frameDone();
    }

private:
    bool configured(QString*) override
    {
        toeOut_ = toeOutDeg_ * kDeg;
        maxFootTurn_ = maxFootTurnDeg_ * kDeg;
        byTime_ = blendUnit_ == BlendUnit::Ms;
        frameHeading_ = footHeading_ == FootHeading::Frame;
        zeroFirstFrame_ = zero_ == Zero::FirstFrame;
        blendLength_ = byTime_ ? blendMs_ / 1000.0 : double(blendFrames_);
        return true;
    }

    BlendUnit blendUnit_ = BlendUnit::Frames;
    int blendFrames_ = 5;
    double blendMs_ = 100;
    bool byTime_ = false;
    double blendLength_ = 5;   // frames, or seconds with byTime_
    double footWeight_ = 0.5, toeOutDeg_ = 0, toeOut_ = 0, maxFootTurnDeg_ = 180.0, maxFootTurn_ = std::numbers::pi, stepSpeed_ = 0.25, followTime_ = 0.1, armOut_ = 0.3;
    RootFrom rootFrom_ = RootFrom::Segment;
    FootHeading footHeading_ = FootHeading::Memory;
    Zero zero_ = Zero::Body;
    bool frameHeading_ = false, zeroFirstFrame_ = false;
};

NodeSpec<PoleSwivelNode> PoleSwivelNode::spec()
{
    using N = PoleSwivelNode;
    NodeSpec<N> spec("body.pole_swivel", "Pole Swivel", "Body",
                     "Geometric UA, no fitting: knees toward a direction between the foot's heading (the pelvis heading "
                     "when the foot was placed, or the foot frame's forward axis) and the pelvis's forward axis; elbows "
                     "hanging down, tilted outward.");
    declareSwivelPorts(spec, {In::shoulder, In::waist, In::leftHand, In::rightHand, In::leftFoot, In::rightFoot, In::body,
                              In::leftShoulder, In::rightShoulder, In::leftHip, In::rightHip, In::leftFootFrame,
                              In::rightFootFrame});
    return spec
        .scalar("foot_weight", &N::footWeight_, 0.5, {0.0, 1.0}, {}, "Knee pole: weight of the foot's heading (rest: pelvis).")
        .choice("foot_heading", &N::footHeading_, kFootHeadings, FootHeading::Memory,
                "The foot's heading: remembered from the pelvis when the foot moves (memory), or the +z axis of the "
                "foot frame inputs (frame: body.foot_lock's frames, a foot sensor's orientation).")
        .choice("zero", &N::zero_, kZeros, Zero::Body,
                "UA relative to the body's calibration swivel (body) or to this rule's own swivel on the first frame "
                "(first_frame: 0 there).")
        .scalar("toe_out", &N::toeOutDeg_, 0.0, {-45.0, 45.0}, "deg", "Foot heading turned outward from the pelvis's.")
        .scalar("step_speed", &N::stepSpeed_, 0.25, {0.0, 10.0}, "m/s", "A foot target faster than this is stepping.")
        .scalar("follow_time", &N::followTime_, 0.1, {0.0, 5.0}, "s", "How fast a moving foot's heading turns to the pelvis's.")
        .scalar("max_foot_turn", &N::maxFootTurnDeg_, 180.0, {0.0, 180.0}, "deg",
                "The remembered foot heading is kept within this of the pelvis heading (memory mode; 180: no bound).")
        .scalar("arm_out", &N::armOut_, 0.3, {-2.0, 2.0}, {}, "Elbow pole: outward tilt added to world down.")
        .choice("root_from", &N::rootFrom_, kRootFrom, RootFrom::Segment,
                "Limb roots from the segments and body offsets, or from the root inputs.")
        .choice("blend", &N::blendUnit_, kBlendUnits, BlendUnit::Frames,
                "Blend after replacing another swivel node measured in frames or time.")
        .integer("blend_frames", &N::blendFrames_, 5, {0, 240}, {},
                 "Blend from the replaced swivel node's last outputs, in frames (mode frames).")
        .scalar("blend_ms", &N::blendMs_, 100.0, {0.0, 2000.0}, "ms",
                "Blend from the replaced swivel node's last outputs, in milliseconds (mode ms).");
}

} // namespace

NodeTypeInfo poleSwivelNodeType() { return PoleSwivelNode::spec().info(); }

} // namespace kg::nodes
