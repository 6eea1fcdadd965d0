#include "tracker_noise.h"

#include <cmath>

namespace kg::synthetic {

TrackerNoise::TrackerNoise(unsigned seed, double positionSigma_m, double rotationSigma_deg)
    : rng_(seed), sigmaP_(positionSigma_m), sigmaR_(rotationSigma_deg * M_PI / 180.0)
{
}

double TrackerNoise::gaussian()
{
    if (hasSpare_) {
        hasSpare_ = false;
        return spare_;
    }
    // Uniforms in the open interval (0, 1) from the raw 32-bit draws.
    const double u1 = (double(rng_()) + 0.5) / 4294967296.0;
    const double u2 = (double(rng_()) + 0.5) / 4294967296.0;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    hasSpare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
}

Transform TrackerNoise::apply(const Transform& t)
{
    if (!enabled())
        return t;
    Transform out = t;
    const Vec3 dp(gaussian(), gaussian(), gaussian());
    out.position += sigmaP_ * dp;
    const Vec3 w = sigmaR_ * Vec3(gaussian(), gaussian(), gaussian());
    const double angle = w.norm();
    if (angle > 0.0)
        out.rotation = (t.rotation * Quat(Eigen::AngleAxisd(angle, w / angle))).normalized();
    return out;
}

} // namespace kg::synthetic
