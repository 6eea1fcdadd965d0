// Predicting a tracker's pose a fixed time ahead from its last two samples, assuming
// constant linear and angular velocity over the lead:
//   v = (p1 - p0) / dt,  w = axis * angle of (q1 q0^-1) / dt  (world frame, rad/s)
//   p = p1 + v h,        q = exp(w h) q1
// where dt = t1 - t0 from the samples' timestamps and h is the lead in seconds.
// Plain struct: no allocation, no Qt (it lives in a node's state, on the scheduler
// thread).
#pragma once

#include "graph/value_types.h"

#include <cmath>

namespace kinegraph_examples {

struct PoseVelocity {
    bool known = false;
    kg::Vec3 linear = kg::Vec3::Zero();    // m/s
    kg::Vec3 angular = kg::Vec3::Zero();   // rad/s, world frame
};

// The velocity that carries pose `a` (at time ta) to `b` (at tb); unknown when the
// step is not positive or longer than maxStep (too far apart to trust).
inline PoseVelocity velocityBetween(const kg::Transform& a, double ta, const kg::Transform& b, double tb, double maxStep)
{
    PoseVelocity v;
    const double dt = tb - ta;
    if (!(dt > 0.0) || dt > maxStep)
        return v;
    v.known = true;
    v.linear = (b.position - a.position) / dt;
    kg::Quat delta = b.rotation * a.rotation.conjugate();
    if (delta.w() < 0)
        delta.coeffs() = -delta.coeffs();   // the short way round
    const Eigen::AngleAxisd aa(delta.normalized());
    v.angular = aa.axis() * (aa.angle() / dt);
    return v;
}

// `pose` moved on by `v` for `lead` seconds.
inline kg::Transform predictAhead(const kg::Transform& pose, const PoseVelocity& v, double lead)
{
    if (!v.known)
        return pose;
    kg::Transform out;
    out.position = pose.position + v.linear * lead;
    const double angle = v.angular.norm() * lead;
    const kg::Quat turn = angle > 1e-12 ? kg::Quat(Eigen::AngleAxisd(angle, v.angular.normalized())) : kg::Quat::Identity();
    out.rotation = (turn * pose.rotation).normalized();
    return out;
}

} // namespace kinegraph_examples
