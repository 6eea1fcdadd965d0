// One-Euro filtering of a rigid pose (position and rotation), built on the SDK's
// scalar filter (graph/one_euro.h). Plain structs: no allocation, no Qt, so they run on
// the scheduler thread inside a node's state.
//
// Position: one scalar filter per axis (metres; beta in Hz per m/s).
// Rotation: the same rule on the angle between the new rotation and the last output:
//   speed = angle(y_prev, x) / dt, low-passed at derivativeCutoff (rad/s)
//   fc = minCutoff + rotationBeta * speed,  y = slerp(y_prev, x, alpha(fc, dt))
// x is taken in y_prev's hemisphere first (q and -q are one rotation).
#pragma once

#include "graph/one_euro.h"
#include "graph/value_types.h"

#include <cmath>

namespace kinegraph_examples {

struct OneEuroSettings {
    double minCutoff = 1.5;         // Hz
    double beta = 0.5;              // Hz per m/s (position), or per unit/s (a scalar)
    double rotationBeta = 0.3;      // Hz per rad/s
    double derivativeCutoff = 1.0;  // Hz
};

struct RotationOneEuro {
    bool started = false;
    kg::Quat y = kg::Quat::Identity();
    double speed = 0.0;   // rad/s, low-passed

    kg::Quat filter(const kg::Quat& x, double dt, const OneEuroSettings& s)
    {
        if (!started || !(dt > 0) || !x.coeffs().allFinite()) {
            started = x.coeffs().allFinite();
            y = x;
            speed = 0.0;
            return x;
        }
        kg::Quat same = x;
        if (y.dot(same) < 0)
            same.coeffs() = -same.coeffs();
        const double rawSpeed = y.angularDistance(same) / dt;
        speed += kg::OneEuroFilter::alpha(s.derivativeCutoff, dt) * (rawSpeed - speed);
        const double cutoff = s.minCutoff + s.rotationBeta * speed;
        y = y.slerp(kg::OneEuroFilter::alpha(cutoff, dt), same).normalized();
        return y;
    }
};

struct PoseOneEuro {
    kg::OneEuroFilter axes[3];
    RotationOneEuro rotation;

    kg::Transform filter(const kg::Transform& x, double dt, const OneEuroSettings& s)
    {
        kg::Transform out;
        for (int i = 0; i < 3; ++i) {
            axes[i].minCutoff = s.minCutoff;
            axes[i].beta = s.beta;
            axes[i].derivativeCutoff = s.derivativeCutoff;
            out.position[i] = axes[i].filter(x.position[i], dt);
        }
        out.rotation = rotation.filter(x.rotation, dt, s);
        return out;
    }
    // The next filter() passes its pose through and starts again from it.
    void restart()
    {
        for (kg::OneEuroFilter& a : axes)
            a.started = false;
        rotation.started = false;
    }
};

} // namespace kinegraph_examples
