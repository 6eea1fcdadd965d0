#include "swivel.h"

#include <algorithm>
#include <cmath>

namespace kg::body {

SwivelReference swivelReference(Limb limb)
{
    // Signs: derived in docs/architecture.md and checked limb by limb in tst_body.
    switch (limb) {
    case Limb::LeftArm: return {Vec3(0, -1, 0), Vec3(0, 0, 1), +1.0};
    case Limb::RightArm: return {Vec3(0, -1, 0), Vec3(0, 0, 1), -1.0};
    case Limb::LeftLeg: return {Vec3(0, 0, 1), Vec3(0, -1, 0), -1.0};
    case Limb::RightLeg: return {Vec3(0, 0, 1), Vec3(0, -1, 0), +1.0};
    }
    return {Vec3(0, -1, 0), Vec3(0, 0, 1), 1.0};
}

namespace {

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

Vec3 project(const Vec3& v, const Vec3& axis) { return v - v.dot(axis) * axis; }

} // namespace

Vec3 referenceInPlane(const Vec3& axis, const Vec3& primary, const Vec3& fallback)
{
    static const double lo = std::sin(10.0 * M_PI / 180.0), hi = std::sin(25.0 * M_PI / 180.0);
    const Vec3 p = project(primary, axis);
    Vec3 q = project(primary.dot(axis) > 0 ? Vec3(-fallback) : fallback, axis);
    const double pn = p.norm();
    double qn = q.norm();
    if (qn < 1e-9) {   // fallback along the axis too: any orthogonal direction will do
        q = axis.unitOrthogonal();
        qn = 1.0;
    }
    const double w = smoothstep(lo, hi, pn);
    if (w >= 1.0)
        return p / pn;
    const Vec3 qu = q / qn;
    if (w <= 0.0)
        return qu;
    const Vec3 blend = w * (p / pn) + (1.0 - w) * qu;
    const double bn = blend.norm();
    return bn > 1e-6 ? Vec3(blend / bn) : qu;
}

double swivelAngle(const Vec3& root, const Vec3& mid, const Vec3& end, const Vec3& primary_ws,
                   const Vec3& fallback_ws, double sign)
{
    const Vec3 axis = end - root;
    const double len = axis.norm();
    if (len < 1e-12)
        return 0.0;
    const Vec3 a = axis / len;
    Vec3 d = project(mid - root, a);
    const double dn = d.norm();
    if (dn < 1e-12)
        return 0.0;
    d /= dn;
    const Vec3 r = referenceInPlane(a, primary_ws, fallback_ws);
    return sign * std::atan2(r.cross(d).dot(a), r.dot(d));
}

bool poleSwivelAngle(Limb limb, const Vec3& root, const Vec3& end, const Vec3& pole, const Quat& segmentRotation,
                     double* phi)
{
    const Vec3 axis = end - root;
    const double an = axis.norm(), pn = pole.norm();
    if (an < 1e-9 || pn < 1e-9 || axis.cross(pole).norm() < 1e-3 * an * pn)
        return false;
    const SwivelReference ref = swivelReference(limb);
    // A mid point off the axis toward the pole (any distance: only the plane counts).
    *phi = swivelAngle(root, root + pole * (an / pn), end, segmentRotation * ref.primary_ls,
                       segmentRotation * ref.fallback_ls, ref.sign);
    return true;
}

double limbRadius(double upper, double lower, double reach)
{
    if (!(upper > 0) || !(lower > 0) || !(reach > 1e-9) || reach >= upper + lower || reach <= std::abs(upper - lower))
        return 0.0;
    // Heron: the triangle's area, then its height over the reach side.
    const double s = 0.5 * (upper + lower + reach);
    const double area2 = s * (s - upper) * (s - lower) * (s - reach);
    return area2 > 0 ? 2.0 * std::sqrt(area2) / reach : 0.0;
}

double swivelAngle(const Pose& pose, Limb limb)
{
    const LimbJoints j = limbJoints(limb);
    const SwivelReference ref = swivelReference(limb);
    const Quat& seg = pose.joints[size_t(idx(isArm(limb) ? Joint::Chest : Joint::Waist))].rotation;
    return swivelAngle(pose.joints[size_t(idx(j.root))].position, pose.joints[size_t(idx(j.mid))].position,
                       pose.joints[size_t(idx(j.end))].position, seg * ref.primary_ls, seg * ref.fallback_ls,
                       ref.sign);
}

} // namespace kg::body
