// The One-Euro filter (Casiez, Roussel and Vogel, CHI 2012) on one scalar signal: a
// first-order low-pass whose cutoff rises with the signal's speed, so it smooths
// jitter at rest and follows fast motion with little lag.
//   alpha(fc) = 1 / (1 + 1 / (2 pi fc dt))
//   dx = (x - y_prev) / dt, low-passed at derivativeCutoff: the input's speed taken
//   against the last output, not the last input as in the paper (the learned swivel's
//   smoothing was tuned with it, so it stays)
//   fc = minCutoff + beta * |dx|,  y = y_prev + alpha(fc) (x - y_prev)
// Units: cutoffs in Hz, dt in seconds, beta in 1 / (signal unit) (Hz per unit/s).
// The first sample passes through. A non-finite x or dt <= 0 passes x through and
// restarts the filter from it. Thread: the owner's; no allocation.
#pragma once

#include <cmath>
#include <numbers>

namespace kg {

struct OneEuroFilter {
    double minCutoff = 1.0, beta = 0.0, derivativeCutoff = 1.0;
    bool started = false;
    double y = 0.0, dy = 0.0;

    static double alpha(double cutoff, double dt)
    {
        const double r = 2.0 * std::numbers::pi * cutoff * dt;
        return r / (r + 1.0);
    }

    double filter(double x, double dt)
    {
        if (!started || !(dt > 0) || !std::isfinite(x) || !std::isfinite(y)) {
            started = std::isfinite(x);
            y = x;
            dy = 0.0;
            return x;
        }
        const double rawDy = (x - y) / dt;
        dy += alpha(derivativeCutoff, dt) * (rawDy - dy);
        const double cutoff = minCutoff + beta * std::abs(dy);
        y += alpha(cutoff, dt) * (x - y);
        return y;
    }
};

} // namespace kg
