// CMU ASF/AMC: the skeleton reader, the AMC reader, the Acclaim forward kinematics
// (bone rotation C * M * C^-1, bone vector direction * length, joints at bone
// starts), units (1 unit = 1/0.45 inch), refusal of garbled files with file and line,
// plausibility on the real 124.asf / 124_08.amc, and ASF -> BVH conversion.
#include "support/mocap_data.h"
#include "mocap/amc_reader.h"
#include "mocap/bvh_reader.h"
#include "mocap/bvh_writer.h"
#include "mocap/data_dir.h"
#include "mocap/units.h"

#include <QRegularExpression>
#include <QTest>

#include <numbers>

using namespace kg;
using namespace kg::mocap;

namespace {


// root -> arm -> hand, root -> leg. The arm's axis turns its local frame 90 degrees
// about z, so its rx turns about world y.
const QByteArray kAsf = R"(# a test skeleton
:version 1.10
:name test
:units
  mass 1.0
  length 0.45
  angle deg
:documentation
  free text : even with a colon
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name arm
     direction 1 0 0
     length 2
     axis 0 0 90 XYZ
    dof rx
    limits (-180.0 180.0)
  end
  begin
     id 2
     name hand
     direction 0 1 0
     length 1
     axis 0 0 0 XYZ
    dof rx ry rz
    limits (-inf inf)
           (-10 10)
           (-20, 20)
  end
  begin
     id 3
     name leg
     direction 0 -1 0
     length 3
     axis 0 0 0 XYZ
  end
:hierarchy
  begin
    root arm leg
    arm hand
  end
)";

const QByteArray kAmc = R"(# comment
:FULLY-SPECIFIED
:DEGREES
1
root 1 2 3 0 0 0
arm 90
hand 0 0 0
2
root 0 0 0 0 90 0
arm 0
hand 10 20 30
)";

Quat rot(int axis, double degrees)
{
    return Quat(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Vec3::Unit(axis)));
}

// 1-based line of the n-th (0-based) line containing `marker`; 0 if none.
int lineOf(const QByteArray& text, const QByteArray& marker, int occurrence = 0)
{
    const QList<QByteArray> lines = text.split('\n');
    for (int i = 0; i < lines.size(); ++i)
        if (lines[i].contains(marker) && occurrence-- == 0)
            return i + 1;
    return 0;
}

// 1-based line of the first line equal to `line`; 0 if none.
int exactLine(const QByteArray& text, const QByteArray& line)
{
    const QList<QByteArray> lines = text.split('\n');
    for (int i = 0; i < lines.size(); ++i)
        if (lines[i] == line)
            return i + 1;
    return 0;
}

int lineCount(const QByteArray& text)
{
    return int(text.count('\n')) + (text.endsWith('\n') ? 0 : 1);
}

QByteArray replaced(QByteArray text, const QByteArray& from, const QByteArray& to)
{
    const qsizetype at = text.indexOf(from);
    Q_ASSERT(at >= 0);
    return text.replace(at, from.size(), to);
}

} // namespace

class TestAsfAmc : public QObject {
    Q_OBJECT

private slots:
    void readsTheSkeleton()
    {
        QString err;
        const std::optional<AsfSkeleton> s = readAsfText(kAsf, "test.asf", &err);
        QVERIFY2(s, qPrintable(err));
        QCOMPARE(s->name, QString("test"));
        QCOMPARE(s->lengthUnit, 0.45);
        QVERIFY(s->anglesInDegrees);
        QCOMPARE(s->metresPerUnit(), 0.0254 / 0.45);
        QCOMPARE(s->rootOrder.size(), std::size_t(6));
        QCOMPARE(s->rootOrder[3], Channel::Xrotation);
        QCOMPARE(s->bones.size(), std::size_t(3));
        const AsfBone& hand = s->bones[1];
        QCOMPARE(hand.name, QString("hand"));
        QCOMPARE(hand.id, 2);
        QCOMPARE(hand.dof, (std::vector<Channel>{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}));
        QCOMPARE(hand.limits.size(), std::size_t(3));
        QVERIFY(std::isinf(hand.limits[0].first) && hand.limits[0].first < 0);
        QCOMPARE(hand.limits[2].second, 20.0);
        QCOMPARE(hand.parent, 0);
        QCOMPARE(s->bones[0].children, std::vector<int>{1});
        QCOMPARE(s->rootChildren, (std::vector<int>{0, 2}));
        QCOMPARE(s->bones[2].limits.size(), std::size_t(0));
        QVERIFY(s->bones[0].axisRotation().isApprox(rot(2, 90), 1e-12));
    }

    // Joints sit at bone starts, offsets are the parent bone's vector, leaves get end
    // sites at their tips.
    void skeletonBecomesAClip()
    {
        QString err;
        const MotionClip clip = clipFromAsf(*readAsfText(kAsf, "test.asf", &err));
        QCOMPARE(clip.checkConsistency(), QString());
        const QStringList names{"root", "arm", "hand", "hand_end", "leg", "leg_end"};
        const std::vector<int> parents{-1, 0, 1, 2, 0, 4};
        QCOMPARE(clip.joints.size(), std::size_t(6));
        for (std::size_t i = 0; i < 6; ++i) {
            QCOMPARE(clip.joints[i].name, names[qsizetype(i)]);
            QCOMPARE(clip.joints[i].parent, parents[i]);
        }
        QCOMPARE(clip.joints[1].offset, Vec3::Zero());
        QCOMPARE(clip.joints[2].offset, Vec3(2, 0, 0));
        QCOMPARE(clip.joints[3].offset, Vec3(0, 1, 0));
        QCOMPARE(clip.joints[5].offset, Vec3(0, -3, 0));
        QVERIFY(clip.joints[3].endSite && clip.joints[5].endSite);
        QCOMPARE(clip.channelCount, 10);
        QCOMPARE(clip.eulerConvention, EulerConvention::ExtrinsicAsListed);
        QCOMPARE(clip.frameTime, 1.0 / 120.0);
    }

    // The bone's rotation relative to its parent is C * M * C^-1, M composed about
    // the fixed axes in dof order (rx ry rz: M = Rz Ry Rx).
    void forwardKinematicsIsCMCInverse()
    {
        QString err;
        const AsfSkeleton s = *readAsfText(kAsf, "test.asf", &err);
        const std::optional<MotionClip> clip = readAmcText(kAmc, "test.amc", s, &err);
        QVERIFY2(clip, qPrintable(err));
        QCOMPARE(clip->frameCount(), 2);
        const double u = kCmuMetresPerUnit;

        // Frame 1: root at (1, 2, 3); arm rx 90 about its C frame's x = world y: the arm
        // vector (2, 0, 0) turns to (0, 0, -2).
        std::vector<Transform> w = clip->worldTransforms(0);
        QVERIFY(w[0].position.isApprox(Vec3(1, 2, 3) * u, 1e-12));
        QVERIFY(w[1].rotation.isApprox(rot(1, 90), 1e-12));
        QVERIFY(w[2].position.isApprox(Vec3(1, 2, 1) * u, 1e-12));   // hand starts at the arm's end
        QVERIFY(w[3].position.isApprox(Vec3(1, 3, 1) * u, 1e-12));
        QVERIFY(w[5].position.isApprox(Vec3(1, -1, 3) * u, 1e-12));

        // Frame 2: root RY 90; hand rx ry rz = 10 20 30 about fixed axes.
        w = clip->worldTransforms(1);
        const Quat root = rot(1, 90);
        const Quat m = rot(2, 30) * rot(1, 20) * rot(0, 10);
        QVERIFY(w[2].position.isApprox(root * Vec3(2, 0, 0) * u, 1e-12));
        QVERIFY(w[2].rotation.isApprox(root * m, 1e-12));
        QVERIFY(w[3].position.isApprox(w[2].position + root * (m * Vec3(0, 1, 0)) * u, 1e-12));
    }

    void radiansAreConvertedToDegrees()
    {
        QByteArray asf = replaced(kAsf, "angle deg", "angle rad");
        asf = replaced(asf, "axis 0 0 90 XYZ", "axis 0 0 1.5707963267948966 XYZ");
        asf = replaced(asf, "(-10 10)", "(-0.5 0.5)");
        QString err;
        const std::optional<AsfSkeleton> s = readAsfText(asf, "rad.asf", &err);
        QVERIFY2(s, qPrintable(err));
        QVERIFY(!s->anglesInDegrees);
        QVERIFY(std::abs(s->bones[0].axisDegrees.z() - 90.0) < 1e-12);
        QVERIFY(std::abs(s->bones[1].limits[1].second - 0.5 * 180.0 / std::numbers::pi) < 1e-12);
        QByteArray amc = replaced(kAmc, ":DEGREES", ":RADIANS");
        amc = replaced(amc, "arm 90", "arm 1.5707963267948966");
        const std::optional<MotionClip> clip = readAmcText(amc, "rad.amc", *s, &err);
        QVERIFY2(clip, qPrintable(err));
        QVERIFY(std::abs(clip->frame(0)[6] - 90.0) < 1e-12);
        QVERIFY(clip->worldTransforms(0)[1].rotation.isApprox(rot(1, 90), 1e-12));
    }

    void garbledSkeletonIsRefusedWithFileAndLine_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("what");
        auto row = [](const char* name, const QByteArray& text, int line, const QString& what) {
            QTest::newRow(name) << text << line << what;
        };
        // A root order that leaves a channel out is the ASF's fault (issue 24: it was
        // blamed on the AMC's first line), and so is a :root with no order.
        QByteArray t = replaced(kAsf, "order TX TY TZ RX RY RZ", "order TX TY RX RY RZ");
        row("root order without TZ", t, lineOf(t, "order TX"),
            "the root order lists 5 of TX TY TZ RX RY RZ: the root needs its position and rotation, each channel once");
        t = replaced(kAsf, "   order TX TY TZ RX RY RZ\n", "");
        row("root without order", t, lineOf(t, ":root"), ":root has no order line");
        t = replaced(kAsf, "direction 1 0 0", "direction 1 zero 0");
        row("non-numeric direction", t, lineOf(t, "direction 1 zero"), "expected 3 numbers after direction, found 'zero'");
        t = replaced(kAsf, "length 2\n", "length\n");
        row("missing length value", t, lineOf(t, "     length"), "expected the bone length, found end of line");
        t = replaced(kAsf, "    limits (-180.0 180.0)\n  end\n", "    limits (-180.0 180.0)\n");
        row("bone without end", t, lineOf(t, "id 2") - 1, "expected id, name, direction, length, axis, dof, limits or end in a bone, found 'begin'");
        t = replaced(kAsf, "           (-20, 20)\n", "");
        row("too few limits", t, lineOf(t, "end", 1),
            "expected 3 limit pair(s) for the 3 dof of bone 'hand', found 4 value(s) then 'end'");
        t = replaced(kAsf, "(-20, 20)", "(-20, 20) (1 2)");
        row("too many limits", t, lineOf(t, "(1 2)"), "more limits than the 3 dof of bone 'hand'");
        t = replaced(kAsf, "(-10 10)", "(10 -10)");
        row("limits reversed", t, lineOf(t, "(-20, 20)"), "minimum 10 above maximum -10");
        t = replaced(kAsf, "arm hand\n", "arm hnad\n");
        row("unknown bone in hierarchy", t, lineOf(t, "arm hnad"), "unknown bone 'hnad' in the :hierarchy");
        t = replaced(kAsf, "root arm leg", "root arm");
        row("bone not in hierarchy", t, lineCount(t),
            QStringLiteral("bone 'leg' (begun on line %1) is not in the :hierarchy").arg(lineOf(t, "id 3") - 1));
        t = replaced(kAsf, "arm hand\n", "arm hand leg\n");
        row("second parent", t, lineOf(t, "arm hand leg"), "bone 'leg' is given a second parent ('arm')");
        t = replaced(kAsf, "root arm leg\n    arm hand\n", "root leg\n    arm hand\n    hand arm\n");
        row("cycle", t, lineOf(t, "hand arm"), "the :hierarchy makes 'arm' its own ancestor");
        t = replaced(kAsf, "dof rx\n", "dof rx l\n");
        row("stretch dof", t, lineOf(t, "dof rx l"), "dof 'l' (bone stretch) is not supported");
        t = replaced(kAsf, "angle deg", "angle grad");
        row("unknown angle unit", t, lineOf(t, "angle grad"), "expected 'deg' or 'rad' after angle, found 'grad'");
        t = replaced(kAsf, "name leg", "name arm");
        row("duplicate bone", t, lineOf(t, "end", 2), "second bone named 'arm'");
        t = replaced(kAsf, "order TX TY TZ RX RY RZ", "order TX TY TQ");
        row("bad root order", t, lineOf(t, "order TX"), "found 'TQ'");
        t = replaced(kAsf, "axis 0 0 90 XYZ", "axis 0 0 90 XYX");
        row("bad axis order", t, lineOf(t, "XYX"), "expected the axis order (a rotation order such as XYZ), found 'XYX'");
        t = kAsf.left(kAsf.indexOf("  end\n", kAsf.indexOf(":hierarchy")));
        row("truncated hierarchy", t, lineCount(t), "unexpected end of file: expected 'end' closing the :hierarchy");
        t = kAsf.left(kAsf.indexOf(":hierarchy"));
        row("no hierarchy", t, lineCount(t), "no :hierarchy section");
        t = replaced(kAsf, "# a test skeleton", "hello");
        row("not an asf", t, 1, "expected a section keyword");
        t = replaced(kAsf, "length 2\n", "length 0\n");
        row("bone length 0", t, lineOf(t, "     length 0"), "bone 'arm' has length 0: a bone needs a length > 0");
        t = replaced(kAsf, "direction 0 1 0", "direction 0 0 0");
        row("direction 0 0 0", t, lineOf(t, "direction 0 0 0"),
            "bone 'hand' has direction (0, 0, 0): a bone needs a direction of length > 0");
        t = replaced(kAsf, "direction 1 0 0", "direction 1e308 0 0");
        row("direction 1e308", t, lineOf(t, "1e308"), "'1e308' is beyond +-100000 file units (3 numbers after direction)");
        t = replaced(kAsf, "length 3\n", "length 1e308\n");
        row("bone length 1e308", t, lineOf(t, "1e308"), "'1e308' is beyond +-100000 file units (the bone length)");
        t = replaced(kAsf, "length 3\n", "length inf\n");
        row("bone length inf", t, lineOf(t, "length inf"), "expected the bone length, found 'inf'");
        t = replaced(kAsf, "position 0 0 0", "position 0 -1e308 0");
        row("root position 1e308", t, lineOf(t, "position"), "'-1e308' is beyond +-100000 file units (3 numbers after position)");
        t = replaced(kAsf, "orientation 0 0 0", "orientation 0 0 1e6");
        row("root orientation 1e6", t, lineOf(t, "orientation"), "'1e6' is beyond +-100000 degrees (3 numbers after orientation)");
        t = replaced(kAsf, "axis 0 0 90 XYZ", "axis 0 1e308 90 XYZ");
        row("axis 1e308", t, lineOf(t, "1e308"), "'1e308' is beyond +-100000 degrees (3 angles and an order after axis)");
        t = replaced(kAsf, "length 0.45", "length 1e-300");
        row("length unit 1e-300", t, lineOf(t, "1e-300"),
            "the length unit (file units per inch) must be 0.0001 to 10000, found '1e-300'");
        t = replaced(kAsf, "length 0.45", "length 0");
        row("length unit 0", t, lineOf(t, "length 0"), "must be 0.0001 to 10000, found '0'");
    }

    void garbledSkeletonIsRefusedWithFileAndLine()
    {
        QFETCH(QByteArray, text);
        QFETCH(int, line);
        QFETCH(QString, what);
        QString err;
        QVERIFY(!readAsfText(text, "bad.asf", &err));
        QVERIFY2(err.startsWith(QStringLiteral("bad.asf:%1: ").arg(line)), qPrintable(err));
        QVERIFY2(err.contains(what), qPrintable(err));
    }

    void garbledMotionIsRefusedWithFileAndLine_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("what");
        auto row = [](const char* name, const QByteArray& text, int line, const QString& what) {
            QTest::newRow(name) << text << line << what;
        };
        QByteArray t = replaced(kAmc, "arm 90", "arm 90 1");
        row("too many values", t, lineOf(t, "arm 90 1"), "bone 'arm' has 2 value(s), expected 1 (its dof in test.asf)");
        t = replaced(kAmc, "root 1 2 3 0 0 0", "root 1 2 3 0 0");
        row("too few values", t, lineOf(t, "root 1"), "bone 'root' has 5 value(s), expected 6");
        t = replaced(kAmc, "hand 10 20 30", "hand 10 x 30");
        row("non-numeric value", t, lineOf(t, "hand 10 x"), "expected a number, found 'x' (value 2 of bone 'hand')");
        t = replaced(kAmc, "arm 90", "amr 90");
        row("unknown bone", t, lineOf(t, "amr"), "unknown bone 'amr' (not in test.asf)");
        t = replaced(kAmc, "hand 0 0 0\n", "");
        row("missing bone", t, exactLine(t, "2"), "frame 1 (line 4) has no line for bone 'hand'");
        t = replaced(kAmc, "arm 0\n", "arm 0\narm 1\n");
        row("bone twice", t, lineOf(t, "arm 1"), "second line for bone 'arm' in frame 2");
        t = replaced(kAmc, "arm 0\n", "arm 0\nleg 1\n");
        row("bone without dof", t, lineOf(t, "leg 1"), "bone 'leg' has no dof in the ASF");
        t = replaced(kAmc, "\n2\n", "\n3\n");
        row("frame skipped", t, exactLine(t, "3"), "expected frame number 2, found 3");
        t = replaced(kAmc, ":DEGREES\n", ":DEGREES\narm 5\n");
        row("values before a frame", t, lineOf(t, "arm 5"), "expected a frame number, found 'arm'");
        t = kAmc.left(kAmc.indexOf("hand 10"));
        row("truncated", t, lineCount(t), "frame 2 (line 8) has no line for bone 'hand'");
        t = replaced(kAmc, "arm 90", "arm 1e308");
        row("angle 1e308", t, lineOf(t, "arm 1e308"), "'1e308' is beyond +-100000 degrees (value 1 of bone 'arm')");
        t = replaced(kAmc, "root 1 2 3 0 0 0", "root 1 2e5 3 0 0 0");
        row("root position 2e5", t, lineOf(t, "root 1"), "'2e5' is beyond +-100000 file units (value 2 of bone 'root')");
        t = replaced(kAmc, "hand 10 20 30", "hand 10 nan 30");
        row("nan value", t, lineOf(t, "hand 10"), "expected a number, found 'nan' (value 2 of bone 'hand')");
    }

    void garbledMotionIsRefusedWithFileAndLine()
    {
        QFETCH(QByteArray, text);
        QFETCH(int, line);
        QFETCH(QString, what);
        QString err;
        const AsfSkeleton s = *readAsfText(kAsf, "test.asf", &err);
        QVERIFY(!readAmcText(text, "bad.amc", s, &err));
        QVERIFY2(err.startsWith(QStringLiteral("bad.amc:%1: ").arg(line)), qPrintable(err));
        QVERIFY2(err.contains(what), qPrintable(err));
    }

    // Names and tokens from the file are quoted at most 80 characters long.
    void hugeNamesGiveShortMessages()
    {
        const QByteArray name(2'000'000, 'n');
        QString err;
        QVERIFY(!readAsfText(replaced(replaced(kAsf, "name leg", "name " + name), "name arm", "name " + name), "big.asf", &err));
        QVERIFY2(err.startsWith(QStringLiteral("big.asf:%1: second bone named 'nnnn").arg(lineOf(kAsf, "end", 2))),
                 qPrintable(err.left(300)));
        QVERIFY2(err.size() < 200, qPrintable(QString::number(err.size())));
        const AsfSkeleton s = *readAsfText(kAsf, "test.asf", &err);
        QVERIFY(!readAmcText(replaced(kAmc, "arm 90", name + " 90"), "big.amc", s, &err));
        QVERIFY2(err.startsWith(QStringLiteral("big.amc:%1: unknown bone 'nnnn").arg(lineOf(kAmc, "90"))), qPrintable(err.left(300)));
        QVERIFY2(err.size() < 200, qPrintable(QString::number(err.size())));
        QByteArray cr = replaced(kAmc, "hand 10 20 30", "hand 10 20 1e9");
        cr.replace('\n', '\r');
        QVERIFY(!readAmcText(cr, "cr.amc", s, &err));
        QCOMPARE(err, QStringLiteral("cr.amc:%1: '1e9' is beyond +-100000 degrees (value 3 of bone 'hand')").arg(lineOf(kAmc, "hand 10")));
    }

    // Every prefix of both files: an error naming the file and a line, or a
    // consistent result; never a crash.
    void truncatedFilesNeverCrash()
    {
        QString err;
        const QRegularExpression located("^cut\\.(asf|amc):\\d+: ");
        for (qsizetype n = 0; n < kAsf.size(); ++n) {
            err.clear();
            if (!readAsfText(kAsf.left(n), "cut.asf", &err))
                QVERIFY2(located.match(err).hasMatch(), qPrintable(err));
        }
        const AsfSkeleton s = *readAsfText(kAsf, "test.asf", &err);
        for (qsizetype n = 0; n < kAmc.size(); ++n) {
            err.clear();
            const std::optional<MotionClip> clip = readAmcText(kAmc.left(n), "cut.amc", s, &err);
            if (clip)
                QCOMPARE(clip->checkConsistency(), QString());
            else
                QVERIFY2(located.match(err).hasMatch(), qPrintable(err));
        }
    }

    // 124.asf: bone lengths in metres, the rest pose standing upright.
    void realSkeletonIsPlausible()
    {
        REQUIRE_MOCAP_DATA(dir);
        QString err;
        const std::optional<AsfSkeleton> s = readAsfFile(dir + "/124.asf", &err);
        QVERIFY2(s, qPrintable(err));
        QCOMPARE(s->bones.size(), std::size_t(30));
        QVERIFY(std::abs(s->metresPerUnit() - 0.05644) < 1e-5);   // SOURCES.md: 1 unit = 1/0.45 inch = 0.05644 m
        const double u = s->metresPerUnit();
        auto metres = [&](const char* bone) { return s->bones[std::size_t(s->boneIndex(bone))].length * u; };
        for (const char* b : {"lfemur", "rfemur", "ltibia", "rtibia"}) {
            QVERIFY2(metres(b) > 0.3 && metres(b) < 0.55, b);
            qInfo("124.asf %s: %.3f m", b, metres(b));
        }
        for (const char* b : {"lhumerus", "rhumerus"})
            QVERIFY2(metres(b) > 0.2 && metres(b) < 0.4, b);
        for (const char* b : {"lradius", "rradius"})
            QVERIFY2(metres(b) > 0.15 && metres(b) < 0.35, b);

        const MotionClip clip = clipFromAsf(*s);
        QCOMPARE(clip.skeletonJointCount(), 31);   // root + 30 bones
        QCOMPARE(clip.channelCount, 62);
        const std::vector<Transform> rest = clip.restPose();
        auto y = [&](const char* joint) { return rest[std::size_t(clip.jointIndex(joint))].position.y(); };
        QVERIFY(y("head") > y("lowerback"));
        QVERIFY(y("lfemur") > y("ltibia") && y("ltibia") > y("lfoot"));
        QVERIFY(y("root") > y("lfoot") && y("root") > y("rfoot"));
        QVERIFY(y("head_end") > y("head"));
        // A joint's rest position is the sum of the bone vectors above it.
        const Vec3 wrist = (s->bones[std::size_t(s->boneIndex("lowerback"))].vector()
                            + s->bones[std::size_t(s->boneIndex("upperback"))].vector()
                            + s->bones[std::size_t(s->boneIndex("thorax"))].vector()
                            + s->bones[std::size_t(s->boneIndex("lclavicle"))].vector()
                            + s->bones[std::size_t(s->boneIndex("lhumerus"))].vector()
                            + s->bones[std::size_t(s->boneIndex("lradius"))].vector())
                         * u;
        QVERIFY(rest[std::size_t(clip.jointIndex("lwrist"))].position.isApprox(wrist, 1e-12));
    }

    // 124_08 (baseball bunt): frame count, frame time, FK sanity on every frame,
    // and signs that the Acclaim FK is right: the feet stay planted and the hands
    // stay near each other on the bat.
    void realMotionIsPlausible()
    {
        REQUIRE_MOCAP_DATA(dir);
        QString err;
        const std::optional<MotionClip> clip = readAsfAmcFiles(dir + "/124.asf", dir + "/124_08.amc", &err);
        QVERIFY2(clip, qPrintable(err));
        QCOMPARE(clip->frameCount(), 786);   // SOURCES.md
        QCOMPARE(clip->frameTime, 1.0 / 120.0);
        QVERIFY(clip->notes.join("\n").contains("CMU captures at 120 fps"));
        QCOMPARE(clip->sourceFile, dir + "/124_08.amc");

        const int lwrist = clip->jointIndex("lwrist"), rwrist = clip->jointIndex("rwrist");
        const int ltoes = clip->jointIndex("ltoes"), rtoes = clip->jointIndex("rtoes");
        const int root = clip->jointIndex("root"), head = clip->jointIndex("head");
        std::vector<Transform> w;
        double worst = 0.0, lowMin = 1e9, lowMax = -1e9;
        int handsClose = 0;
        for (int f = 0; f < clip->frameCount(); ++f) {
            clip->worldTransforms(clip->frame(f), w);
            for (std::size_t j = 1; j < clip->joints.size(); ++j) {
                const Joint& joint = clip->joints[j];
                worst = std::max(worst, (w[std::size_t(joint.parent)].apply(joint.offset * clip->metresPerUnit) - w[j].position).norm());
            }
            const double low = std::min(w[std::size_t(ltoes)].position.y(), w[std::size_t(rtoes)].position.y());
            lowMin = std::min(lowMin, low);
            lowMax = std::max(lowMax, low);
            handsClose += (w[std::size_t(lwrist)].position - w[std::size_t(rwrist)].position).norm() < 0.35 ? 1 : 0;
            QVERIFY(w[std::size_t(head)].position.y() > w[std::size_t(root)].position.y());
            QVERIFY(w[std::size_t(root)].position.y() > low + 0.5);
        }
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
        qInfo("124_08: lowest toe height %.3f..%.3f m; wrists within 0.35 m on %d of %d frames", lowMin, lowMax,
              handsClose, clip->frameCount());
        QVERIFY(lowMin > -0.05 && lowMax < 0.10);   // on the floor
        QVERIFY(lowMax - lowMin < 0.05);            // planted: varies by under 5 cm over the take
        QVERIFY(handsClose > clip->frameCount() * 4 / 10);
    }

    // The ASF rotations (C * M * C^-1, extrinsic) written as plain BVH Euler angles
    // read back to the same joint positions on every frame.
    void convertsToBvh()
    {
        REQUIRE_MOCAP_DATA(dir);
        QString err;
        const MotionClip clip = *readAsfAmcFiles(dir + "/124.asf", dir + "/124_08.amc", &err);
        const std::optional<QByteArray> text = bvhText(clip, &err);
        QVERIFY2(text, qPrintable(err));
        QVERIFY(text->contains("ROOT root\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition "
                               "Zrotation Yrotation Xrotation\n"));
        QVERIFY(text->contains("\n\tJOINT lhipjoint\n\t{\n\t\tOFFSET 0 0 0\n\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"));
        const std::optional<MotionClip> back = readBvhText(*text, "124_08.bvh", &err, {clip.metresPerUnit});
        QVERIFY2(back, qPrintable(err));
        QCOMPARE(back->frameCount(), 786);
        QCOMPARE(back->joints.size(), clip.joints.size());
        std::vector<Transform> a, b;
        double worst = 0.0;
        for (int f = 0; f < clip.frameCount(); ++f) {
            clip.worldTransforms(clip.frame(f), a);
            back->worldTransforms(back->frame(f), b);
            for (std::size_t j = 0; j < a.size(); ++j)
                worst = std::max(worst, (a[j].position - b[j].position).norm());
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
    }
};

QTEST_GUILESS_MAIN(TestAsfAmc)
#include "tst_asf_amc.moc"
