#include "skeleton_mapping.h"

#include "io/bounded_file.h"

#include "graph/json_file.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

namespace kg::mocap {

namespace {

constexpr const char* kNames[kBodyJointCount] = {
    "pelvis",         "spine_low",      "chest",       "head",
    "left_shoulder",  "left_elbow",     "left_wrist",  "left_hip",  "left_knee",  "left_ankle",  "left_toe",
    "right_shoulder", "right_elbow",    "right_wrist", "right_hip", "right_knee", "right_ankle", "right_toe",
};

RigMapping make(const char* rig, std::initializer_list<const char*> names)
{
    RigMapping m;
    m.rig = QString::fromLatin1(rig);
    int i = 0;
    for (const char* n : names)
        m.joints[std::size_t(i++)] = QString::fromLatin1(n);
    Q_ASSERT(i == kBodyJointCount);
    return m;
}

} // namespace

const char* bodyJointName(BodyJoint j)
{
    const int i = bodyIndex(j);
    return i >= 0 && i < kBodyJointCount ? kNames[i] : "?";
}

std::optional<BodyJoint> bodyJointFromName(const QString& name)
{
    for (int i = 0; i < kBodyJointCount; ++i)
        if (name == QLatin1String(kNames[i]))
            return BodyJoint(i);
    return std::nullopt;
}

const std::vector<RigMapping>& builtinRigs()
{
    // Order: pelvis, spine_low, chest, head, left shoulder elbow wrist hip knee ankle
    // toe, right the same.
    static const std::vector<RigMapping> rigs{
        // cgspeed: Spine sits at the top of the ASF lowerback, Spine1 at the top of the
        // upperback, and Spine1's children carry the clavicles (the thorax is dropped).
        make("cmu-cgspeed-bvh",
             {"Hips", "Spine", "Spine1", "Head",
              "LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
              "RightArm", "RightForeArm", "RightHand", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"}),
        // ASF joints sit at their bone's start: upperback starts at the top of the
        // lowerback, thorax holds the clavicles.
        make("cmu-asf",
             {"root", "upperback", "thorax", "head",
              "lhumerus", "lradius", "lwrist", "lfemur", "ltibia", "lfoot", "ltoes",
              "rhumerus", "rradius", "rwrist", "rfemur", "rtibia", "rfoot", "rtoes"}),
        // Character Creator: Waist is the first spine joint (8 cm above the hip),
        // Spine02 carries the clavicles.
        make("iclone-cc-bvh",
             {"CC_Base_Hip", "CC_Base_Waist", "CC_Base_Spine02", "CC_Base_Head",
              "CC_Base_L_Upperarm", "CC_Base_L_Forearm", "CC_Base_L_Hand", "CC_Base_L_Thigh", "CC_Base_L_Calf",
              "CC_Base_L_Foot", "CC_Base_L_ToeBase",
              "CC_Base_R_Upperarm", "CC_Base_R_Forearm", "CC_Base_R_Hand", "CC_Base_R_Thigh", "CC_Base_R_Calf",
              "CC_Base_R_Foot", "CC_Base_R_ToeBase"}),
    };
    return rigs;
}

std::optional<RigMapping> builtinRig(const QString& rig)
{
    for (const RigMapping& m : builtinRigs())
        if (m.rig == rig)
            return m;
    return std::nullopt;
}

std::optional<RigMapping> rigMappingFromJson(const QByteArray& json, const QString& fileName, QString* error)
{
    auto refuse = [&](const QString& path, const QString& message) -> std::optional<RigMapping> {
        if (error)
            *error = QStringLiteral("%1: %2: %3").arg(fileName, path, message);
        return std::nullopt;
    };
    QJsonDocument doc;
    QString syntax;
    if (!parseJson(json, &doc, &syntax))
        return refuse(QStringLiteral("$"), syntax);
    if (!doc.isObject())
        return refuse(QStringLiteral("$"), QStringLiteral("expected a JSON object {\"rig\": ..., \"joints\": {...}}"));
    const QJsonObject root = doc.object();
    for (auto it = root.begin(); it != root.end(); ++it)
        if (it.key() != QLatin1String("rig") && it.key() != QLatin1String("joints"))
            return refuse(QStringLiteral("$.%1").arg(it.key()), QStringLiteral("unknown key (expected \"rig\" and \"joints\")"));
    RigMapping m;
    const QJsonValue rig = root.value(QLatin1String("rig"));
    if (rig.isUndefined())
        return refuse(QStringLiteral("$"), QStringLiteral("missing \"rig\" (the rig's name)"));
    if (!rig.isString() || rig.toString().trimmed().isEmpty())
        return refuse(QStringLiteral("$.rig"), QStringLiteral("expected a non-empty string"));
    m.rig = rig.toString();
    const QJsonValue joints = root.value(QLatin1String("joints"));
    if (joints.isUndefined())
        return refuse(QStringLiteral("$"), QStringLiteral("missing \"joints\" (body joint -> file joint name)"));
    if (!joints.isObject())
        return refuse(QStringLiteral("$.joints"), QStringLiteral("expected an object {\"pelvis\": \"Hips\", ...}"));
    const QJsonObject j = joints.toObject();
    for (auto it = j.begin(); it != j.end(); ++it) {
        const QString path = QStringLiteral("$.joints.%1").arg(it.key());
        const std::optional<BodyJoint> body = bodyJointFromName(it.key());
        if (!body) {
            QStringList known;
            for (const char* n : kNames)
                known << QLatin1String(n);
            return refuse(path, QStringLiteral("unknown body joint (known: %1)").arg(known.join(QStringLiteral(", "))));
        }
        if (!it.value().isString() || it.value().toString().isEmpty())
            return refuse(path, QStringLiteral("expected the file joint's name, a non-empty string"));
        m.joints[std::size_t(bodyIndex(*body))] = it.value().toString();
    }
    QStringList missing;
    for (int i = 0; i < kBodyJointCount; ++i)
        if (m.joints[std::size_t(i)].isEmpty())
            missing << QStringLiteral("'%1'").arg(QLatin1String(kNames[i]));
    if (!missing.isEmpty())
        return refuse(QStringLiteral("$.joints"), QStringLiteral("missing body joint%1 %2")
                                                      .arg(missing.size() > 1 ? QStringLiteral("s") : QString(),
                                                           missing.join(QStringLiteral(", "))));
    return m;
}

std::optional<RigMapping> loadRigMapping(const QString& path, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Json, &bytes, error))
        return std::nullopt;
    return rigMappingFromJson(bytes, path, error);
}

QByteArray rigMappingToJson(const RigMapping& mapping)
{
    QJsonObject joints;
    for (int i = 0; i < kBodyJointCount; ++i)
        joints.insert(QLatin1String(kNames[i]), mapping.joints[std::size_t(i)]);
    QJsonObject root;
    root.insert(QStringLiteral("rig"), mapping.rig);
    root.insert(QStringLiteral("joints"), joints);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

} // namespace kg::mocap
