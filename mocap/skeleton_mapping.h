// Skeleton mapping: which joints of a mocap file are the body's semantic joints.
//
// The body joints and what each means, as a point of the file's skeleton:
//   pelvis      the hips / root segment's joint (BVH Hips, ASF root)
//   spine_low   a lumbar spine joint, the first real one above the pelvis
//   chest       the upper spine joint whose segment carries the shoulders
//   head        the head joint (base of the skull)
//   <side>_shoulder  where the upper arm (humerus) starts
//   <side>_elbow     where the forearm starts
//   <side>_wrist     where the hand starts
//   <side>_hip       where the thigh (femur) starts
//   <side>_knee      where the shank (tibia) starts
//   <side>_ankle     where the foot starts
//   <side>_toe       where the toes start (the ball of the foot)
// Sides are the performer's own. A joint's position is the file joint's position; in
// ASF terms a joint sits at its bone's START, so the elbow is the radius bone.
//
// Built-in rigs (the three in /shared/data/mocap/SOURCES.md):
//   "cmu-cgspeed-bvh"  cgspeed's BVH conversions of CMU (Hips, LeftArm, LeftForeArm, ...)
//   "cmu-asf"          CMU ASF/AMC (root, lhumerus, lradius, lwrist, ...)
//   "iclone-cc-bvh"    iClone / Character Creator retargets (CC_Base_Hip, CC_Base_L_Upperarm, ...)
//
// JSON for more rigs:
//   {"rig": "my-rig", "joints": {"pelvis": "Hips", "spine_low": "Spine", ...}}
// Every body joint must be named by a non-empty string (one file joint may serve
// several body joints); unknown keys are refused. Errors name the file and the JSON path ("rig.json: $.joints: missing body
// joint 'left_wrist'"); syntax errors give line and column.
// Thread: immutable data and pure functions; any thread.
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>
#include <vector>

namespace kg::mocap {

enum class BodyJoint : int {
    Pelvis = 0,
    SpineLow,
    Chest,
    Head,
    LeftShoulder,
    LeftElbow,
    LeftWrist,
    LeftHip,
    LeftKnee,
    LeftAnkle,
    LeftToe,
    RightShoulder,
    RightElbow,
    RightWrist,
    RightHip,
    RightKnee,
    RightAnkle,
    RightToe,
    Count
};

inline constexpr int kBodyJointCount = static_cast<int>(BodyJoint::Count);
inline constexpr int bodyIndex(BodyJoint j) { return static_cast<int>(j); }

const char* bodyJointName(BodyJoint j);                   // "pelvis", "left_elbow", ...
std::optional<BodyJoint> bodyJointFromName(const QString& name);

struct RigMapping {
    QString rig;                                          // e.g. "cmu-asf"
    std::array<QString, kBodyJointCount> joints;          // file joint name per body joint

    const QString& joint(BodyJoint j) const { return joints[std::size_t(bodyIndex(j))]; }
};

// The three built-in rigs, in a fixed order.
const std::vector<RigMapping>& builtinRigs();
// A built-in rig by name, or nullopt.
std::optional<RigMapping> builtinRig(const QString& rig);

// JSON form. fileName is only used in messages.
std::optional<RigMapping> rigMappingFromJson(const QByteArray& json, const QString& fileName, QString* error);
std::optional<RigMapping> loadRigMapping(const QString& path, QString* error);
QByteArray rigMappingToJson(const RigMapping& mapping);

} // namespace kg::mocap
