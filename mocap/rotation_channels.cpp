#include "rotation_channels.h"

#include <cmath>
#include <numbers>

namespace kg::mocap {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// a + k*360 for the integer k that brings it nearest to `target`.
double wrapNear(double a, double target)
{
    return a + 360.0 * std::round((target - a) / 360.0);
}
} // namespace

const char* bvhChannelName(Channel c)
{
    switch (c) {
    case Channel::Xposition: return "Xposition";
    case Channel::Yposition: return "Yposition";
    case Channel::Zposition: return "Zposition";
    case Channel::Xrotation: return "Xrotation";
    case Channel::Yrotation: return "Yrotation";
    case Channel::Zrotation: return "Zrotation";
    }
    return "?";
}

std::optional<Channel> channelFromBvhName(std::string_view name)
{
    for (int i = 0; i < 6; ++i) {
        const Channel c = static_cast<Channel>(i);
        if (name == bvhChannelName(c))
            return c;
    }
    return std::nullopt;
}

Quat axisRotation(int axis, double degrees)
{
    return Quat(Eigen::AngleAxisd(degrees * kDegToRad, Vec3::Unit(axis)));
}

Quat composeRotations(std::span<const int> axes, std::span<const double> degrees, EulerConvention convention)
{
    Quat q = Quat::Identity();
    const std::size_t n = std::min(axes.size(), degrees.size());
    for (std::size_t i = 0; i < n; ++i) {
        const Quat r = axisRotation(axes[i], degrees[i]);
        q = convention == EulerConvention::IntrinsicAsListed ? q * r : r * q;
    }
    return q.normalized();
}

std::array<double, 3> decomposeIntrinsic(const Quat& q, const std::array<int, 3>& axes,
                                         const std::array<double, 3>& near)
{
    // Eigen's eulerAngles(a, b, c) returns (e0, e1, e2) with
    // R = AngleAxis(e0, a) * AngleAxis(e1, b) * AngleAxis(e2, c), e0 in [0, pi].
    const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
    const Vec3 e = m.eulerAngles(axes[0], axes[1], axes[2]) * kRadToDeg;
    // For three distinct axes the other solution is (e0 + 180, 180 - e1, e2 + 180):
    // Ra(180) Rb(180 - b) Rc(180) = Rb(b), because Ra(180) flips the b axis and
    // Ra(180) Rc(180) = Rb(180).
    const std::array<std::array<double, 3>, 2> candidates{{{e[0], e[1], e[2]},
                                                           {e[0] + 180.0, 180.0 - e[1], e[2] + 180.0}}};
    std::array<double, 3> best{};
    double bestDistance = INFINITY;
    for (const auto& c : candidates) {
        std::array<double, 3> w{};
        double d = 0.0;
        for (int i = 0; i < 3; ++i) {
            w[i] = wrapNear(c[i], near[i]);
            d += (w[i] - near[i]) * (w[i] - near[i]);
        }
        if (d < bestDistance) {
            bestDistance = d;
            best = w;
        }
    }
    return best;
}

} // namespace kg::mocap
