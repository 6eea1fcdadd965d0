// Seeded Gaussian tracker noise, the same on every platform for a seed.
//
// std::mt19937 is fully specified by the standard; std::normal_distribution is not
// (its algorithm is the library's), so the Gaussian is our own Box-Muller on the
// generator's raw 32-bit outputs.
// Position: + N(0, sigma_p) on each world axis (metres). Rotation: multiplied on
// the right (in the tracker's own frame) by exp of a rotation vector whose three
// components are N(0, sigma_r) (sigma given in degrees), so the angle error has an
// RMS of sigma_r * sqrt(3).
// Thread: one instance per thread (it holds the generator state).
#pragma once

#include "graph/value_types.h"

#include <random>

namespace kg::synthetic {

class TrackerNoise {
public:
    TrackerNoise(unsigned seed, double positionSigma_m, double rotationSigma_deg);

    bool enabled() const { return sigmaP_ > 0.0 || sigmaR_ > 0.0; }
    Transform apply(const Transform& t);
    double gaussian();   // N(0, 1)

private:
    std::mt19937 rng_;
    double sigmaP_;
    double sigmaR_;      // radians
    bool hasSpare_ = false;
    double spare_ = 0.0;
};

} // namespace kg::synthetic
