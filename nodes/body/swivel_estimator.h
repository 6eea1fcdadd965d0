// What the swivel estimators (body.regression_swivel, body.pole_swivel) share, so
// that one replacing the other (GraphDocument::replaceNode) blends from the old
// one's last outputs instead of jumping:
//  - SwivelEstimator: the interface a replacing node finds on the node it replaces
//    (Node::adoptForeignState, with dynamic_cast): its last four outputs;
//  - SwivelBlend: the one formula-switch blend both use (METHOD.md §4): at a switch
//    the offset previous output - new value is carried and decays linearly to zero
//    over the blend length (frames, or seconds), so the output never jumps;
//  - BlendUnit: the `blend` parameter's list (frames, the paper's; or ms).
//
// Units: degrees (UA), in body::Limb order: left arm, right arm, left leg, right leg,
// exactly as the nodes output them. Thread: scheduler thread (adoptForeignState,
// process); nothing here allocates, locks or touches Qt strings.
#pragma once

#include "graph/param_binding.h"

#include <algorithm>
#include <array>

namespace kg::nodes {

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

} // namespace kg::nodes
