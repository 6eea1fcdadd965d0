// Virtual capture (capture/): the segment frames, trackers -> segments ->
// truth consistency, two-handed counts and dimensions on the CMU takes; the oracle
// through the real pipeline graph (examples/graphs/sword-paper.kgraph) reproduces elbows
// and knees on every take; the metrics on cases with a known error; Pose clips
// written as BVH read back exactly.
#include "support/mocap_data.h"
#include "support/node_harness.h"
#include "runs/eval_run.h"
#include "runs/run_error.h"

#include "body/swivel.h"
#include "mocap/amc_reader.h"
#include "mocap/bvh_reader.h"
#include "mocap/bvh_writer.h"
#include "mocap/data_dir.h"
#include "capture/eval_metrics.h"
#include "capture/pose_clip.h"
#include "capture/virtual_capture.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"

#include "app/cli_common.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace kg;
using body::Joint;
using body::Limb;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;


struct Loaded {
    mocap::MotionClip clip;
    mocap::RigBinding binding;
};

std::optional<Loaded> load(const QString& dir, const QString& file)
{
    QString err;
    std::optional<mocap::MotionClip> clip = file.endsWith(".amc")
        ? mocap::readAsfAmcFiles(dir + "/124.asf", dir + "/" + file, &err)
        : mocap::readBvhFile(dir + "/" + file, &err);
    if (!clip) {
        qWarning("%s", qPrintable(err));
        return std::nullopt;
    }
    std::optional<mocap::RigBinding> b = mocap::detectRig(*clip, &err);
    if (!b) {
        qWarning("%s", qPrintable(err));
        return std::nullopt;
    }
    return Loaded{std::move(*clip), std::move(*b)};
}

std::optional<capture::VirtualCapture> captureOf(const Loaded& in, const capture::VirtualOptions& o = {})
{
    capture::VirtualCapture c;
    QString err;
    if (!capture::makeVirtualCapture(in.clip, in.binding, o, &c, &err)) {
        qWarning("%s", qPrintable(err));
        return std::nullopt;
    }
    return c;
}

const Transform& joint(const Pose& p, Joint j) { return p.joints[size_t(body::idx(j))]; }
const TrackerSample& tracker(const capture::VirtualCapture& c, const char* name, int frame)
{
    return c.take.samples[size_t(c.take.trackerIndex(name))][size_t(frame)];
}

bool near(const Vec3& a, const Vec3& b, double tol) { return (a - b).norm() <= tol; }
bool nearRot(const Quat& a, const Quat& b, double tol) { return a.angularDistance(b) <= tol; }

QString sword() { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph"); }

} // namespace

class TestVirtualCapture : public QObject {
    Q_OBJECT

    NodeRegistry registry_;

    runs::EvalRun evaluate(const capture::VirtualCapture& c, runs::Baseline b, runs::Effectors e,
                          const QStringList& sets = {})
    {
        runs::EvalSetup s;
        s.graphPath = sword();
        s.baseline = b;
        s.effectors = e;
        s.allFrames = true;
        s.sets = sets;
        try {
            return runs::runEvaluation(c, s, registry_);
        } catch (const runs::RunError& err) {
            qWarning("%s", qPrintable(err.message));
            return {};
        }
    }

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    // The waist, chest and tool frames follow the documented rules, and are
    // orthonormal and right-handed.
    void segmentFramesFollowTheRules()
    {
        REQUIRE_MOCAP_DATA(dir);
        for (const char* file : {"02_07_iclone.bvh", "124_08.amc"}) {
            const auto in = load(dir, file);
            QVERIFY(in);
            capture::VirtualOptions o;
            o.lastFrame = 299;
            const auto c = captureOf(*in, o);
            QVERIFY(c);
            QCOMPARE(c->frameCount(), 300);
            for (int f = 0; f < c->frameCount(); f += 7) {
                const mocap::BodyPose b = mocap::bodyPose(in->clip, in->binding, f);
                const Pose& t = c->truth[size_t(f)];
                using BJ = mocap::BodyJoint;
                struct Seg {
                    Joint joint;
                    BJ left, right;
                    Vec3 up0;
                };
                const Vec3 waistUp = b.position(BJ::SpineLow) - b.position(BJ::Pelvis);
                const Vec3 shoulderMid = 0.5 * (b.position(BJ::LeftShoulder) + b.position(BJ::RightShoulder));
                for (const Seg& s : {Seg{Joint::Waist, BJ::LeftHip, BJ::RightHip,
                                         waistUp.norm() < 0.05 ? Vec3(b.position(BJ::Chest) - b.position(BJ::Pelvis)) : waistUp},
                                     Seg{Joint::Chest, BJ::LeftShoulder, BJ::RightShoulder,
                                         b.position(BJ::Head) - shoulderMid}}) {
                    const Transform& seg = joint(t, s.joint);
                    const Eigen::Matrix3d m = seg.rotation.toRotationMatrix();
                    QVERIFY((m.transpose() * m - Eigen::Matrix3d::Identity()).norm() < 1e-12);
                    QVERIFY(std::abs(m.determinant() - 1.0) < 1e-12);
                    const Vec3 lr = b.position(s.left) - b.position(s.right);
                    QVERIFY(near(seg.position, 0.5 * (b.position(s.left) + b.position(s.right)), 1e-12));
                    QVERIFY(near(m.col(0), lr.normalized(), 1e-12));
                    QVERIFY(near(m.col(2), lr.cross(s.up0).normalized(), 1e-12));
                    QVERIFY(m.col(1).dot(s.up0) > 0);
                }
                const Transform& tool = joint(t, Joint::Tool);
                const Eigen::Matrix3d m = tool.rotation.toRotationMatrix();
                const Vec3 lw = b.position(BJ::LeftWrist), rw = b.position(BJ::RightWrist);
                QVERIFY(near(m.col(1), (rw - lw).normalized(), 1e-12));
                QVERIFY(near(tool.position, lw - c->dims.grip[0] * m.col(1), 1e-12));
                const Vec3 chestZ = joint(t, Joint::Chest).rotation * Vec3::UnitZ();
                QVERIFY(m.col(2).dot(chestZ) > 0);
                QVERIFY(std::abs(m.col(0).dot(chestZ)) < 1e-12);   // z is chest forward projected orthogonal to y
            }
        }
    }

    // The trackers, through the offsets the segment node applies, give the truth's
    // segments; the joint trackers are the truth's joints.
    void trackersSegmentsAndTruthAgree()
    {
        REQUIRE_MOCAP_DATA(dir);
        const auto in = load(dir, "124_08.amc");
        QVERIFY(in);
        const auto c = captureOf(*in);
        QVERIFY(c);
        QCOMPARE(c->take.trackers, capture::virtualTrackerNames());
        QCOMPARE(c->take.trackers.size(), qsizetype(15));
        QCOMPARE(c->take.rate, 120.0);
        for (int f = 0; f < c->frameCount(); f += 5) {
            const Pose& t = c->truth[size_t(f)];
            QCOMPARE(t.jointCount, body::kJointCount);
            const Transform chest = tracker(*c, "shoulder", f).pose * c->dims.shoulderTrackerToChest;
            const Transform waist = tracker(*c, "waist", f).pose * c->dims.waistTrackerToWaist;
            QVERIFY(near(chest.position, joint(t, Joint::Chest).position, 1e-12));
            QVERIFY(nearRot(chest.rotation, joint(t, Joint::Chest).rotation, 1e-12));
            QVERIFY(near(waist.position, joint(t, Joint::Waist).position, 1e-12));
            QVERIFY(nearRot(waist.rotation, joint(t, Joint::Waist).rotation, 1e-12));
            QVERIFY(near(tracker(*c, "tool", f).pose.position, joint(t, Joint::Tool).position, 0));
            QVERIFY(near(joint(t, Joint::ToolTip).position,
                         joint(t, Joint::Tool).apply(Vec3(0, c->dims.toolLength, 0)), 1e-12));
            for (Joint j : {Joint::LeftElbow, Joint::RightElbow, Joint::LeftWrist, Joint::RightWrist, Joint::LeftKnee,
                            Joint::RightKnee, Joint::LeftAnkle, Joint::RightAnkle, Joint::LeftShoulder,
                            Joint::RightShoulder, Joint::LeftHip, Joint::RightHip}) {
                const TrackerSample& s = tracker(*c, body::jointName(j), f);
                QVERIFY(s.valid);
                QCOMPARE(s.timestamp, f * in->clip.frameTime);
                QVERIFY(near(s.pose.position, joint(t, j).position, 0));
            }
            // Bone rotations put each child at its parent's bone length along -y.
            for (int l = 0; l < body::kLimbCount; ++l) {
                const body::LimbJoints lj = body::limbJoints(Limb(l));
                const Vec3 upper = joint(t, lj.mid).position - joint(t, lj.root).position;
                QVERIFY(near(joint(t, lj.root).rotation * Vec3(0, -upper.norm(), 0), upper, 1e-12));
            }
        }
        // The CSV round trip is exact.
        take::Take back;
        QString err;
        QVERIFY2(take::parseTake(take::takeToCsv(c->take), "virtual.csv", &back, &err), qPrintable(err));
        QCOMPARE(back.frameCount(), c->frameCount());
        QCOMPARE(back.samples[2][100].pose.rotation.coeffs(), c->take.samples[2][100].pose.rotation.coeffs());
    }

    // --shoe-sensor: two more trackers on the shoes (ankle + F * mount, F the foot
    // frame with +z toward the toe and +y up), mirrored on the right; the joint
    // trackers (the truth) as without it; and eval feeds the shoe trackers to the
    // foot lock, which recovers the true ankle from them with the mount as its
    // sensor_offset (none) or the forward lever alone (floor).
    void shoeSensorsSitOnTheShoes()
    {
        REQUIRE_MOCAP_DATA(dir);
        const auto in = load(dir, "02_07_iclone.bvh");
        QVERIFY(in);
        capture::VirtualOptions o;
        const Vec3 mount(0.01, 0.04, 0.10);
        o.shoeSensor = mount;
        const auto plain = captureOf(*in);
        const auto shoe = captureOf(*in, o);
        QVERIFY(plain && shoe);
        for (int f = 0; f < shoe->frameCount(); f += 7) {
            for (int s = 0; s < 2; ++s) {
                const Joint aj = s == 0 ? Joint::LeftAnkle : Joint::RightAnkle;
                const TrackerSample& t = tracker(*shoe, s == 0 ? "left_shoe" : "right_shoe", f);
                const Vec3 ankle = joint(shoe->truth[size_t(f)], aj).position;
                const Vec3 m = s == 0 ? mount : Vec3(-mount.x(), mount.y(), mount.z());
                QVERIFY(near(t.pose.position, ankle + t.pose.rotation * m, 1e-12));
                QVERIFY(std::abs((t.pose.rotation * Vec3::UnitX()).y()) < 1e-9);   // no roll: x horizontal
                QVERIFY((t.pose.rotation * Vec3::UnitY()).y() > 0.3);               // up is up
                QVERIFY(std::abs((t.pose.rotation.norm()) - 1.0) < 1e-12);
            }
            QCOMPARE(tracker(*shoe, "left_ankle", f).pose.position, tracker(*plain, "left_ankle", f).pose.position);
            QCOMPARE(tracker(*shoe, "left_knee", f).pose.position, tracker(*plain, "left_knee", f).pose.position);
            QCOMPARE(tracker(*shoe, "waist", f).pose.position, tracker(*plain, "waist", f).pose.position);
        }
        // The sensor is ahead of the ankle, toward the toes, by about the mount's z.
        QCOMPARE(shoe->take.trackers.size(), plain->take.trackers.size() + 2);
        const Vec3 toeward = tracker(*shoe, "left_shoe", 0).pose.position - joint(shoe->truth[0], Joint::LeftAnkle).position;
        QVERIFY(toeward.norm() > 0.09 && toeward.norm() < 0.12);

        runs::EvalSetup e;
        e.graphPath = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-foot-sensors.kgraph");
        e.effectors = runs::Effectors::Pipeline;
        e.allFrames = true;
        auto ankleError = [&](const QStringList& sets) {
            e.sets = sets;
            const runs::EvalRun run = runs::runEvaluation(*shoe, e, registry_);
            double worst = 0.0;
            for (size_t f = 0; f < run.poses.size(); ++f)
                for (Joint j : {Joint::LeftAnkle, Joint::RightAnkle})
                    worst = std::max(worst, (joint(run.poses[f], j).position - joint(shoe->truth[f], j).position).norm());
            return worst;
        };
        try {
            QVERIFY(ankleError({}) > 0.09);   // the mount ignored: off by the lever
            QVERIFY(ankleError({"feet.sensor_offset=-0.01,-0.04,-0.10"}) < 1e-9);
            const double floor = ankleError({"feet.sensor_calibration=floor", "feet.sensor_offset=-0.01,0,-0.10"});
            QVERIFY2(floor < 0.03, qPrintable(QString::number(floor)));
            // The measurement keeps the joints: the oracle (the true swivel, measured by
            // eval about the IKs' axes) with the true effectors puts the knees on the
            // truth, although the graph's left_ankle / right_ankle are the shoes.
            runs::EvalSetup o = e;
            o.effectors = runs::Effectors::Mocap;
            o.baseline = runs::Baseline::Oracle;
            o.sets = {};
            const runs::EvalRun run = runs::runEvaluation(*shoe, o, registry_);
            double knee = 0.0;
            for (size_t f = 0; f < run.poses.size(); ++f)
                for (Joint j : {Joint::LeftKnee, Joint::RightKnee})
                    knee = std::max(knee, (joint(run.poses[f], j).position - joint(shoe->truth[f], j).position).norm());
            QVERIFY2(knee < 1e-6, qPrintable(QString::number(knee)));
        } catch (const runs::RunError& err) {
            QFAIL(qPrintable(err.message));
        }
    }

    void twoHandedCounts()
    {
        REQUIRE_MOCAP_DATA(dir);
        struct Case {
            const char* file;
            int frames, twoHanded;
        };
        for (const Case& k : {Case{"02_07_iclone.bvh", 1126, 1116}, Case{"124_08.amc", 786, 386}}) {
            const auto in = load(dir, k.file);
            QVERIFY(in);
            const auto c = captureOf(*in);
            QVERIFY(c);
            QCOMPARE(c->frameCount(), k.frames);
            QCOMPARE(c->twoHandedCount, k.twoHanded);
            int counted = 0;
            for (int f = 0; f < c->frameCount(); ++f) {
                const double d = (tracker(*c, "left_wrist", f).pose.position - tracker(*c, "right_wrist", f).pose.position).norm();
                QCOMPARE(bool(c->twoHanded[size_t(f)]), d < 0.25);
                counted += d < 0.25;
            }
            QCOMPARE(counted, k.twoHanded);
            // A tighter threshold holds fewer frames.
            capture::VirtualOptions tight;
            tight.twoHandedThreshold = 0.15;
            QVERIFY(captureOf(*in, tight)->twoHandedCount < k.twoHanded);
        }
    }

    void dimensionsArePlausible()
    {
        REQUIRE_MOCAP_DATA(dir);
        for (const char* file : {"02_07_iclone.bvh", "124_08.amc"}) {
            const auto in = load(dir, file);
            QVERIFY(in);
            const auto c = captureOf(*in);
            QVERIFY(c);
            const body::BodyDimensions& d = c->dims;
            for (int s = 0; s < 2; ++s) {
                QVERIFY(d.upperArm[size_t(s)] > 0.2 && d.upperArm[size_t(s)] < 0.4);
                QVERIFY(d.forearm[size_t(s)] > 0.15 && d.forearm[size_t(s)] < 0.35);
                QVERIFY(d.thigh[size_t(s)] > 0.35 && d.thigh[size_t(s)] < 0.55);
                QVERIFY(d.shank[size_t(s)] > 0.35 && d.shank[size_t(s)] < 0.55);
            }
            QVERIFY(d.leftShoulder_cs.x() > 0.12 && d.leftShoulder_cs.x() < 0.25);
            QCOMPARE(d.leftShoulder_cs.y(), 0.0);
            QVERIFY(d.leftHip_ps.x() > 0.05 && d.leftHip_ps.x() < 0.15);
            QVERIFY(d.chest_ps.y() > 0.3 && d.chest_ps.y() < 0.65);
            QVERIFY(d.head_cs.y() > 0.05 && d.head_cs.y() < 0.35);
            QCOMPARE(d.grip[0], 0.05);
            QVERIFY(d.grip[1] - d.grip[0] > 0.1 && d.grip[1] - d.grip[0] < 0.25);
            QCOMPARE(d.toolLength, body::BodyDimensions{}.toolLength);
            QVERIFY(d.ankleHeight > 0.04 && d.ankleHeight < 0.16);
            // Every frame's link lengths stay within 1 mm of the medians (rigid rigs).
            for (int f = 0; f < c->frameCount(); f += 11) {
                const Pose& t = c->truth[size_t(f)];
                QVERIFY(std::abs((joint(t, Joint::LeftElbow).position - joint(t, Joint::LeftShoulder).position).norm()
                                 - d.upperArm[0]) < 1e-3);
                QVERIFY(std::abs((joint(t, Joint::RightAnkle).position - joint(t, Joint::RightKnee).position).norm()
                                 - d.shank[1]) < 1e-3);
            }
        }
    }

    void footLockPlantsTheTrueAnklesAtTheCalibrationFrame()
    {
        // The measured stance, through the real body.foot_lock node fed with the
        // take's waist tracker: the planted ankles are the mocap's at calibration.
        REQUIRE_MOCAP_DATA(dir);
        for (const char* file : {"124_08.amc", "02_07_iclone.bvh"}) {
            const auto in = load(dir, file);
            QVERIFY(in);
            const auto c = captureOf(*in);
            QVERIFY(c);
            test::Harness h(registry_, "body.foot_lock");
            const int f = c->calibrationFrame;
            const Transform waist = c->take.samples[1][size_t(f)].pose * c->dims.waistTrackerToWaist;
            h.in<Transform>(0) = waist;
            h.in<body::BodyDimensions>(1) = c->dims;
            h.run(0, c->take.rate);
            QVERIFY2(near(h.out<Vec3>(0), joint(c->truth[size_t(f)], Joint::LeftAnkle).position, 1e-9), file);
            QVERIFY2(near(h.out<Vec3>(1), joint(c->truth[size_t(f)], Joint::RightAnkle).position, 1e-9), file);
            // The stance is staggered on these takes (not below the hips).
            QVERIFY2(c->dims.stanceOffset[0].norm() + c->dims.stanceOffset[1].norm() > 0.05, file);
        }
    }

    void calibrationSwivelIsTheTruthsAtTheCalibrationFrame()
    {
        REQUIRE_MOCAP_DATA(dir);
        const auto in = load(dir, "124_08.amc");
        QVERIFY(in);
        const auto c = captureOf(*in);
        QVERIFY(c);
        QCOMPARE(c->calibrationFrame, 0);   // the bunt starts with both hands on the bat
        QVERIFY(c->twoHanded[0]);
        for (int l = 0; l < body::kLimbCount; ++l)
            QCOMPARE(c->dims.calibrationSwivel[size_t(l)], body::swivelAngle(c->truth[0], Limb(l)) * kDeg);
        // Chosen frame, inside a frame range: take frame = clip frame - first.
        capture::VirtualOptions o;
        o.firstFrame = 100;
        o.lastFrame = 400;
        o.calibrationFrame = 250;
        const auto r = captureOf(*in, o);
        QVERIFY(r);
        QCOMPARE(r->firstFrame, 100);
        QCOMPARE(r->calibrationFrame, 150);
        for (int l = 0; l < body::kLimbCount; ++l)
            QCOMPARE(r->dims.calibrationSwivel[size_t(l)], body::swivelAngle(r->truth[150], Limb(l)) * kDeg);
        QVERIFY(near(joint(r->truth[150], Joint::LeftElbow).position, joint(c->truth[250], Joint::LeftElbow).position, 0));
        // Refusals name the problem.
        capture::VirtualCapture bad;
        QString err;
        o.calibrationFrame = 50;
        QVERIFY(!capture::makeVirtualCapture(in->clip, in->binding, o, &bad, &err));
        QVERIFY2(err.contains("calibration frame 50"), qPrintable(err));
        o = {};
        o.lastFrame = 5000;
        QVERIFY(!capture::makeVirtualCapture(in->clip, in->binding, o, &bad, &err));
        QVERIFY2(err.contains("124_08.amc") && err.contains("0..785"), qPrintable(err));
    }

    // With the true UA (body.swivel_measure on the elbow/knee trackers) and the true
    // roots and effectors, the real pipeline graph puts every elbow and knee on the
    // mocap's, on every take in the data folder.
    void oracleReproducesElbowsAndKnees_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* f : {"02_06_iclone.bvh", "02_07_iclone.bvh", "02_08_iclone.bvh", "06_10_iclone.bvh",
                              "07_02_iclone.bvh", "13_32.bvh", "13_42.bvh", "124_08.amc"})
            QTest::newRow(f) << f;
    }

    void oracleReproducesElbowsAndKnees()
    {
        REQUIRE_MOCAP_DATA(dir);
        QFETCH(QString, file);
        const auto in = load(dir, file);
        QVERIFY(in);
        const auto c = captureOf(*in);
        QVERIFY(c);
        const runs::EvalRun run = evaluate(*c, runs::Baseline::Oracle, runs::Effectors::Mocap);
        QCOMPARE(run.metrics.frames, c->frameCount());
        double worst = 0;
        for (int k = 0; k < capture::kEvalJointCount; ++k) {
            const capture::EvalJoint& ej = capture::evaluatedJoints()[size_t(k)];
            const capture::JointMetrics& m = run.metrics.joints[size_t(k)];
            QVERIFY2(m.maxCm < 0.1, qPrintable(QStringLiteral("%1: %2 cm").arg(body::jointName(ej.joint)).arg(m.maxCm)));
            if (ej.swivel)
                QVERIFY2(m.swivelDeg < 0.01, qPrintable(QStringLiteral("%1: %2 deg").arg(body::jointName(ej.joint)).arg(m.swivelDeg)));
            worst = std::max(worst, m.maxCm);
        }
        qInfo("%s: oracle max error %.2g mm over %d frames", qPrintable(file), worst * 10, run.metrics.frames);
    }

    // A known swivel offset (phi0 on the IK nodes, on top of the oracle) shows up as
    // that swivel error, and moves each elbow/knee by the chord 2 h sin(offset / 2),
    // h = its distance from the root-effector axis.
    void knownSwivelOffsetGivesTheExpectedError()
    {
        REQUIRE_MOCAP_DATA(dir);
        const auto in = load(dir, "124_08.amc");
        QVERIFY(in);
        const auto c = captureOf(*in);
        QVERIFY(c);
        const double offset[4] = {10.0, -20.0, 5.0, 30.0};
        const runs::EvalRun run = evaluate(*c, runs::Baseline::Oracle, runs::Effectors::Mocap,
                                          {"ik_left_arm.phi0=10", "ik_right_arm.phi0=-20", "ik_left_leg.phi0=5",
                                           "ik_right_leg.phi0=30"});
        QCOMPARE(run.metrics.frames, c->frameCount());
        for (int k = 0; k < capture::kEvalJointCount; ++k) {
            const capture::EvalJoint& ej = capture::evaluatedJoints()[size_t(k)];
            const capture::JointMetrics& m = run.metrics.joints[size_t(k)];
            if (!ej.swivel) {
                QVERIFY(m.maxCm < 1e-6);   // effectors stay on the truth
                continue;
            }
            const double delta = offset[int(ej.limb)];
            QVERIFY2(std::abs(m.swivelDeg - std::abs(delta)) < 1e-6, qPrintable(QString::number(m.swivelDeg)));
            const body::LimbJoints lj = body::limbJoints(ej.limb);
            double sum = 0, mx = 0;
            for (const Pose& t : c->truth) {
                const Vec3 r = joint(t, lj.root).position, e = joint(t, lj.end).position, mid = joint(t, lj.mid).position;
                const Vec3 a = (e - r).normalized();
                const double h = ((mid - r) - (mid - r).dot(a) * a).norm();
                const double chord = 2 * h * std::sin(std::abs(delta) / kDeg / 2) * 100;
                sum += chord;
                mx = std::max(mx, chord);
            }
            QVERIFY2(std::abs(m.meanCm - sum / double(c->frameCount())) < 1e-4,
                     qPrintable(QStringLiteral("%1 vs %2").arg(m.meanCm).arg(sum / double(c->frameCount()))));
            QVERIFY(std::abs(m.maxCm - mx) < 1e-4);
        }
    }

    // body.pole_swivel (the heuristic baseline): on the sword take its knee rule
    // (METHOD.md §8) beats holding the calibration swivel, without adding jitter.
    void heuristicKneesBeatTheConstantOnTheSwordTake()
    {
        REQUIRE_MOCAP_DATA(dir);
        const auto in = load(dir, "02_07_iclone.bvh");
        QVERIFY(in);
        capture::VirtualOptions o;
        o.lastFrame = 599;
        const auto c = captureOf(*in, o);
        QVERIFY(c);
        const runs::EvalRun constant = evaluate(*c, runs::Baseline::Constant, runs::Effectors::Mocap);
        const runs::EvalRun pole = evaluate(*c, runs::Baseline::Heuristic, runs::Effectors::Mocap);
        QCOMPARE(pole.metrics.frames, 600);
        for (int k : {4, 5}) {   // left_knee, right_knee
            const capture::JointMetrics& p = pole.metrics.joints[size_t(k)];
            QVERIFY2(p.meanCm < constant.metrics.joints[size_t(k)].meanCm,
                     qPrintable(QStringLiteral("%1 vs %2 cm").arg(p.meanCm).arg(constant.metrics.joints[size_t(k)].meanCm)));
            QVERIFY2(p.jitterMm < 1.0, qPrintable(QString::number(p.jitterMm)));
        }
        QVERIFY(pole.problems.isEmpty());
    }

    // The metrics themselves on constructed poses.
    void metricsOnConstructedCases()
    {
        std::vector<Pose> truth(50), shifted(50), zigzag(50);
        for (int i = 0; i < 50; ++i) {
            Pose p;
            p.jointCount = body::kJointCount;
            for (int j = 0; j < body::kJointCount; ++j)
                p.joints[size_t(j)].position = Vec3(0.01 * i, 1.0 + 0.1 * j, 0.002 * i);   // uniform motion
            truth[size_t(i)] = p;
            shifted[size_t(i)] = p;
            zigzag[size_t(i)] = p;
            for (int j = 0; j < body::kJointCount; ++j) {
                shifted[size_t(i)].joints[size_t(j)].position += Vec3(0.03, 0, 0.04);   // 5 cm
                zigzag[size_t(i)].joints[size_t(j)].position += Vec3(0, (i % 2 ? 1 : -1) * 0.001, 0);
            }
        }
        std::vector<bool> used(50, true);
        used[10] = false;
        const std::array<std::vector<double>, 4> noSwivel{};
        const capture::EvalMetrics s = capture::evaluatePoses(shifted, truth, noSwivel, used);
        QCOMPARE(s.frames, 49);
        for (const capture::JointMetrics& m : s.joints) {
            QVERIFY(std::abs(m.meanCm - 5.0) < 1e-9 && std::abs(m.p95Cm - 5.0) < 1e-9 && std::abs(m.maxCm - 5.0) < 1e-9);
            QVERIFY(std::abs(m.jitterMm) < 1e-9);
            QVERIFY(std::isnan(m.swivelDeg));
        }
        // +-1 mm alternating: second difference 4 mm per frame^2 on top of none.
        const capture::EvalMetrics z = capture::evaluatePoses(zigzag, truth, noSwivel, used);
        for (const capture::JointMetrics& m : z.joints) {
            QVERIFY(std::abs(m.jitterMm - 4.0) < 1e-9);
            QVERIFY(std::abs(m.maxCm - 0.1) < 1e-9);
        }
        // p95 by nearest rank: errors 1..20 mm -> the 19th.
        std::vector<Pose> ramp = truth;
        std::vector<bool> first20(50, false);
        for (int i = 0; i < 20; ++i) {
            ramp[size_t(i)].joints[size_t(body::idx(Joint::LeftElbow))].position.y() += 0.001 * (i + 1);
            first20[size_t(i)] = true;
        }
        const capture::EvalMetrics r = capture::evaluatePoses(ramp, truth, noSwivel, first20);
        QVERIFY(std::abs(r.joints[0].p95Cm - 1.9) < 1e-9);
        QVERIFY(std::abs(r.joints[0].meanCm - 1.05) < 1e-9);
        QVERIFY(std::abs(r.joints[0].maxCm - 2.0) < 1e-9);
    }

    // Poses made by body.pose (root_from = segment) written as BVH and read back:
    // every joint's world position within 1e-6 m.
    void poseClipRoundTripsThroughBvh()
    {
        REQUIRE_MOCAP_DATA(dir);
        const auto in = load(dir, "124_08.amc");
        QVERIFY(in);
        capture::VirtualOptions o;
        o.lastFrame = 239;
        const auto c = captureOf(*in, o);
        QVERIFY(c);
        const runs::EvalRun run = evaluate(*c, runs::Baseline::Constant, runs::Effectors::Pipeline);
        QCOMPARE(int(run.poses.size()), 240);
        QString err;
        const auto clip = capture::poseClip(run.poses, c->frameTime, c->dims, &err);
        QVERIFY2(clip, qPrintable(err));
        const auto text = mocap::bvhText(*clip, &err);
        QVERIFY2(text, qPrintable(err));
        mocap::BvhReadOptions ro;
        ro.metresPerUnit = 1.0;
        const auto back = mocap::readBvhText(*text, "poses.bvh", &err, ro);
        QVERIFY2(back, qPrintable(err));
        QCOMPARE(back->frameCount(), 240);
        QVERIFY(std::abs(back->frameTime - c->frameTime) < 1e-15);
        std::vector<Transform> world;
        double worst = 0;
        for (int f = 0; f < back->frameCount(); ++f) {
            back->worldTransforms(back->frame(f), world);
            for (int j = 0; j < body::kJointCount; ++j) {
                const int bj = back->jointIndex(QLatin1String(body::jointName(Joint(j))));
                QVERIFY(bj >= 0);
                worst = std::max(worst, (world[size_t(bj)].position - run.poses[size_t(f)].joints[size_t(j)].position).norm());
                QVERIFY(nearRot(world[size_t(bj)].rotation, run.poses[size_t(f)].joints[size_t(j)].rotation, 1e-9));
            }
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
        // Refusals.
        QVERIFY(!capture::poseClip({}, 0.01, c->dims, &err));
        std::vector<Pose> wrong(1);
        QVERIFY(!capture::poseClip(wrong, 0.01, c->dims, &err));
        QVERIFY2(err.contains("0 joints"), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestVirtualCapture)
#include "tst_virtual_capture.moc"
