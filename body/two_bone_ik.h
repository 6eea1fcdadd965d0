// Analytic two-bone IK (law of cosines) with the swivel of swivel.h.
//
// A plain job (ozz-animation style): public inputs, caller-owned outputs, Validate()
// and Run() that never allocate. World space, metres, radians.
//
// Limits: the hinge never bends backwards (the mid joint is always placed on the
// side the swivel names, and the limb folds about hinge = unit(d x a)), never
// hyperextends (the target distance is clamped to upper + lower) and never folds
// tighter than minInterior (the angle between the two links at the mid joint).
// A clamped target is reached as closely as the limits allow and *reached = false.
// Degenerate cases: a target at the root uses previousAxis_ws (pass the last frame's
// axis to avoid a jump); a reference parallel to the axis blends to the fallback.
#pragma once

#include "graph/value_types.h"
#include "skeleton.h"

namespace kg::body {

struct TwoBoneIkJob {
    Vec3 root_ws = Vec3::Zero();
    Vec3 target_ws = Vec3::Zero();
    double upperLength = 0.0;                  // > 0
    double lowerLength = 0.0;                  // > 0
    Vec3 primary_ws = Vec3(0, -1, 0);          // swivel reference (swivel.h), unit
    Vec3 fallback_ws = Vec3(0, 0, 1);
    double sign = 1.0;                         // the limb's swivel sign
    double swivel = 0.0;                       // phi, radians (absolute, not UA)
    double minInterior = 0.35;                 // radians (about 20 deg)
    Vec3 previousAxis_ws = Vec3(0, -1, 0);     // used when the target sits on the root

    // Outputs (any may be null).
    Vec3* mid_ws = nullptr;
    Vec3* end_ws = nullptr;                    // the effector as placed (= target when reached)
    Vec3* axis_ws = nullptr;                   // unit root -> end
    Vec3* hinge_ws = nullptr;                  // unit hinge axis, d x a
    bool* reached = nullptr;

    bool Validate() const;
    bool Run() const;                          // false (outputs untouched) if !Validate()
};

// The world rotation of a bone whose rest orientation points along -y with hinge
// axis restHinge (unit, orthogonal to y): maps rest (restHinge, +y) to (hinge, -dir).
Quat boneRotation(const Vec3& dir_ws, const Vec3& hinge_ws, const Vec3& restHinge);

// Writes one limb's root, mid and end joints into `pose` (world): positions as
// given, rotations boneRotation(bone, hinge, rest hinge) with hinge = unit(upper x
// lower) (rest hinge: -x for arms, +x for legs); a straight limb uses `segment`'s
// rest hinge; the end joint takes the lower bone's rotation. The one definition of
// a limb's bone rotations: body.pose and the mocap truth (virtual capture) use it.
void setLimbPose(Pose& pose, Limb limb, const Transform& segment, const Vec3& root, const Vec3& mid, const Vec3& end);
// Sets jointCount and the trunk and tool joints: waist and chest as given, the head
// at `head` with the chest's rotation, the tool, and its tip `toolLength` along the
// tool's +y with the tool's rotation. With setLimbPose the one way a Pose is made
// from segments (body.pose, body.truth_pose, the virtual capture's truth).
void setTrunkPose(Pose& pose, const Transform& waist, const Transform& chest, const Vec3& head, const Transform& tool,
                  double toolLength);

} // namespace kg::body
