#include "pose_clip.h"

#include "mocap/rotation_channels.h"

#include <array>

namespace kg::capture {

namespace {

using body::Joint;
using mocap::Channel;

bool sixChannels(Joint j) { return j == Joint::Waist || j == Joint::Chest || j == Joint::Tool; }

// End sites of the leaves, in the leaf's frame (rest: +y up, +z forward).
bool endSiteOffset(Joint j, Vec3* out)
{
    switch (j) {
    case Joint::Head: *out = Vec3(0, 0.12, 0); return true;
    case Joint::LeftWrist:
    case Joint::RightWrist: *out = Vec3(0, -0.08, 0); return true;
    case Joint::LeftAnkle:
    case Joint::RightAnkle: *out = Vec3(0, 0, 0.12); return true;
    case Joint::ToolTip: *out = Vec3(0, 0.05, 0); return true;
    default: return false;
    }
}

bool finite(const Transform& t) { return t.position.allFinite() && t.rotation.coeffs().allFinite(); }

} // namespace

std::optional<mocap::MotionClip> poseClip(std::span<const Pose> poses, double frameTime,
                                          const body::BodyDimensions& dims, QString* error,
                                          PoseClipContinuity* continuity)
{
    auto fail = [&](const QString& why) -> std::optional<mocap::MotionClip> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (poses.empty())
        return fail(QStringLiteral("no poses to write"));
    if (!(frameTime > 0))
        return fail(QStringLiteral("frame time %1 s is not positive").arg(frameTime));

    mocap::MotionClip clip;
    clip.sourceFile = QStringLiteral("poses");
    clip.format = QStringLiteral("bvh");
    clip.frameTime = frameTime;
    clip.metresPerUnit = 1.0;
    clip.eulerConvention = mocap::EulerConvention::IntrinsicAsListed;
    int channel = 0;
    for (int i = 0; i < body::kJointCount; ++i) {
        const Joint j = Joint(i);
        mocap::Joint mj;
        mj.name = QLatin1String(body::jointName(j));
        mj.parent = body::parentOf(j) == Joint::Count ? -1 : body::idx(body::parentOf(j));
        mj.offset = dims.restOffset(j);
        mj.firstChannel = channel;
        if (sixChannels(j))
            mj.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
        for (Channel c : {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation})
            mj.channels.push_back(c);
        channel += int(mj.channels.size());
        clip.joints.push_back(mj);
    }
    for (int i = 0; i < body::kJointCount; ++i) {
        Vec3 offset;
        if (!endSiteOffset(Joint(i), &offset))
            continue;
        mocap::Joint site;
        site.name = QStringLiteral("%1_End").arg(QLatin1String(body::jointName(Joint(i))));
        site.parent = i;
        site.offset = offset;
        site.firstChannel = channel;
        site.endSite = true;
        clip.joints.push_back(site);
    }
    clip.channelCount = channel;

    clip.values.reserve(poses.size() * std::size_t(channel));
    PoseClipContinuity ownContinuity;
    auto& previous = (continuity ? continuity : &ownContinuity)->previous;
    const std::array<int, 3> zyx{2, 1, 0};
    for (std::size_t f = 0; f < poses.size(); ++f) {
        const Pose& pose = poses[f];
        if (pose.jointCount != body::kJointCount)
            return fail(QStringLiteral("pose %1 has %2 joints, not %3").arg(f).arg(pose.jointCount).arg(body::kJointCount));
        for (int i = 0; i < body::kJointCount; ++i) {
            const Joint j = Joint(i);
            const Transform& w = pose.joints[std::size_t(i)];
            if (!finite(w))
                return fail(QStringLiteral("pose %1: joint %2 is not finite").arg(f).arg(QLatin1String(body::jointName(j))));
            Transform local = w;
            if (body::parentOf(j) != Joint::Count) {
                const Transform& parent = pose.joints[std::size_t(body::idx(body::parentOf(j)))];
                const Quat inv = parent.rotation.conjugate();
                local = Transform{inv * (w.position - parent.position), (inv * w.rotation).normalized()};
            }
            if (sixChannels(j)) {
                // The root's channels add to its offset, a non-root joint's replace
                // it (mocap/motion_clip.h).
                const Vec3 p = body::parentOf(j) == Joint::Count ? local.position - clip.joints[std::size_t(i)].offset
                                                                 : local.position;
                clip.values.insert(clip.values.end(), {p.x(), p.y(), p.z()});
            }
            const std::array<double, 3> a = mocap::decomposeIntrinsic(local.rotation, zyx, previous[std::size_t(i)]);
            previous[std::size_t(i)] = a;
            clip.values.insert(clip.values.end(), a.begin(), a.end());
        }
    }
    const QString inconsistent = clip.checkConsistency();
    if (!inconsistent.isEmpty())
        return fail(QStringLiteral("pose clip: %1").arg(inconsistent));
    return clip;
}

} // namespace kg::capture
