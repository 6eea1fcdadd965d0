#include "rig_binding.h"

namespace kg::mocap {

namespace {
QStringList missingJoints(const MotionClip& clip, const RigMapping& mapping)
{
    QStringList missing;
    for (int i = 0; i < kBodyJointCount; ++i) {
        const QString& name = mapping.joints[std::size_t(i)];
        if (clip.jointIndex(name) < 0)
            missing << QStringLiteral("%1 -> '%2'").arg(QLatin1String(bodyJointName(BodyJoint(i))), name);
    }
    return missing;
}
} // namespace

std::optional<RigBinding> bindRig(const MotionClip& clip, const RigMapping& mapping, QString* error)
{
    const QStringList missing = missingJoints(clip, mapping);
    if (!missing.isEmpty()) {
        if (error)
            *error = QStringLiteral("%1: rig '%2' does not fit: no joint for %3")
                         .arg(clip.sourceFile, mapping.rig, missing.join(QStringLiteral(", ")));
        return std::nullopt;
    }
    RigBinding b;
    b.mapping = mapping;
    for (int i = 0; i < kBodyJointCount; ++i)
        b.jointIndex[std::size_t(i)] = clip.jointIndex(mapping.joints[std::size_t(i)]);
    return b;
}

std::optional<RigBinding> detectRig(const MotionClip& clip, QString* error)
{
    return detectRig(clip, builtinRigs(), error);
}

std::optional<RigBinding> detectRig(const MotionClip& clip, const std::vector<RigMapping>& candidates, QString* error)
{
    const RigMapping* closest = nullptr;
    QStringList closestMissing;
    for (const RigMapping& m : candidates) {
        const QStringList missing = missingJoints(clip, m);
        if (missing.isEmpty())
            return bindRig(clip, m, error);
        if (!closest || missing.size() < closestMissing.size()) {
            closest = &m;
            closestMissing = missing;
        }
    }
    if (error) {
        if (!closest)
            *error = QStringLiteral("%1: no rig mappings to try").arg(clip.sourceFile);
        else
            *error = QStringLiteral("%1: no known rig fits; closest is '%2', which lacks %3")
                         .arg(clip.sourceFile, closest->rig, closestMissing.join(QStringLiteral(", ")));
    }
    return std::nullopt;
}

BodyPose bodyPoseFrom(const std::vector<Transform>& world, const RigBinding& binding)
{
    BodyPose p;
    for (int i = 0; i < kBodyJointCount; ++i) {
        const int j = binding.jointIndex[std::size_t(i)];
        if (j >= 0 && std::size_t(j) < world.size())
            p.joints[std::size_t(i)] = world[std::size_t(j)];
    }
    return p;
}

BodyPose bodyPose(const MotionClip& clip, const RigBinding& binding, int frame)
{
    return bodyPoseFrom(clip.worldTransforms(frame), binding);
}

std::vector<BodyPose> bodyPoses(const MotionClip& clip, const RigBinding& binding)
{
    std::vector<BodyPose> poses;
    poses.reserve(std::size_t(clip.frameCount()));
    std::vector<Transform> world;
    for (int f = 0; f < clip.frameCount(); ++f) {
        clip.worldTransforms(clip.frame(f), world);
        poses.push_back(bodyPoseFrom(world, binding));
    }
    return poses;
}

Pose toPose(const BodyPose& body)
{
    static_assert(kBodyJointCount <= Pose::kMaxJoints);
    Pose p;
    p.jointCount = kBodyJointCount;
    for (int i = 0; i < kBodyJointCount; ++i)
        p.joints[std::size_t(i)] = body.joints[std::size_t(i)];
    return p;
}

} // namespace kg::mocap
