// Smooth scalar curves for the synthetic performer: minimum-jerk easing and C2
// piecewise quintic Hermite splines.
//
// A QuinticSpline passes through knots (t, p, v, a): position, first and second
// derivative at time t. Between two knots it is the unique quintic matching both
// ends, so position, velocity and acceleration are continuous everywhere (C2): the
// finite-difference accelerations a tracker pipeline computes stay finite. Before
// the first knot and after the last it holds the end values (a spline whose end
// knots have v = a = 0 is then C2 on the whole line).
// Units are the caller's (seconds and degrees, metres, ...).
// Thread: plain values; const member functions may run on any thread, no allocation.
#pragma once

#include <vector>

namespace kg::synthetic {

// 10u^3 - 15u^4 + 6u^5 for u in [0, 1] (clamped): the minimum-jerk profile, zero
// velocity and acceleration at both ends.
double minimumJerk(double u);

struct Knot {
    double t = 0.0;
    double p = 0.0;
    double v = 0.0;
    double a = 0.0;
};

class QuinticSpline {
public:
    // Knots must come in strictly increasing t; a knot at or before the last one is
    // refused (returns false) and the spline is unchanged.
    bool add(double t, double p, double v = 0.0, double a = 0.0);
    // Holds the last value until t (a knot with v = a = 0 at t).
    bool hold(double t);

    double operator()(double t) const;
    double last() const { return knots_.empty() ? 0.0 : knots_.back().p; }
    double lastTime() const { return knots_.empty() ? 0.0 : knots_.back().t; }
    bool empty() const { return knots_.empty(); }

private:
    std::vector<Knot> knots_;
};

} // namespace kg::synthetic
