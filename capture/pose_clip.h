// A sequence of skeleton Poses (body/skeleton.h) as a MotionClip, for BVH export
// (mocap/bvh_writer.h) in a form Blender's importer accepts.
//
// Hierarchy: the body::Joint joints in their order, parents from body::parentOf
// (root: waist), each with its rest offset from `dims` (BodyDimensions::restOffset,
// metres, in the parent's frame), plus an end site on every leaf (head, wrists,
// ankles, tool tip) so importers give the leaf bones a length. Channels: the root
// (waist) and the two segments that move independently of their parent (chest,
// tool) get 6, "Xposition Yposition Zposition Zrotation Yrotation Xrotation"; every
// other joint gets 3 rotations "Zrotation Yrotation Xrotation", degrees (BVH
// convention: intrinsic, R = Rz Ry Rx). Joint names are body::jointName.
//
// Per frame, joint j's local rotation is R_parent^-1 R_j (the Pose's world
// rotations); a 6-channel joint's position channels are R_parent^-1 (p_j - p_parent)
// (its whole local translation, which replaces the offset: mocap/motion_clip.h; the
// root's: its world position minus its offset, which is 0). Angles are decomposed nearest the previous frame's (no jumps).
//
// Exactness: the clip's forward kinematics reproduces every rotation and the
// positions of the 6-channel joints; a 3-channel joint lands at its parent's
// transform applied to its rest offset. So the positions are exact for Poses whose
// limbs, head and tool tip sit at their rest offsets: every Pose body.pose makes
// from the same dimensions with the IK root taken from the segment
// (root_from = segment). Units: metres (metresPerUnit = 1).
// Thread: pure function; any thread.
#pragma once

#include "body/skeleton.h"
#include "mocap/motion_clip.h"

#include <QString>

#include <array>
#include <optional>
#include <span>

namespace kg::capture {

// Euler continuity between consecutive calls over one stream of poses (a recorder
// that converts a take in chunks): each joint's angles of the last frame converted.
struct PoseClipContinuity {
    std::array<std::array<double, 3>, body::kJointCount> previous{};
};

// nullopt with *error when there are no poses, a pose's jointCount is not
// body::kJointCount, a transform is not finite or frameTime is not positive.
std::optional<mocap::MotionClip> poseClip(std::span<const Pose> poses, double frameTime,
                                          const body::BodyDimensions& dims, QString* error,
                                          PoseClipContinuity* continuity = nullptr);

} // namespace kg::capture
