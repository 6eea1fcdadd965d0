// What the swivel estimators (body.regression_swivel, body.pole_swivel, and any
// future one) share, so that one replaces another (GraphDocument::replaceNode) with
// every wire kept and blends from the old one's last outputs instead of jumping:
//  - SwivelIn, SwivelOut, declareSwivelPorts: the one port interface. Every
//    estimator declares exactly these inputs and outputs (names, value types, order)
//    through declareSwivelPorts and indexes its ports with SwivelIn / SwivelOut, so
//    declarations and indices cannot drift and replacementTypes() offers each
//    estimator for every other whatever is wired. An estimator reads the inputs it
//    needs; the others are accepted (their descriptions say so) and ignored;
//  - SwivelEstimator: the interface a replacing node finds on the node it replaces
//    (Node::adoptForeignState, with dynamic_cast): its last four outputs;
//  - SwivelBlend: the one formula-switch blend both use (METHOD.md §4): at a switch
//    the offset previous output - new value is carried and decays linearly to zero
//    over the blend length (frames, or seconds), so the output never jumps;
//  - BlendUnit: the `blend` parameter's list (frames, the paper's; or ms).
//
// Units: degrees (UA), in body::Limb order: left arm, right arm, left leg, right leg,
// exactly as the nodes output them. Thread: SwivelEstimator and SwivelBlend on the
// scheduler thread (adoptForeignState, process), allocating, locking and touching no
// Qt strings; declareSwivelPorts on the control thread (registration).
#pragma once

#include "body/body_value.h"
#include "graph/node.h"
#include "graph/node_spec.h"
#include "graph/param_binding.h"

#include <algorithm>
#include <array>
#include <initializer_list>

namespace kg::nodes {

// The swivel estimators' input ports, in declaration order. Limb-indexed groups
// follow body::Limb order, so leftHand + limb and leftShoulder + limb index them.
struct SwivelIn {
    enum {
        upperState,      // State: the arms' state (body.yaw_state on the shoulder, or a swing phase)
        upperTravel,     // Scalar: the arms' direction of travel, 0/1/2 any/toward side/toward front
        lowerState,      // State: the legs' state (body.yaw_state on the waist)
        lowerTravel,     // Scalar: the legs' direction of travel
        shoulder,        // Transform: shoulder (chest) segment, world
        waist,           // Transform: waist segment, world
        tool,            // Transform: tool segment, world
        leftHand,        // Vec3: effector targets, world metres (the IK's targets):
        rightHand,       //   hands from body.tool_grip,
        leftFoot,        //   ankles from body.foot_lock
        rightFoot,
        body,            // Body: the performer's dimensions
        leftShoulder,    // Vec3: limb roots, world metres, for root_from = input
        rightShoulder,
        leftHip,
        rightHip,
        leftFootFrame,   // Transform: the feet's frames from body.foot_lock (origin the ankle target,
        rightFootFrame,  //   +z the foot's forward axis: its heading, or a foot sensor's orientation)
        count
    };
};
// The outputs: UA per limb (degrees, body::Limb order), then each group's blend
// progress, 0..1: below 1 while a switch (a formula switch, a new set, the hand-over
// from a replaced estimator) is blending, 1 when settled.
struct SwivelOut {
    enum { leftArm, rightArm, leftLeg, rightLeg, upperBlend, lowerBlend, count };
};
static_assert(SwivelIn::leftHand + int(body::Limb::RightLeg) == SwivelIn::rightFoot);
static_assert(SwivelIn::leftShoulder + int(body::Limb::RightLeg) == SwivelIn::rightHip);
static_assert(SwivelIn::leftFootFrame + 1 == SwivelIn::rightFootFrame);
static_assert(SwivelOut::leftArm + int(body::Limb::RightLeg) == SwivelOut::rightLeg);

// Declares SwivelIn's inputs and SwivelOut's outputs on `spec`, in order. `reads`
// lists the inputs the estimator uses; every other input's description says it is
// not read (it is declared so that estimators replace one another).
template <typename N>
void declareSwivelPorts(NodeSpec<N>& spec, std::initializer_list<int> reads)
{
    auto text = [reads](int port, const char* description) {
        const QString d = QString::fromUtf8(description);
        if (std::find(reads.begin(), reads.end(), port) != reads.end())
            return d;
        return (d.isEmpty() ? d : d + QLatin1Char(' '))
            + QStringLiteral("Not read by this estimator (declared so that swivel estimators replace one another).");
    };
    using I = SwivelIn;
    using O = SwivelOut;
    spec.template in<State>(I::upperState, "upper_state", text(I::upperState, "Arms' state (shoulder yaw)."))
        .template in<Scalar>(I::upperTravel, "upper_travel", text(I::upperTravel, "0/1/2 any/toward side/toward front."))
        .template in<State>(I::lowerState, "lower_state", text(I::lowerState, "Legs' state (waist yaw)."))
        .template in<Scalar>(I::lowerTravel, "lower_travel", text(I::lowerTravel, ""))
        .template in<Transform>(I::shoulder, "shoulder", text(I::shoulder, "Shoulder (chest) segment."))
        .template in<Transform>(I::waist, "waist", text(I::waist, "Waist segment."))
        .template in<Transform>(I::tool, "tool", text(I::tool, "Tool segment."))
        .template in<Vec3>(I::leftHand, "left_hand", text(I::leftHand, "Left arm effector target, world metres."))
        .template in<Vec3>(I::rightHand, "right_hand", text(I::rightHand, ""))
        .template in<Vec3>(I::leftFoot, "left_foot", text(I::leftFoot, "Left leg effector target (planted ankle)."))
        .template in<Vec3>(I::rightFoot, "right_foot", text(I::rightFoot, ""))
        .template in<body::BodyDimensions>(I::body, "body", text(I::body, ""))
        .template in<Vec3>(I::leftShoulder, "left_shoulder", text(I::leftShoulder, "Limb roots, world metres (with the estimator's root_from = input)."))
        .template in<Vec3>(I::rightShoulder, "right_shoulder", text(I::rightShoulder, ""))
        .template in<Vec3>(I::leftHip, "left_hip", text(I::leftHip, ""))
        .template in<Vec3>(I::rightHip, "right_hip", text(I::rightHip, ""))
        .template in<Transform>(I::leftFootFrame, "left_foot_frame",
                                text(I::leftFootFrame, "Left foot frame (body.foot_lock): +z the foot's forward axis."))
        .template in<Transform>(I::rightFootFrame, "right_foot_frame", text(I::rightFootFrame, ""))
        .template out<Scalar>(O::leftArm, "left_arm", "UA, degrees.")
        .template out<Scalar>(O::rightArm, "right_arm")
        .template out<Scalar>(O::leftLeg, "left_leg")
        .template out<Scalar>(O::rightLeg, "right_leg")
        .template out<Scalar>(O::upperBlend, "upper_blend", "Blend progress of the arms, 0..1 (1: settled).")
        .template out<Scalar>(O::lowerBlend, "lower_blend");
}

class SwivelEstimator {
public:
    // The outputs of the last frame the node cooked (degrees, body::Limb order).
    virtual std::array<double, 4> lastSwivels() const noexcept = 0;
    // False until the node has cooked a frame (then lastSwivels() means nothing).
    virtual bool hasSwivels() const noexcept = 0;

protected:
    ~SwivelEstimator() = default;
};

enum class BlendUnit { Frames, Ms };
inline constexpr EnumName<BlendUnit> kBlendUnits[] = {{BlendUnit::Frames, "frames"}, {BlendUnit::Ms, "ms"}};

// One output's blend. `length` and `step` share a unit: frames (step 1 per frame) or
// seconds (step dt).
struct SwivelBlend {
    double offset = 0.0;      // previous output - new value, at the switch
    double remaining = 0.0;   // blend length still to go

    void start(double previousOutput, double target, double length) noexcept
    {
        offset = previousOutput - target;
        remaining = length;
    }
    // This frame's output for the estimator's own value `target`: target + offset *
    // remaining / length (the whole offset on the switch frame, none once the length
    // has passed); then one step on. *weight: the offset's weight this frame, 0..1.
    double apply(double target, double length, double step, double* weight = nullptr) noexcept
    {
        const double w = (length > 0 && remaining > 0) ? remaining / length : 0.0;
        if (remaining > 0)
            remaining = std::max(0.0, remaining - step);
        if (weight)
            *weight = w;
        return w > 0 ? target + offset * w : target;
    }
};

// The hand-over blend of a swivel estimator's four outputs: after it replaced another
// estimator (adopt) or got a new model or set (startFrom), the next frame starts each
// limb's SwivelBlend from those outputs. Lives in the node's state (carried across
// plan swaps). Scheduler thread; no allocation.
struct SwivelHandOver {
    std::array<SwivelBlend, 4> blend{};
    bool pending = false;
    std::array<double, 4> from{0, 0, 0, 0};

    void startFrom(const std::array<double, 4>& outputs) noexcept
    {
        from = outputs;
        pending = true;
    }
    // From the replaced node's last outputs, when it is a swivel estimator that cooked.
    void adopt(const Node& previous) noexcept
    {
        const auto* other = dynamic_cast<const SwivelEstimator*>(&previous);
        if (other && other->hasSwivels())
            startFrom(other->lastSwivels());
    }
    // Limb l's output this frame for the estimator's own value `target` (SwivelBlend::apply).
    double apply(int l, double target, double length, double step, double* weight) noexcept
    {
        SwivelBlend& b = blend[size_t(l)];
        if (pending)
            b.start(from[size_t(l)], target, length);
        return b.apply(target, length, step, weight);
    }
    // Call once every limb has been applied this frame.
    void frameDone() noexcept { pending = false; }
};

} // namespace kg::nodes
