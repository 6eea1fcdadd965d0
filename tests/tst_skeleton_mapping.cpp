// Skeleton mapping: the body joints, the three built-in rigs, rig detection on every
// real file, the JSON rig format and its refusals, binding errors, and body poses on
// the real takes: limb lengths per rig, upright posture, the two-handed grip of the
// swordplay takes.
#include "support/mocap_data.h"
#include "mocap/amc_reader.h"
#include "mocap/bvh_reader.h"
#include "mocap/data_dir.h"
#include "mocap/rig_binding.h"

#include <QSet>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;
using namespace kg::mocap;

namespace {


std::optional<MotionClip> readTake(const QString& dir, const QString& file, QString* err)
{
    if (file == QLatin1String("124_08.amc"))
        return readAsfAmcFiles(dir + "/124.asf", dir + "/124_08.amc", err);
    return readBvhFile(dir + "/" + file, err);
}

void addTakes()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("rig");
    for (const char* f : {"13_32.bvh", "13_42.bvh"})
        QTest::newRow(f) << f << "cmu-cgspeed-bvh";
    for (const char* f : {"02_06_iclone.bvh", "02_07_iclone.bvh", "02_08_iclone.bvh", "06_10_iclone.bvh", "07_02_iclone.bvh"})
        QTest::newRow(f) << f << "iclone-cc-bvh";
    QTest::newRow("124_08.amc") << "124_08.amc" << "cmu-asf";
}

// A custom rig's JSON with every body joint named "<prefix><body joint>".
QByteArray customRigJson(const QString& rig, const QString& prefix, const QString& skip = {})
{
    QByteArray joints;
    for (int i = 0; i < kBodyJointCount; ++i) {
        const QString name = QLatin1String(bodyJointName(BodyJoint(i)));
        if (name == skip)
            continue;
        if (!joints.isEmpty())
            joints += ", ";
        joints += QStringLiteral("\"%1\": \"%2%1\"").arg(name, prefix).toUtf8();
    }
    return QStringLiteral("{\"rig\": \"%1\", \"joints\": {").arg(rig).toUtf8() + joints + "}}";
}

// A one-frame BVH whose joints are named "x_<body joint>", in a chain.
QByteArray customBvh()
{
    QByteArray text = "HIERARCHY\n";
    QByteArray close;
    for (int i = 0; i < kBodyJointCount; ++i) {
        text += (i == 0 ? "ROOT x_" : "JOINT x_") + QByteArray(bodyJointName(BodyJoint(i))) + "\n{\nOFFSET 0 1 0\n";
        text += i == 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n" : "CHANNELS 3 Zrotation Yrotation Xrotation\n";
        close += "}\n";
    }
    text += close + "MOTION\nFrames: 1\nFrame Time: 0.01\n";
    for (int c = 0; c < 3 + 3 * kBodyJointCount; ++c)
        text += c == 0 ? "0" : " 0";
    return text + "\n";
}

} // namespace

class TestSkeletonMapping : public QObject {
    Q_OBJECT

private slots:
    void bodyJointNamesRoundTrip()
    {
        QCOMPARE(kBodyJointCount, 18);
        QCOMPARE(QString(bodyJointName(BodyJoint::LeftElbow)), QString("left_elbow"));
        QCOMPARE(QString(bodyJointName(BodyJoint::SpineLow)), QString("spine_low"));
        for (int i = 0; i < kBodyJointCount; ++i)
            QCOMPARE(bodyJointFromName(QLatin1String(bodyJointName(BodyJoint(i)))), std::optional<BodyJoint>(BodyJoint(i)));
        QVERIFY(!bodyJointFromName("left_elbw"));
    }

    void builtinRigsNameEveryJointOnce()
    {
        QCOMPARE(builtinRigs().size(), std::size_t(3));
        for (const RigMapping& m : builtinRigs()) {
            QSet<QString> names;
            for (const QString& n : m.joints) {
                QVERIFY2(!n.isEmpty(), qPrintable(m.rig));
                names.insert(n);
            }
            QCOMPARE(names.size(), kBodyJointCount);
            QVERIFY(builtinRig(m.rig));
        }
        QCOMPARE(builtinRig("cmu-asf")->joint(BodyJoint::LeftElbow), QString("lradius"));   // bone start
        QCOMPARE(builtinRig("cmu-cgspeed-bvh")->joint(BodyJoint::RightWrist), QString("RightHand"));
        QCOMPARE(builtinRig("iclone-cc-bvh")->joint(BodyJoint::LeftShoulder), QString("CC_Base_L_Upperarm"));
        QVERIFY(!builtinRig("no-such-rig"));
    }

    void detectsTheRigOfEveryFile_data() { addTakes(); }

    void detectsTheRigOfEveryFile()
    {
        REQUIRE_MOCAP_DATA(dir);
        QFETCH(QString, file);
        QFETCH(QString, rig);
        QString err;
        const std::optional<MotionClip> clip = readTake(dir, file, &err);
        QVERIFY2(clip, qPrintable(err));
        const std::optional<RigBinding> b = detectRig(*clip, &err);
        QVERIFY2(b, qPrintable(err));
        QCOMPARE(b->mapping.rig, rig);
        for (int i = 0; i < kBodyJointCount; ++i)
            QCOMPARE(clip->joints[std::size_t(b->jointIndex[std::size_t(i)])].name, b->mapping.joints[std::size_t(i)]);
        // The other built-in rigs do not fit this file.
        for (const RigMapping& m : builtinRigs())
            if (m.rig != rig)
                QVERIFY(!bindRig(*clip, m, &err));
    }

    // Per rig, on every frame: bones are rigid, thighs 0.3-0.55 m, upper arms 0.2-0.4 m,
    // forearms and shanks plausible; head above pelvis above both ankles (even
    // 02_06, bending over to scoop something up).
    void limbLengthsAndPostureArePlausible_data() { addTakes(); }

    void limbLengthsAndPostureArePlausible()
    {
        REQUIRE_MOCAP_DATA(dir);
        QFETCH(QString, file);
        QString err;
        const MotionClip clip = *readTake(dir, file, &err);
        const RigBinding b = *detectRig(clip, &err);
        const std::vector<BodyPose> poses = bodyPoses(clip, b);
        QCOMPARE(int(poses.size()), clip.frameCount());
        struct Segment {
            const char* name;
            BodyJoint from, to;
            double lo, hi;
        };
        const Segment segments[] = {
            {"left thigh", BodyJoint::LeftHip, BodyJoint::LeftKnee, 0.3, 0.55},
            {"right thigh", BodyJoint::RightHip, BodyJoint::RightKnee, 0.3, 0.55},
            {"left upper arm", BodyJoint::LeftShoulder, BodyJoint::LeftElbow, 0.2, 0.4},
            {"right upper arm", BodyJoint::RightShoulder, BodyJoint::RightElbow, 0.2, 0.4},
            {"left forearm", BodyJoint::LeftElbow, BodyJoint::LeftWrist, 0.15, 0.35},
            {"right forearm", BodyJoint::RightElbow, BodyJoint::RightWrist, 0.15, 0.35},
            {"left shank", BodyJoint::LeftKnee, BodyJoint::LeftAnkle, 0.3, 0.55},
            {"right shank", BodyJoint::RightKnee, BodyJoint::RightAnkle, 0.3, 0.55},
        };
        QStringList lengths;
        for (const Segment& s : segments) {
            const double first = (poses[0].position(s.from) - poses[0].position(s.to)).norm();
            lengths << QStringLiteral("%1 %2").arg(QLatin1String(s.name)).arg(first, 0, 'f', 3);
            QVERIFY2(first > s.lo && first < s.hi, qPrintable(QStringLiteral("%1: %2 m").arg(s.name).arg(first)));
            for (const BodyPose& p : poses)
                QVERIFY(std::abs((p.position(s.from) - p.position(s.to)).norm() - first) < 1e-9);
        }
        qInfo("%s (%s): %s", qPrintable(file), qPrintable(b.mapping.rig), qPrintable(lengths.join(", ")));
        for (const BodyPose& p : poses) {
            QVERIFY(p.position(BodyJoint::Head).y() > p.position(BodyJoint::Pelvis).y());
            QVERIFY(p.position(BodyJoint::Pelvis).y() > p.position(BodyJoint::LeftAnkle).y());
            QVERIFY(p.position(BodyJoint::Pelvis).y() > p.position(BodyJoint::RightAnkle).y());
        }
    }

    // The swordplay takes hold the sword with both hands for much of the time: the
    // wrists are under 0.35 m apart on a good share of frames.
    void swordplayWristsAreClose_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("share");
        QTest::newRow("02_07") << "02_07_iclone.bvh" << 0.8;
        QTest::newRow("02_08") << "02_08_iclone.bvh" << 0.35;
    }

    void swordplayWristsAreClose()
    {
        REQUIRE_MOCAP_DATA(dir);
        QFETCH(QString, file);
        QFETCH(double, share);
        QString err;
        const MotionClip clip = *readBvhFile(dir + "/" + file, &err);
        const RigBinding b = *detectRig(clip, &err);
        std::vector<double> d;
        for (const BodyPose& p : bodyPoses(clip, b))
            d.push_back((p.position(BodyJoint::LeftWrist) - p.position(BodyJoint::RightWrist)).norm());
        const auto close = std::count_if(d.begin(), d.end(), [](double x) { return x < 0.35; });
        std::sort(d.begin(), d.end());
        qInfo("%s: wrist-to-wrist min %.3f median %.3f max %.3f m; under 0.35 m on %d of %d frames", qPrintable(file),
              d.front(), d[d.size() / 2], d.back(), int(close), int(d.size()));
        QVERIFY(double(close) >= share * double(d.size()));
    }

    // In ASF terms the elbow is where the radius starts: shoulder-to-elbow is the
    // humerus length, elbow-to-wrist the radius length.
    void asfJointsAreAtBoneStarts()
    {
        REQUIRE_MOCAP_DATA(dir);
        QString err;
        const AsfSkeleton s = *readAsfFile(dir + "/124.asf", &err);
        const MotionClip clip = *readAmcFile(dir + "/124_08.amc", s, &err);
        const RigBinding b = *bindRig(clip, *builtinRig("cmu-asf"), &err);
        const BodyPose p = bodyPose(clip, b, 100);
        const double u = s.metresPerUnit();
        const double humerus = s.bones[std::size_t(s.boneIndex("lhumerus"))].length * u;
        const double radius = s.bones[std::size_t(s.boneIndex("lradius"))].length * u;
        QVERIFY(std::abs((p.position(BodyJoint::LeftShoulder) - p.position(BodyJoint::LeftElbow)).norm() - humerus) < 1e-12);
        QVERIFY(std::abs((p.position(BodyJoint::LeftElbow) - p.position(BodyJoint::LeftWrist)).norm() - radius) < 1e-12);
    }

    void bodyPoseIsTheMappedWorldTransforms()
    {
        REQUIRE_MOCAP_DATA(dir);
        QString err;
        const MotionClip clip = *readBvhFile(dir + "/07_02_iclone.bvh", &err);
        const RigBinding b = *detectRig(clip, &err);
        const std::vector<Transform> w = clip.worldTransforms(50);
        const BodyPose p = bodyPose(clip, b, 50);
        for (int i = 0; i < kBodyJointCount; ++i) {
            const Transform& t = w[std::size_t(clip.jointIndex(b.mapping.joints[std::size_t(i)]))];
            QCOMPARE(p.joints[std::size_t(i)].position, t.position);
            QCOMPARE(p.joints[std::size_t(i)].rotation.coeffs(), t.rotation.coeffs());
        }
        const Pose pose = toPose(p);
        QCOMPARE(pose.jointCount, kBodyJointCount);
        QCOMPARE(pose.joints[std::size_t(bodyIndex(BodyJoint::Head))].position, p.position(BodyJoint::Head));
        QCOMPARE(bodyPoses(clip, b)[50].position(BodyJoint::LeftToe), p.position(BodyJoint::LeftToe));
    }

    void customRigFromJson()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("x-rig.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(customRigJson("x-rig", "x_"));
        f.close();
        QString err;
        const std::optional<RigMapping> m = loadRigMapping(path, &err);
        QVERIFY2(m, qPrintable(err));
        QCOMPARE(m->rig, QString("x-rig"));
        QCOMPARE(m->joint(BodyJoint::RightToe), QString("x_right_toe"));
        // Saved form reads back the same.
        const std::optional<RigMapping> again = rigMappingFromJson(rigMappingToJson(*m), "again.json", &err);
        QVERIFY2(again, qPrintable(err));
        QCOMPARE(again->joints, m->joints);

        // Detection picks it among the built-ins for a file with its names.
        const std::optional<MotionClip> clip = readBvhText(customBvh(), "x.bvh", &err, {1.0});
        QVERIFY2(clip, qPrintable(err));
        QVERIFY(!detectRig(*clip, &err));
        QVERIFY2(err.contains("x.bvh: no known rig fits"), qPrintable(err));
        std::vector<RigMapping> candidates = builtinRigs();
        candidates.push_back(*m);
        const std::optional<RigBinding> b = detectRig(*clip, candidates, &err);
        QVERIFY2(b, qPrintable(err));
        QCOMPARE(b->mapping.rig, QString("x-rig"));
        QCOMPARE(b->index(BodyJoint::Head), clip->jointIndex("x_head"));
    }

    void customRigMissingAJointIsRefused()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("broken-rig.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(customRigJson("broken", "x_", "left_wrist"));
        f.close();
        QString err;
        QVERIFY(!loadRigMapping(path, &err));
        QCOMPARE(err, path + ": $.joints: missing body joint 'left_wrist'");
    }

    void badRigJsonIsRefused_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("message");
        QTest::newRow("syntax") << QByteArray("{\"rig\": \"a\",\n \"joints\": {\"pelvis\" \"Hips\"}}")
                                << "rig.json: $: not valid JSON: missing name separator at line 2, column 23";
        QTest::newRow("not an object") << QByteArray("[1, 2]") << "rig.json: $: expected a JSON object";
        QTest::newRow("no rig") << QByteArray("{\"joints\": {}}") << "rig.json: $: missing \"rig\"";
        QTest::newRow("empty rig") << QByteArray("{\"rig\": \" \", \"joints\": {}}") << "rig.json: $.rig: expected a non-empty string";
        QTest::newRow("no joints") << QByteArray("{\"rig\": \"a\"}") << "rig.json: $: missing \"joints\"";
        QTest::newRow("joints not an object") << QByteArray("{\"rig\": \"a\", \"joints\": []}") << "rig.json: $.joints: expected an object";
        QTest::newRow("unknown key") << QByteArray("{\"rig\": \"a\", \"joints\": {}, \"units\": 1}") << "rig.json: $.units: unknown key";
        QTest::newRow("unknown body joint") << customRigJson("a", "x_").replace("\"left_toe\"", "\"left_toe_tip\"")
                                            << "rig.json: $.joints.left_toe_tip: unknown body joint (known: pelvis, spine_low,";
        QTest::newRow("not a string") << customRigJson("a", "x_").replace("\"x_head\"", "3")
                                      << "rig.json: $.joints.head: expected the file joint's name";
        QTest::newRow("several missing") << QByteArray("{\"rig\": \"a\", \"joints\": {\"pelvis\": \"Hips\"}}")
                                         << "rig.json: $.joints: missing body joints 'spine_low', 'chest', 'head', 'left_shoulder',";
    }

    void badRigJsonIsRefused()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, message);
        QString err;
        QVERIFY(!rigMappingFromJson(json, "rig.json", &err));
        QVERIFY2(err.startsWith(message), qPrintable(err));
    }

    // A mapping whose joint the file lacks: the error names clip, rig and the joint.
    void bindingNamesTheMissingJoint()
    {
        QString err;
        const MotionClip clip = *readBvhText(customBvh(), "x.bvh", &err, {1.0});
        RigMapping m = *rigMappingFromJson(customRigJson("x-rig", "x_"), "x.json", &err);
        m.joints[std::size_t(bodyIndex(BodyJoint::LeftKnee))] = "x_left_kne";
        QVERIFY(!bindRig(clip, m, &err));
        QCOMPARE(err, QString("x.bvh: rig 'x-rig' does not fit: no joint for left_knee -> 'x_left_kne'"));
        QVERIFY(!detectRig(clip, {m}, &err));
        QVERIFY2(err.contains("closest is 'x-rig', which lacks left_knee -> 'x_left_kne'"), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestSkeletonMapping)
#include "tst_skeleton_mapping.moc"
