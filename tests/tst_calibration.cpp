// body/tracker_calibration.h and `kinegraph-cli calibrate`: the quaternion mean, a
// synthetic stance with known tracker offsets, heading and swivels recovered (exact,
// then with noise), the validity and spread refusals, and end to end: a take
// written from the synthetic stance through the CLI, and a CMU take from
// `kinegraph-cli convert` whose body's offsets and calibration swivels the
// calibration must reproduce.
#include "support/cli_process.h"
#include "support/mocap_data.h"

#include "body/anthropometry.h"
#include "body/body_file.h"
#include "body/euler.h"
#include "body/swivel.h"
#include "body/tracker_calibration.h"
#include "body/two_bone_ik.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "graph/params.h"
#include "nodes/builtin_library.h"
#include "take/take.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace kg;
using namespace kg::body;

namespace {

using test::CliResult;
using test::oneLineError;
using test::runCli;

constexpr double kDeg = std::numbers::pi / 180.0;

Quat rotY(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitY())); }
Quat rotX(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitX())); }
Quat rotZ(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitZ())); }
double angleDeg(const Quat& a, const Quat& b) { return a.angularDistance(b) / kDeg; }

// A performer in a chudan-like stance: trunk segments upright facing their headings,
// the trackers strapped on with known rotation offsets, elbows and knees placed by
// the two-bone IK at known swivels.
struct Stance {
    BodyDimensions base;                       // what calibration starts from
    BodyDimensions truth;                      // base with the true offsets and swivels
    double shoulderHeading = 30.0, waistHeading = -15.0;
    std::array<double, kLimbCount> swivel{25.0, 35.0, 10.0, -6.0};
    std::array<Transform, kCalibrationTrackerCount> tracker_ws;   // by CalibrationTracker
    double floorY = 0.02;
};

Vec3 ikMid(const Transform& seg, Limb limb, const Vec3& root, const Vec3& end, const BodyDimensions& b, double phiDeg)
{
    const SwivelReference ref = swivelReference(limb);
    Vec3 mid;
    bool reached = false;
    TwoBoneIkJob job;
    job.root_ws = root;
    job.target_ws = end;
    job.upperLength = b.upperLength(limb);
    job.lowerLength = b.lowerLength(limb);
    job.primary_ws = seg.rotation * ref.primary_ls;
    job.fallback_ws = seg.rotation * ref.fallback_ls;
    job.sign = ref.sign;
    job.swivel = phiDeg * kDeg;
    job.mid_ws = &mid;
    job.reached = &reached;
    if (!job.Run() || !reached)
        qFatal("ikMid: unreachable stance");
    return mid;
}

// shoulderTilt / waistTilt: the trackers' true rotation relative to their upright
// segment (tracker = segment * tilt); `baseError` is what the base body's offset
// rotation gets wrong on top of the truth (a roll about the segment's forward axis
// keeps the heading the base gives).
Stance makeStance(const Quat& shoulderTilt, const Quat& waistTilt, const Quat& baseError = Quat::Identity())
{
    Stance s;
    QString why;
    s.base = fromHeight(1.75, {}, &why);
    s.base.stanceOffset = {Vec3(0.03, 0.0, 0.10), Vec3(-0.02, 0.0, -0.12)};
    s.truth = s.base;
    s.truth.shoulderTrackerToChest.rotation = shoulderTilt.conjugate();
    s.truth.waistTrackerToWaist.rotation = waistTilt.conjugate();
    s.base.shoulderTrackerToChest.rotation = s.truth.shoulderTrackerToChest.rotation * baseError;
    s.base.waistTrackerToWaist.rotation = s.truth.waistTrackerToWaist.rotation * baseError;
    const Transform chest{Vec3(0.3, 1.38, -0.2), rotY(s.shoulderHeading)};
    const Transform waist{Vec3(0.32, s.floorY + s.base.ankleHeight + 0.78, -0.22), rotY(s.waistHeading)};
    const Transform tool{chest.apply(Vec3(0.0, -0.50, 0.12)), rotY(s.shoulderHeading) * rotX(50.0)};
    auto at = [&](CalibrationTracker t) -> Transform& { return s.tracker_ws[size_t(t)]; };
    at(CalibrationTracker::Shoulder) = chest * s.truth.shoulderTrackerToChest.inverse();
    at(CalibrationTracker::Waist) = waist * s.truth.waistTrackerToWaist.inverse();
    at(CalibrationTracker::Tool) = tool;
    const CalibrationTracker mids[] = {CalibrationTracker::LeftElbow, CalibrationTracker::RightElbow,
                                       CalibrationTracker::LeftKnee, CalibrationTracker::RightKnee};
    for (int l = 0; l < kLimbCount; ++l) {
        const Limb limb = Limb(l);
        const int side = int(sideOf(limb));
        const Transform& seg = isArm(limb) ? chest : waist;
        const Vec3 root = seg.apply(s.base.limbRoot_ls(limb));
        const Vec3 end = isArm(limb) ? tool.apply(Vec3(0, s.base.grip[size_t(side)], 0))
                                     : Vec3(root.x(), s.floorY + s.base.ankleHeight, root.z())
                                           + rotY(s.waistHeading) * s.base.stanceOffset[size_t(side)];
        at(mids[l]) = Transform{ikMid(seg, limb, root, end, s.base, s.swivel[size_t(l)]), rotX(double(l) * 20.0)};
        s.truth.calibrationSwivel[size_t(l)] = s.swivel[size_t(l)];
    }
    return s;
}

// `n` samples of `pose`, with Gaussian noise (sigma per axis, metres and degrees),
// every other quaternion negated (the same rotation).
std::vector<TrackerSample> samplesOf(const Transform& pose, int n, double sigmaM, double sigmaDeg, std::mt19937& rng)
{
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<TrackerSample> out;
    for (int i = 0; i < n; ++i) {
        const Vec3 dp(g(rng), g(rng), g(rng));
        const Vec3 dr(g(rng), g(rng), g(rng));
        Quat q = pose.rotation * Quat(Eigen::AngleAxisd(dr.norm() * sigmaDeg * kDeg, dr.normalized()));
        if (i % 2)
            q.coeffs() = -q.coeffs();
        out.push_back(take::validSample(Transform{pose.position + dp * sigmaM, q}, i / 120.0));
    }
    return out;
}

CalibrationInput inputOf(const Stance& s, int n, double sigmaM, double sigmaDeg, unsigned seed = 7)
{
    std::mt19937 rng(seed);
    CalibrationInput in;
    in.base = s.base;
    in.floorY = s.floorY;
    for (int i = 0; i < kCalibrationTrackerCount; ++i) {
        const auto samples = samplesOf(s.tracker_ws[size_t(i)], n, sigmaM, sigmaDeg, rng);
        in.trackers[size_t(i)] = meanTrackerPose(samples);
    }
    return in;
}

QString swordGraph() { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph"); }

// A take of the stance for `seconds` at 120 Hz: every tracker, with `validEvery`
// (1: all valid; 3: every third frame valid) applied to the shoulder.
take::Take stanceTake(const Stance& s, double seconds, double sigmaM, double sigmaDeg, int shoulderValidEvery = 1)
{
    take::Take t;
    t.rate = 120.0;
    t.source = QStringLiteral("tst_calibration stance");
    std::mt19937 rng(11);
    const int n = int(std::lround(seconds * t.rate));
    for (int i = 0; i < kCalibrationTrackerCount; ++i)
        t.addTracker(QLatin1String(calibrationTrackerName(CalibrationTracker(i))));
    for (int f = 0; f < n; ++f)
        t.addFrame(f / t.rate);
    for (int i = 0; i < kCalibrationTrackerCount; ++i) {
        const auto samples = samplesOf(s.tracker_ws[size_t(i)], n, sigmaM, sigmaDeg, rng);
        for (int f = 0; f < n; ++f) {
            TrackerSample x = samples[size_t(f)];
            x.timestamp = t.times[size_t(f)];
            if (i == 0 && f % shoulderValidEvery != 0)
                x = TrackerSample{};
            t.samples[size_t(i)][size_t(f)] = x;
        }
    }
    return t;
}

// "heading: shoulder 30.00 deg, waist -15.00 deg ..." -> the two numbers.
bool headings(const QString& out, double* shoulder, double* waist)
{
    const QRegularExpression re(QStringLiteral("heading: shoulder (-?[0-9.]+) deg, waist (-?[0-9.]+) deg"));
    const QRegularExpressionMatch m = re.match(out);
    if (!m.hasMatch())
        return false;
    *shoulder = m.captured(1).toDouble();
    *waist = m.captured(2).toDouble();
    return true;
}

} // namespace

class TestCalibration : public QObject {
    Q_OBJECT

private slots:
    void meanRotationEigenvector()
    {
        QVERIFY(meanRotation({}).isApprox(Quat::Identity()));
        const Quat q0 = rotY(40) * rotX(-25) * rotZ(10);
        // Symmetric about q0, signs mixed: the mean is q0 exactly.
        std::vector<Quat> qs;
        for (const Vec3& axis : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ())})
            for (double a : {-20.0, 20.0}) {
                Quat q = q0 * Quat(Eigen::AngleAxisd(a * kDeg, axis));
                if (a < 0)
                    q.coeffs() = -q.coeffs();
                qs.push_back(q);
            }
        QVERIFY2(angleDeg(meanRotation(qs), q0) < 1e-9, qPrintable(QString::number(angleDeg(meanRotation(qs), q0))));
        QVERIFY(meanRotation(qs).w() >= 0);
        // Two rotations 90 deg apart: the mean is halfway between them.
        const std::vector<Quat> two{rotY(0), rotY(90)};
        QVERIFY(angleDeg(meanRotation(two), rotY(45)) < 1e-9);
        // Far apart in the 4-vector sense (q and -q): still the same rotation.
        const std::vector<Quat> flipped{rotY(170), Quat(-rotY(-170).coeffs())};
        QVERIFY(angleDeg(meanRotation(flipped), rotY(180)) < 1e-9);
    }

    void meanTrackerPoseUsesValidSamples()
    {
        std::vector<TrackerSample> s;
        s.push_back(take::validSample(Transform{Vec3(0.01, 1, 0), rotY(10)}, 0));
        s.push_back(take::validSample(Transform{Vec3(-0.01, 1, 0), rotY(10)}, 0));
        s.push_back(TrackerSample{Transform{Vec3(5, 5, 5), rotY(90)}, 0, 0.0f, false});           // invalid
        s.push_back(take::validSample(Transform{Vec3(std::nan(""), 1, 0), rotY(90)}, 0));         // not finite
        const TrackerMean m = meanTrackerPose(s);
        QCOMPARE(m.total, 4);
        QCOMPARE(m.valid, 2);
        QVERIFY((m.pose.position - Vec3(0, 1, 0)).norm() < 1e-12);
        QVERIFY(angleDeg(m.pose.rotation, rotY(10)) < 1e-9);
        QVERIFY(std::abs(m.positionRmsM - 0.01) < 1e-12);
        QVERIFY(std::abs(m.positionMaxM - 0.01) < 1e-12);
        QVERIFY(m.rotationRmsDeg < 1e-6);
        QCOMPARE(meanTrackerPose({}).valid, 0);
    }

    // Exact poses: heading, offsets and swivels come back exactly.
    void recoversAKnownStance_data()
    {
        QTest::addColumn<int>("mount");
        // Tilts of the YXZ form Rx * Rz keep the tracker's heading the segment's.
        QTest::newRow("tilted trackers") << 0;
        // Trackers strapped on facing backwards and sloped; the base body knows the
        // mount to within a 7 deg roll, which the calibration removes.
        QTest::newRow("mounted backwards") << 1;
        QTest::newRow("upright") << 2;
    }
    void recoversAKnownStance()
    {
        QFETCH(int, mount);
        const Quat shoulderTilt = mount == 0 ? Quat(rotX(14) * rotZ(-6)) : mount == 1 ? Quat(rotY(180) * rotX(25)) : Quat::Identity();
        const Quat waistTilt = mount == 0 ? Quat(rotX(-9) * rotZ(4)) : mount == 1 ? Quat(rotY(170) * rotX(-10)) : Quat::Identity();
        const Quat baseError = mount == 1 ? rotZ(7) : Quat::Identity();
        const Stance s = makeStance(shoulderTilt, waistTilt, baseError);
        CalibrationResult r;
        QString why;
        QVERIFY2(calibrate(inputOf(s, 10, 0, 0), {}, &r, &why), qPrintable(why));
        QVERIFY(std::abs(r.shoulderHeadingDeg - s.shoulderHeading) < 1e-6);
        QVERIFY(std::abs(r.waistHeadingDeg - s.waistHeading) < 1e-6);
        QVERIFY(angleDeg(r.body.shoulderTrackerToChest.rotation, s.truth.shoulderTrackerToChest.rotation) < 1e-6);
        QVERIFY(angleDeg(r.body.waistTrackerToWaist.rotation, s.truth.waistTrackerToWaist.rotation) < 1e-6);
        QCOMPARE(r.body.shoulderTrackerToChest.position, s.base.shoulderTrackerToChest.position);
        QCOMPARE(r.body.waistTrackerToWaist.position, s.base.waistTrackerToWaist.position);
        QVERIFY(std::abs(r.shoulderTiltDeg - angleDeg(s.base.shoulderTrackerToChest.rotation,
                                                      s.truth.shoulderTrackerToChest.rotation)) < 1e-6);
        QVERIFY(angleDeg(r.chest_ws.rotation, rotY(s.shoulderHeading)) < 1e-6);
        for (int l = 0; l < kLimbCount; ++l) {
            QVERIFY(r.swivelMeasured[size_t(l)]);
            QVERIFY2(std::abs(r.body.calibrationSwivel[size_t(l)] - s.swivel[size_t(l)]) < 1e-6,
                     qPrintable(QStringLiteral("%1: %2 vs %3").arg(limbName(Limb(l))).arg(r.body.calibrationSwivel[size_t(l)]).arg(s.swivel[size_t(l)])));
        }
        // The rest of the base body is kept.
        BodyDimensions expect = s.truth;
        expect.shoulderTrackerToChest = r.body.shoulderTrackerToChest;
        expect.waistTrackerToWaist = r.body.waistTrackerToWaist;
        expect.calibrationSwivel = r.body.calibrationSwivel;
        QCOMPARE(r.body.toJson(), expect.toJson());
    }

    // Tracker noise of a real rig (2 mm, 0.5 deg per axis; 240 samples, 2 s at 120 Hz):
    // headings and offsets within 0.2 deg, swivels within 1 deg.
    void noise()
    {
        const Stance s = makeStance(rotX(14) * rotZ(-6), rotX(-9) * rotZ(4));
        CalibrationResult r;
        QString why;
        const CalibrationInput in = inputOf(s, 240, 0.002, 0.5);
        QVERIFY2(calibrate(in, {}, &r, &why), qPrintable(why));
        QVERIFY(in.trackers[0].positionRmsM > 0.002 && in.trackers[0].positionRmsM < 0.005);
        QVERIFY(std::abs(r.shoulderHeadingDeg - s.shoulderHeading) < 0.2);
        QVERIFY(std::abs(r.waistHeadingDeg - s.waistHeading) < 0.2);
        QVERIFY(angleDeg(r.body.shoulderTrackerToChest.rotation, s.truth.shoulderTrackerToChest.rotation) < 0.2);
        QVERIFY(angleDeg(r.body.waistTrackerToWaist.rotation, s.truth.waistTrackerToWaist.rotation) < 0.2);
        for (int l = 0; l < kLimbCount; ++l)
            QVERIFY2(std::abs(r.body.calibrationSwivel[size_t(l)] - s.swivel[size_t(l)]) < 1.0,
                     qPrintable(QString::number(r.body.calibrationSwivel[size_t(l)] - s.swivel[size_t(l)])));
    }

    // Without an elbow or knee tracker the base body's swivel is kept (and said so).
    void missingJointTrackersKeepTheBase()
    {
        const Stance s = makeStance(Quat::Identity(), Quat::Identity());
        CalibrationInput in = inputOf(s, 10, 0, 0);
        in.trackers[size_t(CalibrationTracker::LeftElbow)] = TrackerMean{};
        in.trackers[size_t(CalibrationTracker::RightKnee)] = meanTrackerPose(std::vector<TrackerSample>(10));   // all invalid
        CalibrationResult r;
        QString why;
        QVERIFY2(calibrate(in, {}, &r, &why), qPrintable(why));
        QVERIFY(!r.swivelMeasured[size_t(Limb::LeftArm)]);
        QVERIFY(!r.swivelMeasured[size_t(Limb::RightLeg)]);
        QVERIFY(r.swivelMeasured[size_t(Limb::RightArm)]);
        QCOMPARE(r.body.calibrationSwivel[size_t(Limb::LeftArm)], s.base.calibrationSwivel[size_t(Limb::LeftArm)]);
        QCOMPARE(r.body.calibrationSwivel[size_t(Limb::RightLeg)], s.base.calibrationSwivel[size_t(Limb::RightLeg)]);
        QVERIFY(std::abs(r.body.calibrationSwivel[size_t(Limb::RightArm)] - s.swivel[1]) < 1e-6);
    }

    void refusals()
    {
        const Stance s = makeStance(rotX(10), Quat::Identity());
        std::mt19937 rng(3);
        CalibrationResult r;
        QString why;
        auto refused = [&](const CalibrationInput& in, const CalibrationLimits& limits = {}) {
            why.clear();
            return !calibrate(in, limits, &r, &why);
        };
        // Fewer than half valid, on a required and on an optional tracker.
        CalibrationInput in = inputOf(s, 120, 0, 0);
        std::vector<TrackerSample> shoulder = samplesOf(s.tracker_ws[0], 120, 0, 0, rng);
        for (size_t i = 0; i < shoulder.size(); ++i)
            shoulder[i].valid = i % 5 < 2;   // 48 of 120
        in.trackers[0] = meanTrackerPose(shoulder);
        QVERIFY(refused(in));
        QVERIFY2(why.startsWith("shoulder: 48 of 120 samples valid, at least 50% are needed"), qPrintable(why));
        in = inputOf(s, 120, 0, 0);
        std::vector<TrackerSample> elbow = samplesOf(s.tracker_ws[size_t(CalibrationTracker::LeftElbow)], 120, 0, 0, rng);
        for (size_t i = 0; i < elbow.size(); ++i)
            elbow[i].valid = i < 30;
        in.trackers[size_t(CalibrationTracker::LeftElbow)] = meanTrackerPose(elbow);
        QVERIFY(refused(in));
        QVERIFY2(why.startsWith("left_elbow: 30 of 120 samples valid"), qPrintable(why));
        // Exactly half is enough.
        for (size_t i = 0; i < elbow.size(); ++i)
            elbow[i].valid = i < 60;
        in.trackers[size_t(CalibrationTracker::LeftElbow)] = meanTrackerPose(elbow);
        QVERIFY2(!refused(in), qPrintable(why));
        // A required tracker absent.
        in = inputOf(s, 120, 0, 0);
        in.trackers[size_t(CalibrationTracker::Tool)] = TrackerMean{};
        QVERIFY(refused(in));
        QVERIFY2(why.startsWith("tool: no samples"), qPrintable(why));

        // The stance moved: a tool wavering 3 cm per axis (5.2 cm RMS), a shoulder
        // turning 10 deg per axis; the bound is on the RMS spread.
        in = inputOf(s, 120, 0, 0);
        in.trackers[size_t(CalibrationTracker::Tool)] = meanTrackerPose(samplesOf(s.tracker_ws[2], 120, 0.03, 0, rng));
        QVERIFY(refused(in));
        QVERIFY2(why.contains(QRegularExpression("^tool: the stance moved: position spread 5\\.[0-9] cm RMS \\(limit 3 cm")),
                 qPrintable(why));
        CalibrationLimits loose;
        loose.maxPositionRmsM = 0.06;
        QVERIFY2(!refused(in, loose), qPrintable(why));
        in = inputOf(s, 120, 0, 0);
        in.trackers[0] = meanTrackerPose(samplesOf(s.tracker_ws[0], 120, 0, 10.0, rng));
        QVERIFY(refused(in));
        QVERIFY2(why.startsWith("shoulder: the stance moved: rotation spread"), qPrintable(why));
        QVERIFY(in.trackers[0].rotationRmsDeg > 5.0);
        // Spread within the limits passes (1.5 cm per axis: 2.6 cm RMS).
        in = inputOf(s, 120, 0.015, 2.0);
        QVERIFY2(!refused(in), qPrintable(why));
        // A base body outside the bounds.
        in = inputOf(s, 10, 0, 0);
        in.base.thigh[1] = 0.0;
        QVERIFY(refused(in));
        QVERIFY2(why.startsWith("the base body: $.thigh[1]"), qPrintable(why));
    }

    // The CLI on a take of the synthetic stance, played by the sword example graph:
    // the body and the fixed-heading graph it writes.
    void cliOnASyntheticStance()
    {
        QTemporaryDir tmp;
        const Stance s = makeStance(rotX(14) * rotZ(-6), rotX(-9) * rotZ(4));
        QString why;
        QVERIFY2(take::saveTake(tmp.filePath("stance.csv"), stanceTake(s, 3.0, 0.002, 0.3), &why), qPrintable(why));
        QVERIFY2(saveBodyFile(tmp.filePath("base.json"), s.base, &why), qPrintable(why));
        const QString out = tmp.filePath("cal.json"), graphOut = tmp.filePath("out/cal.kgraph");
        QVERIFY(QDir(tmp.path()).mkpath("out"));
        const CliResult r = runCli({"calibrate", swordGraph(), "--set", "take.file=" + tmp.filePath("stance.csv"),
                                    "--set", "performer.file=" + tmp.filePath("base.json"), "--set",
                                    QStringLiteral("feet.floor_y=%1").arg(s.floorY), "--body", tmp.filePath("base.json"),
                                    "--start", "0.5", "--seconds", "2", "--rate", "120", "--out", out, "--graph-out", graphOut});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("source: take (source.take), 240 frames at 120 Hz from 0.500 s"), qPrintable(r.out));
        QVERIFY(r.out.contains("left_elbow   240/240"));
        QVERIFY(r.out.contains("measured: right_knee tracker"));
        double hs = 0, hw = 0;
        QVERIFY(headings(r.out, &hs, &hw));
        QVERIFY(std::abs(hs - s.shoulderHeading) < 0.1 && std::abs(hw - s.waistHeading) < 0.1);
        BodyDimensions cal;
        QVERIFY2(loadBodyFile(out, &cal, &why), qPrintable(why));
        QVERIFY(angleDeg(cal.shoulderTrackerToChest.rotation, s.truth.shoulderTrackerToChest.rotation) < 0.1);
        QVERIFY(angleDeg(cal.waistTrackerToWaist.rotation, s.truth.waistTrackerToWaist.rotation) < 0.1);
        for (int l = 0; l < kLimbCount; ++l)
            QVERIFY2(std::abs(cal.calibrationSwivel[size_t(l)] - s.swivel[size_t(l)]) < 0.5,
                     qPrintable(QString::number(cal.calibrationSwivel[size_t(l)])));

        // The graph: the yaw state machines fixed on their segment's heading, the
        // performer reading the calibrated body; it loads and runs.
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        const GraphLoadResult load = loadGraph(graphOut, doc);
        QVERIFY2(load.ok, qPrintable(load.errorText()));
        const NodeId upper = doc.findNode("upper_state"), lower = doc.findNode("lower_state");
        QCOMPARE(doc.paramValue(upper, "mode").toString(), QString("fixed"));
        QCOMPARE(doc.paramValue(lower, "mode").toString(), QString("fixed"));
        QVERIFY(std::abs(doc.paramValue(upper, "reference").toDouble() - hs) < 0.01);
        QVERIFY(std::abs(doc.paramValue(lower, "reference").toDouble() - hw) < 0.01);
        const QString performerFile = doc.paramValue(doc.findNode("performer"), "file").toString();
        QCOMPARE(QFileInfo(resolveFilePath(performerFile, QFileInfo(graphOut).absolutePath())).canonicalFilePath(),
                 QFileInfo(out).canonicalFilePath());
        QVERIFY(QFileInfo(performerFile).isRelative());
        const CliResult run = runCli({"run", graphOut, "--frames", "240", "--rate", "120", "--probe", "upper_state.yaw",
                                      "--quiet"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    }

    // foot-pivot: each foot sensor circled about its ankle in a take gives the ankle
    // in its frame; the printed sensor_offset is the left foot's convention (the
    // right's x mirrored, the two averaged); a foot turned about one axis is refused.
    void footPivotCli()
    {
        QTemporaryDir tmp;
        const Vec3 offsetLeft(0.012, -0.045, -0.095);
        auto pivotTake = [&](double sideDeg) {
            take::Take t;
            t.rate = 120.0;
            t.addTracker("left_ankle");
            t.addTracker("right_ankle");
            for (int i = 0; i < 600; ++i) {
                const double time = i / 120.0;
                t.addFrame(time);
                for (int s = 0; s < 2; ++s) {
                    const Vec3 pivot(s == 0 ? 0.1 : -0.1, 0.08, 0.0);
                    const Vec3 offset = s == 0 ? offsetLeft : Vec3(-offsetLeft.x(), offsetLeft.y(), offsetLeft.z());
                    const Quat q = (Quat(Eigen::AngleAxisd((s ? 20.0 : -20.0) * M_PI / 180, Vec3::UnitY()))
                                    * rotX(25.0 + 30.0 * std::sin(2.0 * time)) * rotZ(sideDeg * std::cos(2.0 * time)))
                                       .normalized();
                    t.samples[size_t(s)].back() = take::validSample(Transform{pivot - q * offset, q}, time);
                }
            }
            return t;
        };
        QString why;
        QVERIFY2(take::saveTake(tmp.filePath("pivot.csv"), pivotTake(20.0), &why), qPrintable(why));
        QVERIFY2(take::saveTake(tmp.filePath("hinge.csv"), pivotTake(0.0), &why), qPrintable(why));
        const CliResult r = runCli({"foot-pivot", swordGraph(), "--set", "take.file=" + tmp.filePath("pivot.csv"),
                                    "--seconds", "4"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("left_ankle: ankle 0.0120,-0.0450,-0.0950 m in the sensor's frame"), qPrintable(r.out));
        QVERIFY2(r.out.contains("right_ankle: ankle -0.0120,-0.0450,-0.0950 m"), qPrintable(r.out));
        QVERIFY2(r.out.contains("sensor_offset: 0.0120,-0.0450,-0.0950"), qPrintable(r.out));
        QVERIFY(r.out.contains("the feet differ by 0.00 cm"));
        const CliResult hinge = runCli({"foot-pivot", swordGraph(), "--set", "take.file=" + tmp.filePath("hinge.csv"),
                                        "--seconds", "4"});
        QVERIFY(hinge.exitCode != 0);
        QVERIFY2((hinge.err + hinge.out).contains("one axis"), qPrintable(hinge.err + hinge.out));
        QVERIFY(!hinge.err.trimmed().contains('\n'));
    }

    void cliRefusals()
    {
        QTemporaryDir tmp;
        const Stance s = makeStance(rotX(10), Quat::Identity());
        QString why;
        QVERIFY(take::saveTake(tmp.filePath("stance.csv"), stanceTake(s, 2.0, 0.001, 0.1), &why));
        QVERIFY(take::saveTake(tmp.filePath("sparse.csv"), stanceTake(s, 2.0, 0.001, 0.1, 3), &why));
        QVERIFY(saveBodyFile(tmp.filePath("base.json"), s.base, &why));
        const QString out = tmp.filePath("cal.json");
        auto calib = [&](const QString& takeFile, const QStringList& more) {
            QStringList a{"calibrate", swordGraph(), "--set", "take.file=" + takeFile, "--set",
                          "performer.file=" + tmp.filePath("base.json"), "--out", out};
            return runCli(a + more);
        };
        const QString stance = tmp.filePath("stance.csv");
        QVERIFY(oneLineError(calib(stance, {}), "give the base body: --height M or --body BASE.json", 2));
        QVERIFY(oneLineError(calib(stance, {"--height", "1.7", "--body", tmp.filePath("base.json")}), "one of them", 2));
        QVERIFY(oneLineError(calib(stance, {"--height", "17"}), "--height 17: 17 m is outside", 2));
        QVERIFY(oneLineError(calib(stance, {"--height", "1.7", "--seconds", "0"}), "--seconds 0", 2));
        QVERIFY(oneLineError(calib(stance, {"--height", "1.7", "--source", "performer"}),
                             "--source NODE 'performer': a body.performer is not a tracker source", 1));
        // A third of the shoulder's samples valid.
        QVERIFY(oneLineError(calib(tmp.filePath("sparse.csv"), {"--height", "1.7", "--seconds", "1", "--rate", "120"}),
                             "take: shoulder: 40 of 120 samples valid, at least 50% are needed", 1));
        // Without --rate the capture runs at the graph's rate (the file has none: 60 Hz).
        QVERIFY(oneLineError(calib(tmp.filePath("sparse.csv"), {"--height", "1.7", "--seconds", "1"}),
                             "take: shoulder: 20 of 60 samples valid", 1));
        QVERIFY(oneLineError(calib(stance, {"--height", "1.7", "--rate", "0"}),
                             "calibrate: --rate: '0' is not a graph rate: expected a number of Hz in (0, 10000]", 2));
        // A window past the take's end.
        QVERIFY(oneLineError(calib(stance, {"--height", "1.7", "--start", "1.5", "--seconds", "1"}),
                             "take finished at 2.", 1));
        QVERIFY(!QFile::exists(out));
        // No tracker source in the graph.
        const CliResult none = runCli({"calibrate", QStringLiteral(KG_SOURCE_DIR "/examples/graphs/muladd-chain.kgraph"),
                                       "--height", "1.7", "--out", out});
        QVERIFY(oneLineError(none, "the graph has no tracker source (source.take, source.tracker)", 1));
    }

    // End to end on CMU mocap: convert 02_07 (swordplay) with its calibration frame in
    // the stillest half second of the take (its last: every tracker within 0.6 cm and
    // 1.1 deg RMS), then calibrate on that take with the convert body as the base.
    // Convert's trackers are segment * default offset^-1, so the calibration gives back
    // the default offsets up to the trunk's tilt in the window (the upright stance
    // assumption: 5.8 deg chest, 5.5 deg pelvis here), which must match the take's own
    // segments at the calibration frame with their yaw taken out. The calibration
    // swivels: the legs' within kLegTolDeg of convert's (both see the same hip, knee and
    // planted ankle); the arms' within kArmTolDeg of convert's, which measures them
    // on the tilted chest from the true shoulders and wrists while calibrate measures
    // them as the pipeline will see the pose (upright chest, model shoulders, hands on
    // the grip points), and within kArmMatchDeg of that construction redone here from
    // the take at the calibration frame.
    void reproducesConvertOnMocap()
    {
        REQUIRE_MOCAP_DATA(dir);
        constexpr int kCalFrame = 1110;            // 02_07 frame (18.50 s at 60 Hz)
        constexpr double kStart = 18.25, kSeconds = 0.5;
        constexpr double kTiltTolDeg = 8.0;        // offsets vs the defaults
        constexpr double kTiltMatchDeg = 1.0;      // offsets vs the take's own tilt at kCalFrame
        constexpr double kLegTolDeg = 0.5, kArmTolDeg = 8.0, kArmMatchDeg = 1.5;
        QTemporaryDir tmp;
        const QString takeFile = tmp.filePath("02_07.csv"), bodyFile = tmp.filePath("02_07.json");
        const CliResult conv = runCli({"convert", dir + "/02_07_iclone.bvh", "--calibration-frame",
                                       QString::number(kCalFrame), "--take", takeFile, "--body", bodyFile});
        QVERIFY2(conv.exitCode == 0, qPrintable(conv.err));
        const QString out = tmp.filePath("cal.json");
        const CliResult r = runCli({"calibrate", swordGraph(), "--set", "take.file=" + takeFile, "--set",
                                    "performer.file=" + bodyFile, "--body", bodyFile, "--start", QString::number(kStart),
                                    "--seconds", QString::number(kSeconds), "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        BodyDimensions convert, cal;
        QString why;
        QVERIFY2(loadBodyFile(bodyFile, &convert, &why), qPrintable(why));
        QVERIFY2(loadBodyFile(out, &cal, &why), qPrintable(why));
        QCOMPARE(cal.shoulderTrackerToChest.position, convert.shoulderTrackerToChest.position);
        QCOMPARE(cal.waistTrackerToWaist.position, convert.waistTrackerToWaist.position);
        const double shoulderOff = angleDeg(cal.shoulderTrackerToChest.rotation, convert.shoulderTrackerToChest.rotation);
        const double waistOff = angleDeg(cal.waistTrackerToWaist.rotation, convert.waistTrackerToWaist.rotation);
        qInfo("offset rotation vs convert's: shoulder %.2f deg, waist %.2f deg", shoulderOff, waistOff);
        QVERIFY(shoulderOff < kTiltTolDeg && waistOff < kTiltTolDeg);
        // What the offsets absorbed is the trunk's tilt: the take's segments at the
        // calibration frame (tracker * default offset), their yaw taken out.
        take::Take t;
        QVERIFY2(take::loadTake(takeFile, &t, &why), qPrintable(why));
        auto at = [&](const char* tracker) { return t.samples[size_t(t.trackerIndex(tracker))][size_t(kCalFrame)].pose; };
        auto upright = [&](const char* tracker, const Transform& offset) {
            const Transform seg = at(tracker) * offset;
            return Transform{seg.position, rotY(eulerYXZFromQuat(seg.rotation).ry / kDeg)};
        };
        const Transform chestUp = upright("shoulder", convert.shoulderTrackerToChest);
        const Transform waistUp = upright("waist", convert.waistTrackerToWaist);
        const double shoulderMatch = angleDeg(cal.shoulderTrackerToChest.rotation, at("shoulder").rotation.conjugate() * chestUp.rotation);
        const double waistMatch = angleDeg(cal.waistTrackerToWaist.rotation, at("waist").rotation.conjugate() * waistUp.rotation);
        qInfo("offset rotation vs the take's untilted segments at frame %d: shoulder %.2f deg, waist %.2f deg", kCalFrame,
              shoulderMatch, waistMatch);
        QVERIFY(shoulderMatch < kTiltMatchDeg && waistMatch < kTiltMatchDeg);
        const char* elbows[] = {"left_elbow", "right_elbow"};
        for (int l = 0; l < kLimbCount; ++l) {
            const Limb limb = Limb(l);
            const double d = cal.calibrationSwivel[size_t(l)] - convert.calibrationSwivel[size_t(l)];
            qInfo("calibration swivel %s: calibrate %.2f, convert %.2f (%+.2f deg)", limbName(limb),
                  cal.calibrationSwivel[size_t(l)], convert.calibrationSwivel[size_t(l)], d);
            QVERIFY(std::abs(d) < (isArm(limb) ? kArmTolDeg : kLegTolDeg));
            if (!isArm(limb))
                continue;
            const SwivelReference ref = swivelReference(limb);
            const Transform tool = at("tool");
            const double phi = swivelAngle(chestUp.apply(convert.limbRoot_ls(limb)), at(elbows[l]).position,
                                           tool.apply(Vec3(0, convert.grip[size_t(sideOf(limb))], 0)),
                                           chestUp.rotation * ref.primary_ls, chestUp.rotation * ref.fallback_ls, ref.sign)
                               / kDeg;
            qInfo("  the pipeline's construction at frame %d: %.2f deg", kCalFrame, phi);
            QVERIFY(std::abs(cal.calibrationSwivel[size_t(l)] - phi) < kArmMatchDeg);
        }
        // The rest of the body is convert's.
        BodyDimensions expect = convert;
        expect.shoulderTrackerToChest = cal.shoulderTrackerToChest;
        expect.waistTrackerToWaist = cal.waistTrackerToWaist;
        expect.calibrationSwivel = cal.calibrationSwivel;
        QCOMPARE(cal.toJson(), expect.toJson());

        // The take's first two seconds are swordplay, not a stance: refused.
        const CliResult moving = runCli({"calibrate", swordGraph(), "--set", "take.file=" + takeFile, "--set",
                                         "performer.file=" + bodyFile, "--body", bodyFile, "--seconds", "2", "--out",
                                         tmp.filePath("moving.json")});
        QVERIFY(oneLineError(moving, "the stance moved", 1));
        QVERIFY(!QFile::exists(tmp.filePath("moving.json")));
    }
};

QTEST_GUILESS_MAIN(TestCalibration)
#include "tst_calibration.moc"
