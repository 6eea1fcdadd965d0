#include "motion_clip.h"

#include <algorithm>

#include <array>

namespace kg::mocap {

std::span<const double> MotionClip::frame(int frame) const
{
    return std::span<const double>(values).subspan(std::size_t(frame) * std::size_t(channelCount),
                                                    std::size_t(channelCount));
}

int MotionClip::jointIndex(const QString& name) const
{
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name)
            return int(i);
    return -1;
}

int MotionClip::skeletonJointCount() const
{
    int n = 0;
    for (const Joint& j : joints)
        n += j.endSite ? 0 : 1;
    return n;
}

QString MotionClip::checkConsistency() const
{
    std::vector<bool> used(std::size_t(std::max(channelCount, 0)), false);
    if (channelCount < 0)
        return QStringLiteral("negative channel count");
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const Joint& j = joints[i];
        if (j.parent >= int(i) || j.parent < -1)
            return QStringLiteral("joint '%1' has parent %2, not an earlier joint").arg(j.name).arg(j.parent);
        if (j.parent >= 0 && joints[std::size_t(j.parent)].endSite)
            return QStringLiteral("joint '%1' is the child of an end site").arg(j.name);
        if (j.endSite && !j.channels.empty())
            return QStringLiteral("end site '%1' has channels").arg(j.name);
        if (j.channels.size() > 6)
            return QStringLiteral("joint '%1' has more than 6 channels").arg(j.name);
        std::array<bool, 6> kinds{};
        for (std::size_t c = 0; c < j.channels.size(); ++c) {
            const int kind = int(j.channels[c]);
            if (kinds[std::size_t(kind)])
                return QStringLiteral("joint '%1' lists %2 twice").arg(j.name, bvhChannelName(j.channels[c]));
            kinds[std::size_t(kind)] = true;
            const int index = j.firstChannel + int(c);
            if (j.firstChannel < 0 || index >= channelCount)
                return QStringLiteral("joint '%1' channel %2 is outside the %3 channels").arg(j.name).arg(index).arg(channelCount);
            if (used[std::size_t(index)])
                return QStringLiteral("channel %1 is used twice (joint '%2')").arg(index).arg(j.name);
            used[std::size_t(index)] = true;
        }
    }
    for (std::size_t c = 0; c < used.size(); ++c)
        if (!used[c])
            return QStringLiteral("channel %1 belongs to no joint").arg(c);
    if (channelCount == 0 ? !values.empty() : values.size() % std::size_t(channelCount) != 0)
        return QStringLiteral("%1 values are not a whole number of %2-channel frames").arg(values.size()).arg(channelCount);
    if (!(frameTime > 0.0))
        return QStringLiteral("frame time %1 is not positive").arg(frameTime);
    if (!(metresPerUnit > 0.0))
        return QStringLiteral("metres per unit %1 is not positive").arg(metresPerUnit);
    return {};
}

Transform MotionClip::localTransform(int joint, std::span<const double> frameValues) const
{
    const Joint& j = joints[std::size_t(joint)];
    // A non-root joint's position channels replace its offset; the root's add to it
    // (see the header).
    const bool replaces = j.parent >= 0 && std::any_of(j.channels.begin(), j.channels.end(), isPosition);
    Vec3 translation = replaces ? Vec3::Zero() : j.offset;
    std::array<int, 6> axes{};
    std::array<double, 6> angles{};
    std::size_t rotations = 0;
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
        const std::size_t index = std::size_t(j.firstChannel) + c;
        const double v = index < frameValues.size() ? frameValues[index] : 0.0;
        if (isPosition(j.channels[c])) {
            translation[axisOf(j.channels[c])] += v;
        } else {
            axes[rotations] = axisOf(j.channels[c]);
            angles[rotations] = v;
            ++rotations;
        }
    }
    Quat rotation = composeRotations(std::span<const int>(axes.data(), rotations),
                                     std::span<const double>(angles.data(), rotations), eulerConvention);
    const auto identity = Quat::Identity().coeffs();
    if (j.axis.coeffs() != identity)   // exact test: the BVH case skips the conjugation
        rotation = (j.axis * rotation * j.axis.conjugate()).normalized();
    if (j.preRotation.coeffs() != identity)
        rotation = (j.preRotation * rotation).normalized();
    return {translation, rotation};
}

void MotionClip::worldTransforms(std::span<const double> frameValues, std::vector<Transform>& out) const
{
    out.resize(joints.size());
    // Compose in file units, then scale positions: the scale is uniform, so scaling
    // at the end equals scaling every offset and position channel.
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const Transform local = localTransform(int(i), frameValues);
        const int p = joints[i].parent;
        out[i] = p < 0 ? local : out[std::size_t(p)] * local;
    }
    for (Transform& t : out)
        t.position *= metresPerUnit;
}

std::vector<Transform> MotionClip::worldTransforms(int frameIndex) const
{
    std::vector<Transform> out;
    if (frameIndex < 0 || frameIndex >= frameCount())
        return out;
    worldTransforms(frame(frameIndex), out);
    return out;
}

std::vector<Transform> MotionClip::restPose() const
{
    std::vector<Transform> out;
    worldTransforms(std::span<const double>(), out);
    return out;
}

} // namespace kg::mocap
