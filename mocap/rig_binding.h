// A rig mapping bound to one clip: body joint -> joint index, rig detection, and
// the per-frame world transforms of the body joints.
//
// Binding fails when a mapped joint name is not in the clip; the message names the
// clip, the rig and every missing "body joint -> file joint". End sites may be
// mapped too (e.g. a toe that only exists as an End Site); names match exactly. Detection tries the
// candidates in order and takes the first whose every joint is in the clip; when
// none fits, the error names the closest candidate and what it lacks.
//
// BodyPose: world transforms in METRES, world frame of the file (y up), one per
// body joint: position = the mapped joint's position; rotation = that joint's world
// rotation as the file defines its frame (rig-dependent: the CC rig's bone frames
// are not the cgspeed ones, so compare rotations only within one rig, or relative to
// a reference frame of the same clip).
// Thread: immutable data and pure functions; any thread.
#pragma once

#include "motion_clip.h"
#include "skeleton_mapping.h"

#include "graph/value_types.h"

#include <optional>
#include <vector>

namespace kg::mocap {

struct RigBinding {
    RigMapping mapping;
    std::array<int, kBodyJointCount> jointIndex{};   // into MotionClip::joints

    int index(BodyJoint j) const { return jointIndex[std::size_t(bodyIndex(j))]; }
};

std::optional<RigBinding> bindRig(const MotionClip& clip, const RigMapping& mapping, QString* error);
// Candidates default to builtinRigs().
std::optional<RigBinding> detectRig(const MotionClip& clip, QString* error);
std::optional<RigBinding> detectRig(const MotionClip& clip, const std::vector<RigMapping>& candidates, QString* error);

struct BodyPose {
    std::array<Transform, kBodyJointCount> joints{};   // world, metres

    const Transform& operator[](BodyJoint j) const { return joints[std::size_t(bodyIndex(j))]; }
    const Vec3& position(BodyJoint j) const { return (*this)[j].position; }
};

// Body joints from full world transforms (MotionClip::worldTransforms).
BodyPose bodyPoseFrom(const std::vector<Transform>& world, const RigBinding& binding);
// Frame `frame` of the clip; precondition 0 <= frame < clip.frameCount().
BodyPose bodyPose(const MotionClip& clip, const RigBinding& binding, int frame);
// Every frame.
std::vector<BodyPose> bodyPoses(const MotionClip& clip, const RigBinding& binding);
// The same transforms as the engine's Pose value, in BodyJoint order.
Pose toPose(const BodyPose& body);

} // namespace kg::mocap
