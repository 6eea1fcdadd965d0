#include "skeleton.h"

#include "body_bounds.h"

#include <QJsonArray>

namespace kg::body {

namespace {
struct JointDef {
    const char* name;
    Joint parent;
};
constexpr JointDef kJoints[kJointCount] = {
    {"waist", Joint::Count},           {"chest", Joint::Waist},          {"head", Joint::Chest},
    {"left_shoulder", Joint::Chest},   {"left_elbow", Joint::LeftShoulder}, {"left_wrist", Joint::LeftElbow},
    {"right_shoulder", Joint::Chest},  {"right_elbow", Joint::RightShoulder}, {"right_wrist", Joint::RightElbow},
    {"left_hip", Joint::Waist},        {"left_knee", Joint::LeftHip},    {"left_ankle", Joint::LeftKnee},
    {"right_hip", Joint::Waist},       {"right_knee", Joint::RightHip},  {"right_ankle", Joint::RightKnee},
    {"tool", Joint::Waist},            {"tool_tip", Joint::Tool},
};

Vec3 mirrorX(const Vec3& v) { return Vec3(-v.x(), v.y(), v.z()); }
} // namespace

const char* jointName(Joint j) { return kJoints[idx(j)].name; }
Joint parentOf(Joint j) { return kJoints[idx(j)].parent; }

bool jointFromName(const QString& name, Joint* out)
{
    for (int i = 0; i < kJointCount; ++i)
        if (name == QLatin1String(kJoints[i].name)) {
            *out = Joint(i);
            return true;
        }
    return false;
}

LimbJoints limbJoints(Limb limb)
{
    switch (limb) {
    case Limb::LeftArm: return {Joint::LeftShoulder, Joint::LeftElbow, Joint::LeftWrist};
    case Limb::RightArm: return {Joint::RightShoulder, Joint::RightElbow, Joint::RightWrist};
    case Limb::LeftLeg: return {Joint::LeftHip, Joint::LeftKnee, Joint::LeftAnkle};
    case Limb::RightLeg: return {Joint::RightHip, Joint::RightKnee, Joint::RightAnkle};
    }
    return {Joint::LeftShoulder, Joint::LeftElbow, Joint::LeftWrist};
}

const char* limbName(Limb limb)
{
    static const char* names[] = {"left_arm", "right_arm", "left_leg", "right_leg"};
    return names[int(limb)];
}

QStringList limbNames()
{
    QStringList out;
    for (int i = 0; i < kLimbCount; ++i)
        out << limbName(Limb(i));
    return out;
}

bool isArm(Limb limb) { return limb == Limb::LeftArm || limb == Limb::RightArm; }
Side sideOf(Limb limb) { return (limb == Limb::LeftArm || limb == Limb::LeftLeg) ? Side::Left : Side::Right; }

double BodyDimensions::upperLength(Limb limb) const
{
    const int s = int(sideOf(limb));
    return isArm(limb) ? upperArm[size_t(s)] : thigh[size_t(s)];
}

double BodyDimensions::lowerLength(Limb limb) const
{
    const int s = int(sideOf(limb));
    return isArm(limb) ? forearm[size_t(s)] : shank[size_t(s)];
}

Vec3 BodyDimensions::limbRoot_ls(Limb limb) const
{
    const Vec3 left = isArm(limb) ? leftShoulder_cs : leftHip_ps;
    return sideOf(limb) == Side::Left ? left : mirrorX(left);
}

Vec3 BodyDimensions::restOffset(Joint j) const
{
    switch (j) {
    case Joint::Waist: return Vec3::Zero();
    case Joint::Chest: return chest_ps;
    case Joint::Head: return head_cs;
    case Joint::LeftShoulder: return limbRoot_ls(Limb::LeftArm);
    case Joint::RightShoulder: return limbRoot_ls(Limb::RightArm);
    case Joint::LeftHip: return limbRoot_ls(Limb::LeftLeg);
    case Joint::RightHip: return limbRoot_ls(Limb::RightLeg);
    case Joint::LeftElbow: return Vec3(0, -upperArm[0], 0);
    case Joint::RightElbow: return Vec3(0, -upperArm[1], 0);
    case Joint::LeftWrist: return Vec3(0, -forearm[0], 0);
    case Joint::RightWrist: return Vec3(0, -forearm[1], 0);
    case Joint::LeftKnee: return Vec3(0, -thigh[0], 0);
    case Joint::RightKnee: return Vec3(0, -thigh[1], 0);
    case Joint::LeftAnkle: return Vec3(0, -shank[0], 0);
    case Joint::RightAnkle: return Vec3(0, -shank[1], 0);
    case Joint::Tool: return Vec3(0.0, 0.0, 0.35);   // rest: held upright in front of the waist
    case Joint::ToolTip: return Vec3(0, toolLength, 0);
    case Joint::Count: break;
    }
    return Vec3::Zero();
}

namespace {

QJsonArray pair(const std::array<double, 2>& v) { return QJsonArray{v[0], v[1]}; }
QJsonArray vec(const Vec3& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

bool readPair(const QJsonObject& o, const char* key, std::array<double, 2>* out, QString* error)
{
    if (!o.contains(key))
        return true;
    const QJsonArray a = o.value(key).toArray();
    if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble() || a[0].toDouble() <= 0 || a[1].toDouble() <= 0) {
        *error = QStringLiteral("$.%1: expected [left, right] positive lengths in metres").arg(key);
        return false;
    }
    *out = {a[0].toDouble(), a[1].toDouble()};
    return true;
}

bool readVec(const QJsonObject& o, const char* key, Vec3* out, QString* error)
{
    if (!o.contains(key))
        return true;
    QString why;
    if (!ValueTraits<Vec3>::fromJson(o.value(key), *out, &why)) {
        *error = QStringLiteral("$.%1: %2").arg(key, why);
        return false;
    }
    return true;
}

// A key renamed in a later version: reads `key`, or else `oldKey` (an older file)
// into the same field; both in one file is refused.
bool readRenamedVec(const QJsonObject& o, const char* key, const char* oldKey, Vec3* out, QString* error)
{
    if (o.contains(key) && o.contains(oldKey)) {
        *error = QStringLiteral("$: both \"%1\" and \"%2\" (its old name) are given; keep only \"%1\"")
                     .arg(QLatin1String(key), QLatin1String(oldKey));
        return false;
    }
    return readVec(o, o.contains(oldKey) ? oldKey : key, out, error);
}

bool readTransform(const QJsonObject& o, const char* key, Transform* out, QString* error)
{
    if (!o.contains(key))
        return true;
    QString why;
    if (!ValueTraits<Transform>::fromJson(o.value(key), *out, &why)) {
        // "rotation: ..." from the reader becomes "$.KEY.rotation: ...".
        const bool member = why.startsWith(QLatin1String("position: ")) || why.startsWith(QLatin1String("rotation: "));
        *error = member ? QStringLiteral("$.%1.%2").arg(QLatin1String(key), why) : QStringLiteral("$.%1: %2").arg(QLatin1String(key), why);
        return false;
    }
    return true;
}

bool readNumber(const QJsonObject& o, const char* key, double* out, QString* error)
{
    if (!o.contains(key))
        return true;
    if (!o.value(key).isDouble() || o.value(key).toDouble() <= 0) {
        *error = QStringLiteral("$.%1: expected a positive number of metres").arg(key);
        return false;
    }
    *out = o.value(key).toDouble();
    return true;
}

} // namespace

QJsonObject BodyDimensions::toJson() const
{
    return QJsonObject{{"upper_arm", pair(upperArm)},
                       {"forearm", pair(forearm)},
                       {"thigh", pair(thigh)},
                       {"shank", pair(shank)},
                       {"left_shoulder_cs", vec(leftShoulder_cs)},
                       {"left_hip_ps", vec(leftHip_ps)},
                       {"chest_ps", vec(chest_ps)},
                       {"head_cs", vec(head_cs)},
                       {"ankle_height", ankleHeight},
                       {"shoulder_tracker_to_chest", ValueTraits<Transform>::toJson(shoulderTrackerToChest)},
                       {"waist_tracker_to_waist", ValueTraits<Transform>::toJson(waistTrackerToWaist)},
                       {"grip", pair(grip)},
                       {"tool_length", toolLength},
                       {"calibration_swivel", QJsonArray{calibrationSwivel[0], calibrationSwivel[1],
                                                         calibrationSwivel[2], calibrationSwivel[3]}},
                       {"stance_offset", QJsonArray{vec(stanceOffset[0]), vec(stanceOffset[1])}}};
}

bool BodyDimensions::fromJson(const QJsonObject& o, BodyDimensions* out, QString* error)
{
    BodyDimensions d = *out;
    QString dummy;
    QString& e = error ? *error : dummy;
    if (!readPair(o, "upper_arm", &d.upperArm, &e) || !readPair(o, "forearm", &d.forearm, &e)
        || !readPair(o, "thigh", &d.thigh, &e) || !readPair(o, "shank", &d.shank, &e)
        || !readVec(o, "left_shoulder_cs", &d.leftShoulder_cs, &e)
        || !readRenamedVec(o, "left_hip_ps", "left_hip_ws", &d.leftHip_ps, &e)
        || !readRenamedVec(o, "chest_ps", "chest_ws", &d.chest_ps, &e) || !readVec(o, "head_cs", &d.head_cs, &e)
        || !readNumber(o, "ankle_height", &d.ankleHeight, &e)
        || !readTransform(o, "shoulder_tracker_to_chest", &d.shoulderTrackerToChest, &e)
        || !readTransform(o, "waist_tracker_to_waist", &d.waistTrackerToWaist, &e)
        || !readPair(o, "grip", &d.grip, &e) || !readNumber(o, "tool_length", &d.toolLength, &e))
        return false;
    if (o.contains("calibration_swivel")) {
        const QJsonArray a = o.value("calibration_swivel").toArray();
        if (a.size() != 4) {
            e = QStringLiteral("$.calibration_swivel: expected 4 angles in degrees (left_arm, right_arm, left_leg, right_leg)");
            return false;
        }
        for (int i = 0; i < 4; ++i) {
            if (!a[i].isDouble()) {
                e = QStringLiteral("$.calibration_swivel[%1]: expected degrees").arg(i);
                return false;
            }
            d.calibrationSwivel[size_t(i)] = a[i].toDouble();
        }
    }
    if (o.contains("stance_offset")) {
        const QJsonArray a = o.value("stance_offset").toArray();
        if (a.size() != 2) {
            e = QStringLiteral("$.stance_offset: expected [left, right] offsets [x, y, z] in metres");
            return false;
        }
        for (int i = 0; i < 2; ++i) {
            QString why;
            if (!ValueTraits<Vec3>::fromJson(a[i], d.stanceOffset[size_t(i)], &why)) {
                e = QStringLiteral("$.stance_offset[%1]: %2").arg(i).arg(why);
                return false;
            }
        }
    }
    if (!checkBodyBounds(d, &e))
        return false;
    *out = d;
    return true;
}

Pose restPose(const BodyDimensions& dims, const Transform& waist_ws)
{
    Pose pose;
    pose.jointCount = kJointCount;
    pose.joints[0] = waist_ws;
    for (int i = 1; i < kJointCount; ++i) {
        const Joint j = Joint(i);
        const Transform& parent = pose.joints[size_t(idx(parentOf(j)))];
        pose.joints[size_t(i)] = Transform{parent.apply(dims.restOffset(j)), parent.rotation};
    }
    return pose;
}

} // namespace kg::body
