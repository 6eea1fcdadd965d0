#include "curves.h"

#include <algorithm>

namespace kg::synthetic {

double minimumJerk(double u)
{
    const double s = std::clamp(u, 0.0, 1.0);
    return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

bool QuinticSpline::add(double t, double p, double v, double a)
{
    if (!knots_.empty() && !(t > knots_.back().t))
        return false;
    knots_.push_back(Knot{t, p, v, a});
    return true;
}

bool QuinticSpline::hold(double t) { return add(t, last()); }

double QuinticSpline::operator()(double t) const
{
    if (knots_.empty())
        return 0.0;
    if (t <= knots_.front().t)
        return knots_.front().p;
    if (t >= knots_.back().t)
        return knots_.back().p;
    // First knot strictly after t; the interval is [k - 1, k].
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                     [](double x, const Knot& k) { return x < k.t; });
    const Knot& k0 = *(it - 1);
    const Knot& k1 = *it;
    const double h = k1.t - k0.t;
    const double s = (t - k0.t) / h;
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    // Quintic Hermite basis (position, velocity, acceleration at each end).
    const double h0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
    const double h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
    const double h2 = 0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5);
    const double h3 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
    const double h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
    const double h5 = 0.5 * (s3 - 2.0 * s4 + s5);
    return h0 * k0.p + h1 * h * k0.v + h2 * h * h * k0.a + h3 * k1.p + h4 * h * k1.v + h5 * h * h * k1.a;
}

} // namespace kg::synthetic
