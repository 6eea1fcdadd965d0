// One frame of the synthetic performer as it is driven (trunk segments, tool,
// swivels) and its solution into a full Pose of body/skeleton.h.
//
// Frames: world, y up, metres; segment and tool frames as in body/skeleton.h.
// Thread: pure functions, any thread.
#pragma once

#include "body/skeleton.h"

#include <QString>

#include <array>

namespace kg::synthetic {

struct BodyDrive {
    Transform waist;                                    // waist segment rotation centre, world
    Transform chest;                                    // shoulder segment rotation centre, world
    Transform tool;                                     // origin at the butt, +y along the shaft
    std::array<double, body::kLimbCount> swivelDeg{};   // absolute swivel phi per body::Limb, degrees
};

// Where the feet are planted for a whole take.
struct Stance {
    std::array<Vec3, 2> ankle_ws{};                     // [left, right] ankle joints, world
    std::array<Quat, 2> foot_ws{Quat::Identity(), Quat::Identity()};
};

// Reach margins every limb target must keep, so that the swivel is well defined
// (a straight limb has none) and the hinge limit is never what places a joint.
inline constexpr double kMaxStretch = 0.995;            // of upper + lower length
inline constexpr double kMinFoldMargin = 1e-3;          // metres beyond the folding limit

// Fills *pose: waist, chest, head, tool and tool tip from the drive; arm roots at the
// ends of the chest, leg roots at the ends of the waist (BodyDimensions offsets);
// hands on the tool's grip points (dims.grip along tool +y), ankles on the stance;
// elbows and knees by body::TwoBoneIkJob with the drive's swivels (references of
// body/swivel.h taken from the chest and waist rotations). Rotations: trunk, head and
// tool take their segment's; each limb root and mid joint the body::boneRotation of
// its bone (rest hinge -x for arms, +x for legs, as nodes/body/pose_assembler_node);
// wrists take the forearm's, ankles the planted foot's.
// Failure: a target outside [folding limit + kMinFoldMargin, kMaxStretch * reach]
// returns false with *why naming the limb and the distance; *pose is then partial.
bool solvePose(const BodyDrive& drive, const body::BodyDimensions& dims, const Stance& stance, Pose* pose,
               QString* why);

// The distance of a limb's target from its root relative to its full reach, for the
// drive (diagnostics and tests of the generators' margins).
double reachRatio(const BodyDrive& drive, const body::BodyDimensions& dims, const Stance& stance, body::Limb limb);

} // namespace kg::synthetic
