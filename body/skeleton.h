// The one skeleton definition of the paper's 34-DOF model: joint names, parents,
// rest offsets and per-performer body dimensions. IK, rendering, BVH export and
// evaluation all use it.
//
// Frames. World: right-handed, y up, metres. Segment frames (waist, chest): +y up
// the spine, +z forward (the way the performer faces), +x to the performer's LEFT.
// Rest pose: standing upright facing +z, arms hanging, legs straight, every joint
// rotation the identity; a Pose holds each joint's WORLD transform, its rotation
// taking the rest orientation of the segment that starts at the joint to the current
// one (so an identity rotation everywhere is the rest pose).
// Thread: immutable data and pure functions; any thread.
#pragma once

#include "graph/value_types.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <array>

namespace kg::body {

enum class Joint : int {
    Waist = 0,        // waist segment rotation centre (pelvis); the root
    Chest,            // shoulder segment rotation centre
    Head,
    LeftShoulder,     // arm roots (glenohumeral joints), ends of the shoulder segment
    LeftElbow,
    LeftWrist,        // the hand, on the tool's left grip point
    RightShoulder,
    RightElbow,
    RightWrist,
    LeftHip,          // leg roots, ends of the waist segment
    LeftKnee,
    LeftAnkle,        // the foot, fixed at its floor contact
    RightHip,
    RightKnee,
    RightAnkle,
    Tool,             // the tool's origin: its butt end; +y runs along the shaft to the tip
    ToolTip,
    Count
};

inline constexpr int kJointCount = static_cast<int>(Joint::Count);
static_assert(kJointCount <= Pose::kMaxJoints);

inline constexpr int idx(Joint j) { return static_cast<int>(j); }

const char* jointName(Joint j);            // "left_elbow", ...
Joint parentOf(Joint j);                   // Joint::Count for the root
bool jointFromName(const QString& name, Joint* out);

enum class Side { Left = 0, Right = 1 };
enum class Limb { LeftArm = 0, RightArm, LeftLeg, RightLeg };
inline constexpr int kLimbCount = 4;

struct LimbJoints {
    Joint root, mid, end;
};
LimbJoints limbJoints(Limb limb);
const char* limbName(Limb limb);            // "left_arm", ...
QStringList limbNames();                    // all four, in Limb order (enum parameters)
bool isArm(Limb limb);
Side sideOf(Limb limb);

// Per-performer dimensions (metres). Defaults: an average adult (about 1.75 m).
struct BodyDimensions {
    std::array<double, 2> upperArm{0.29, 0.29};   // shoulder joint -> elbow, [left, right]
    std::array<double, 2> forearm{0.27, 0.27};    // elbow -> wrist (grip point)
    std::array<double, 2> thigh{0.44, 0.44};      // hip joint -> knee
    std::array<double, 2> shank{0.43, 0.43};      // knee -> ankle
    Vec3 leftShoulder_cs{0.18, 0.08, 0.0};        // left arm root in the chest frame (right: x mirrored)
    Vec3 leftHip_ps{0.09, -0.06, 0.0};            // left leg root in the waist frame (right: x mirrored)
    Vec3 chest_ps{0.0, 0.33, 0.0};                // chest centre in the waist frame, rest pose only
    Vec3 head_cs{0.0, 0.30, 0.02};                // head centre in the chest frame
    double ankleHeight = 0.08;                    // ankle above the floor when standing
    // Tracker -> segment rotation centre, each expressed in its tracker's frame.
    Transform shoulderTrackerToChest{Vec3(0.0, -0.05, 0.10), Quat::Identity()};
    Transform waistTrackerToWaist{Vec3(0.0, 0.0, 0.10), Quat::Identity()};
    // Grip points along the tool's +y from its origin (a two-handed sword held
    // right hand forward: left hand nearer the butt).
    std::array<double, 2> grip{0.05, 0.22};       // [left, right]
    double toolLength = 1.0;
    // Each limb's absolute swivel phi in the calibration pose (degrees, body::Limb
    // order): UA = phi - calibrationSwivel. Measured when a take is calibrated.
    std::array<double, 4> calibrationSwivel{20.0, 20.0, 0.0, 0.0};
    // The calibration stance: each ankle's offset [left, right] from the point
    // straight below its hip at ankle height, in the waist's heading frame (the
    // waist's yaw only; x left, z forward), metres. Zero = feet below the hips.
    // body.foot_lock plants the feet here on calibration and keeps the offset when
    // a foot re-plants. Measured from the calibration frame of a mocap take.
    std::array<Vec3, 2> stanceOffset{Vec3::Zero(), Vec3::Zero()};

    double upperLength(Limb limb) const;
    double lowerLength(Limb limb) const;
    Vec3 limbRoot_ls(Limb limb) const;            // in the chest frame (arms) or waist frame (legs)
    Vec3 restOffset(Joint j) const;               // from the parent joint, in the rest pose

    QJsonObject toJson() const;
    // Missing keys keep their defaults; a key of the wrong shape fails with *error
    // naming it ("$.thigh: expected [left, right]"), and so does a dimension outside
    // its plausible range (body_bounds.h). A body *file* must give every key
    // (loadBodyFile, body_file.h). The old names of two keys
    // ("left_hip_ws", "chest_ws", before the _ps suffix) still read as "left_hip_ps"
    // and "chest_ps"; a file with both names of one key fails naming both. toJson
    // writes the new names.
    static bool fromJson(const QJsonObject& json, BodyDimensions* out, QString* error);
};

// The rest pose (world transforms, root at `waist_ws`): joints placed by the rest
// offsets, every rotation identity except for the root's.
Pose restPose(const BodyDimensions& dims, const Transform& waist_ws);

} // namespace kg::body
