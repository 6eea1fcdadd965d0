#include "body_drive.h"

#include "body/swivel.h"
#include "body/two_bone_ik.h"

#include <cmath>

namespace kg::synthetic {

namespace {

using body::Joint;
using body::idx;

Vec3 limbTarget(const BodyDrive& d, const body::BodyDimensions& dims, const Stance& stance, body::Limb limb)
{
    const int side = int(body::sideOf(limb));
    if (body::isArm(limb))
        return d.tool.apply(Vec3(0.0, dims.grip[size_t(side)], 0.0));
    return stance.ankle_ws[size_t(side)];
}

Vec3 limbRoot(const BodyDrive& d, const body::BodyDimensions& dims, body::Limb limb)
{
    const Transform& seg = body::isArm(limb) ? d.chest : d.waist;
    return seg.apply(dims.limbRoot_ls(limb));
}

} // namespace

double reachRatio(const BodyDrive& drive, const body::BodyDimensions& dims, const Stance& stance, body::Limb limb)
{
    const double dist = (limbTarget(drive, dims, stance, limb) - limbRoot(drive, dims, limb)).norm();
    return dist / (dims.upperLength(limb) + dims.lowerLength(limb));
}

bool solvePose(const BodyDrive& d, const body::BodyDimensions& dims, const Stance& stance, Pose* pose, QString* why)
{
    Pose& p = *pose;
    p.jointCount = body::kJointCount;
    auto set = [&](Joint j, const Vec3& pos, const Quat& q) { p.joints[size_t(idx(j))] = Transform{pos, q}; };
    set(Joint::Waist, d.waist.position, d.waist.rotation);
    set(Joint::Chest, d.chest.position, d.chest.rotation);
    set(Joint::Head, d.chest.apply(dims.head_cs), d.chest.rotation);
    set(Joint::Tool, d.tool.position, d.tool.rotation);
    set(Joint::ToolTip, d.tool.apply(Vec3(0.0, dims.toolLength, 0.0)), d.tool.rotation);

    for (int l = 0; l < body::kLimbCount; ++l) {
        const body::Limb limb = body::Limb(l);
        const body::LimbJoints j = body::limbJoints(limb);
        const body::SwivelReference ref = body::swivelReference(limb);
        const Quat& seg = body::isArm(limb) ? d.chest.rotation : d.waist.rotation;
        const Vec3 root = limbRoot(d, dims, limb);
        const Vec3 target = limbTarget(d, dims, stance, limb);
        const double l1 = dims.upperLength(limb), l2 = dims.lowerLength(limb);

        body::TwoBoneIkJob job;
        job.root_ws = root;
        job.target_ws = target;
        job.upperLength = l1;
        job.lowerLength = l2;
        job.primary_ws = seg * ref.primary_ls;
        job.fallback_ws = seg * ref.fallback_ls;
        job.sign = ref.sign;
        job.swivel = d.swivelDeg[size_t(l)] * M_PI / 180.0;

        const double dist = (target - root).norm();
        const double dMin =
            std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 - 2.0 * l1 * l2 * std::cos(job.minInterior)));
        if (dist > kMaxStretch * (l1 + l2) || dist < dMin + kMinFoldMargin) {
            if (why)
                *why = QStringLiteral("%1: target %2 m from the root, outside [%3, %4] m")
                           .arg(body::limbName(limb))
                           .arg(dist, 0, 'f', 4)
                           .arg(dMin + kMinFoldMargin, 0, 'f', 4)
                           .arg(kMaxStretch * (l1 + l2), 0, 'f', 4);
            return false;
        }
        Vec3 mid, end, hinge;
        bool reached = false;
        job.mid_ws = &mid;
        job.end_ws = &end;
        job.hinge_ws = &hinge;
        job.reached = &reached;
        if (!job.Run() || !reached) {
            if (why)
                *why = QStringLiteral("%1: the IK did not reach its target").arg(body::limbName(limb));
            return false;
        }
        const Vec3 restHinge = body::isArm(limb) ? Vec3(-1, 0, 0) : Vec3(1, 0, 0);
        const Quat upper = body::boneRotation(mid - root, hinge, restHinge);
        const Quat lower = body::boneRotation(end - mid, hinge, restHinge);
        set(j.root, root, upper);
        set(j.mid, mid, lower);
        // The hand sits exactly on the grip point, the ankle exactly on its contact.
        if (body::isArm(limb))
            set(j.end, target, lower);
        else
            set(j.end, target, stance.foot_ws[size_t(int(body::sideOf(limb)))]);
    }
    return true;
}

} // namespace kg::synthetic
