#include "two_bone_ik.h"

#include "swivel.h"

#include <algorithm>
#include <cmath>

namespace kg::body {

bool TwoBoneIkJob::Validate() const
{
    auto finite = [](const Vec3& v) { return v.allFinite(); };
    return upperLength > 0 && lowerLength > 0 && std::isfinite(upperLength) && std::isfinite(lowerLength)
        && finite(root_ws) && finite(target_ws) && finite(primary_ws) && finite(fallback_ws)
        && finite(previousAxis_ws) && std::isfinite(swivel) && (sign == 1.0 || sign == -1.0) && minInterior >= 0
        && minInterior < M_PI;
}

bool TwoBoneIkJob::Run() const
{
    if (!Validate())
        return false;
    const double l1 = upperLength, l2 = lowerLength;
    const Vec3 toTarget = target_ws - root_ws;
    const double dist = toTarget.norm();
    Vec3 a;
    if (dist > 1e-9) {
        a = toTarget / dist;
    } else {
        const double pn = previousAxis_ws.norm();
        a = pn > 1e-9 ? Vec3(previousAxis_ws / pn) : Vec3(0, -1, 0);
    }
    const double dMax = l1 + l2;
    const double dMin = std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 - 2.0 * l1 * l2 * std::cos(minInterior)));
    const double d = std::clamp(dist, dMin, dMax);
    const bool ok = dist >= dMin - 1e-9 && dist <= dMax + 1e-9;

    // Distance of the mid joint along the axis, and from it.
    const double x = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
    const double h = std::sqrt(std::max(0.0, l1 * l1 - x * x));
    const Vec3 r = referenceInPlane(a, primary_ws, fallback_ws);
    // phi = sign * theta with direction = cos(theta) r + sin(theta) (a x r).
    const double theta = sign * swivel;
    const Vec3 dir = std::cos(theta) * r + std::sin(theta) * a.cross(r);
    const Vec3 mid = root_ws + x * a + h * dir;
    const Vec3 end = root_ws + d * a;

    if (mid_ws)
        *mid_ws = mid;
    if (end_ws)
        *end_ws = end;
    if (axis_ws)
        *axis_ws = a;
    if (hinge_ws)
        *hinge_ws = dir.cross(a).normalized();
    if (reached)
        *reached = ok;
    return true;
}

Quat boneRotation(const Vec3& dir_ws, const Vec3& hinge_ws, const Vec3& restHinge)
{
    // Current frame: X = hinge, Y = -dir, Z = X x Y; rest frame: X = restHinge, Y = +y.
    const Vec3 y = -dir_ws.normalized();
    Vec3 x = hinge_ws - hinge_ws.dot(y) * y;
    if (x.norm() < 1e-9)
        x = y.unitOrthogonal();
    x.normalize();
    Eigen::Matrix3d cur, rest;
    cur.col(0) = x;
    cur.col(1) = y;
    cur.col(2) = x.cross(y);
    const Vec3 rx = restHinge.normalized();
    rest.col(0) = rx;
    rest.col(1) = Vec3::UnitY();
    rest.col(2) = rx.cross(Vec3::UnitY());
    return Quat(cur * rest.transpose()).normalized();
}

void setTrunkPose(Pose& pose, const Transform& waist, const Transform& chest, const Vec3& head, const Transform& tool,
                  double toolLength)
{
    pose.jointCount = kJointCount;
    pose.joints[size_t(idx(Joint::Waist))] = waist;
    pose.joints[size_t(idx(Joint::Chest))] = chest;
    pose.joints[size_t(idx(Joint::Head))] = Transform{head, chest.rotation};
    pose.joints[size_t(idx(Joint::Tool))] = tool;
    pose.joints[size_t(idx(Joint::ToolTip))] = Transform{tool.apply(Vec3(0, toolLength, 0)), tool.rotation};
}

void setLimbPose(Pose& pose, Limb limb, const Transform& segment, const Vec3& root, const Vec3& mid, const Vec3& end)
{
    const LimbJoints j = limbJoints(limb);
    const Vec3 restHinge = isArm(limb) ? Vec3(-1, 0, 0) : Vec3(1, 0, 0);
    const Vec3 upper = mid - root, lower = end - mid;
    Vec3 hinge = upper.cross(lower);
    if (hinge.norm() < 1e-9 * std::max(1e-12, upper.norm() * lower.norm()) || hinge.norm() < 1e-12)
        hinge = segment.rotation * restHinge;
    hinge.normalize();
    const Quat qUpper = boneRotation(upper, hinge, restHinge);
    const Quat qLower = boneRotation(lower, hinge, restHinge);
    pose.joints[size_t(idx(j.root))] = Transform{root, qUpper};
    pose.joints[size_t(idx(j.mid))] = Transform{mid, qLower};
    pose.joints[size_t(idx(j.end))] = Transform{end, qLower};
}

} // namespace kg::body
