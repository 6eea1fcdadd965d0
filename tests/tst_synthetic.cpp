// synthetic/: the synthetic performer's takes and their ground truth. Every
// motion: hands exactly on the grip points, link lengths kept, feet planted, the
// stored swivel is the pose's, trackers consistent with the truth; the sword
// states, squat and turn amplitudes; the golf swing's kinematics; file round trip;
// determinism and noise.
#include "synthetic/synthetic.h"

#include "body/euler.h"
#include "body/swivel.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace kg;
using namespace kg::body;
using namespace kg::synthetic;

namespace {

const Vec3& at(const Pose& p, Joint j) { return p.joints[size_t(idx(j))].position; }
const Quat& rot(const Pose& p, Joint j) { return p.joints[size_t(idx(j))].rotation; }

double yawDeg(const Quat& q) { return eulerYXZFromQuat(q).ry * 180.0 / M_PI; }

double angleBetween(const Quat& a, const Quat& b) { return a.angularDistance(b); }

bool has(const std::vector<QString>& labels, const QString& label)
{
    return std::find(labels.begin(), labels.end(), label) != labels.end();
}

SyntheticTake make(Motion m, int repetitions = 2, double noiseMm = 0.0, double noiseDeg = 0.0, unsigned seed = 1)
{
    SyntheticSpec spec = defaultSpec(m);
    spec.repetitions = repetitions;
    spec.noisePosition = noiseMm / 1000.0;
    spec.noiseRotation = noiseDeg;
    spec.seed = seed;
    SyntheticTake take;
    QString error;
    if (!generate(spec, &take, &error))
        qFatal("generate(%s) failed: %s", motionName(m), qPrintable(error));
    return take;
}

// Central-difference speed of the tool tip at frame f (truth).
double tipSpeed(const SyntheticTake& s, int f)
{
    return (at(s.truth[size_t(f + 1)], Joint::ToolTip) - at(s.truth[size_t(f - 1)], Joint::ToolTip)).norm() * s.take.rate
        / 2.0;
}

} // namespace

class TestSynthetic : public QObject {
    Q_OBJECT

private slots:
    void motionNamesRoundTrip()
    {
        QCOMPARE(motionNames().size(), 7);
        for (const QString& name : motionNames()) {
            Motion m;
            QVERIFY(motionFromName(name, &m));
            QCOMPARE(QString(motionName(m)), name);
        }
        Motion m;
        QVERIFY(!motionFromName("tango", &m));
    }

    void everyMotionHoldsItsGroundTruth_data()
    {
        QTest::addColumn<int>("motion");
        for (const QString& name : motionNames()) {
            Motion m;
            motionFromName(name, &m);
            QTest::newRow(qPrintable(name)) << int(m);
        }
    }

    // Hands on the grip points, links of constant length, feet planted, the stored
    // swivel reproduced by the pose, and trackers that are the truth's.
    void everyMotionHoldsItsGroundTruth()
    {
        QFETCH(int, motion);
        const SyntheticTake s = make(Motion(motion), motion == int(Motion::SwordSequence) ? 1 : 2);
        const BodyDimensions& d = s.dims;
        const int n = s.take.frameCount();
        QVERIFY(n > 100);
        QCOMPARE(int(s.truth.size()), n);
        QCOMPARE(int(s.phase.size()), n);
        QCOMPARE(int(s.motion.size()), n);
        QCOMPARE(int(s.upperState.size()), n);
        QCOMPARE(int(s.lowerState.size()), n);
        for (const auto& sw : s.swivelDeg)
            QCOMPARE(int(sw.size()), n);
        QCOMPARE(s.take.trackers, QStringList({"shoulder", "waist", "tool", "left_elbow", "right_elbow", "left_knee",
                                               "right_knee"}));
        const Pose& first = s.truth.front();
        QVERIFY((s.calibration[0].position - at(first, Joint::Chest)).norm() == 0.0);
        QVERIFY((s.calibration[1].position - at(first, Joint::Waist)).norm() == 0.0);
        QVERIFY((s.calibration[2].position - at(first, Joint::Tool)).norm() == 0.0);

        double worstGrip = 0, worstLink = 0, worstSwivel = 0, worstTracker = 0, worstBone = 0, worstReach = 0;
        for (int f = 0; f < n; ++f) {
            const Pose& p = s.truth[size_t(f)];
            QCOMPARE(p.jointCount, kJointCount);
            const Transform tool{at(p, Joint::Tool), rot(p, Joint::Tool)};
            const Transform chest{at(p, Joint::Chest), rot(p, Joint::Chest)};
            const Transform waist{at(p, Joint::Waist), rot(p, Joint::Waist)};
            // Hands on the grip points, tip at the tool's length.
            worstGrip = std::max(worstGrip, (at(p, Joint::LeftWrist) - tool.apply(Vec3(0, d.grip[0], 0))).norm());
            worstGrip = std::max(worstGrip, (at(p, Joint::RightWrist) - tool.apply(Vec3(0, d.grip[1], 0))).norm());
            worstGrip = std::max(worstGrip, (at(p, Joint::ToolTip) - tool.apply(Vec3(0, d.toolLength, 0))).norm());
            // Feet planted exactly where the stance says.
            QCOMPARE(at(p, Joint::LeftAnkle), s.stance.ankle_ws[0]);
            QCOMPARE(at(p, Joint::RightAnkle), s.stance.ankle_ws[1]);
            // Trunk: limb roots and head at their offsets.
            for (int l = 0; l < kLimbCount; ++l) {
                const Limb limb = Limb(l);
                const LimbJoints j = limbJoints(limb);
                const Transform& seg = isArm(limb) ? chest : waist;
                worstLink = std::max(worstLink, (at(p, j.root) - seg.apply(d.limbRoot_ls(limb))).norm());
                worstLink = std::max(worstLink,
                                     std::abs((at(p, j.mid) - at(p, j.root)).norm() - d.upperLength(limb)));
                worstLink = std::max(worstLink, std::abs((at(p, j.end) - at(p, j.mid)).norm() - d.lowerLength(limb)));
                const double reach = (at(p, j.end) - at(p, j.root)).norm() / (d.upperLength(limb) + d.lowerLength(limb));
                worstReach = std::max(worstReach, reach);
                const double phi = swivelAngle(p, limb);
                const double truth = s.swivelDeg[size_t(l)][size_t(f)] * M_PI / 180.0;
                worstSwivel = std::max(worstSwivel, std::abs(std::remainder(phi - truth, 2.0 * M_PI)));
                // Bones: rest -y onto the bone.
                const Vec3 upper = (at(p, j.mid) - at(p, j.root)).normalized();
                const Vec3 lower = (at(p, j.end) - at(p, j.mid)).normalized();
                worstBone = std::max(worstBone, (rot(p, j.root) * Vec3(0, -1, 0) - upper).norm());
                worstBone = std::max(worstBone, (rot(p, j.mid) * Vec3(0, -1, 0) - lower).norm());
            }
            worstLink = std::max(worstLink, (at(p, Joint::Head) - chest.apply(d.head_cs)).norm());
            // The trackers are the truth's segments, elbows and knees.
            const Transform shoulderSeg = s.take.samples[0][size_t(f)].pose * d.shoulderTrackerToChest;
            const Transform waistSeg = s.take.samples[1][size_t(f)].pose * d.waistTrackerToWaist;
            worstTracker = std::max({worstTracker, (shoulderSeg.position - chest.position).norm(),
                                     angleBetween(shoulderSeg.rotation, chest.rotation),
                                     (waistSeg.position - waist.position).norm(),
                                     angleBetween(waistSeg.rotation, waist.rotation),
                                     (s.take.samples[2][size_t(f)].pose.position - tool.position).norm(),
                                     angleBetween(s.take.samples[2][size_t(f)].pose.rotation, tool.rotation)});
            const Joint mids[] = {Joint::LeftElbow, Joint::RightElbow, Joint::LeftKnee, Joint::RightKnee};
            const Joint roots[] = {Joint::LeftShoulder, Joint::RightShoulder, Joint::LeftHip, Joint::RightHip};
            for (int k = 0; k < 4; ++k) {
                const TrackerSample& t = s.take.samples[size_t(3 + k)][size_t(f)];
                QVERIFY(t.valid);
                worstTracker = std::max({worstTracker, (t.pose.position - at(p, mids[k])).norm(),
                                         angleBetween(t.pose.rotation, rot(p, roots[k]))});
            }
            QCOMPARE(s.take.times[size_t(f)], f / s.take.rate);
        }
        QVERIFY2(worstGrip < 1e-9, qPrintable(QString::number(worstGrip)));
        QVERIFY2(worstLink < 1e-9, qPrintable(QString::number(worstLink)));
        QVERIFY2(worstSwivel < 1e-9, qPrintable(QString::number(worstSwivel)));
        QVERIFY2(worstTracker < 1e-9, qPrintable(QString::number(worstTracker)));
        QVERIFY2(worstBone < 1e-9, qPrintable(QString::number(worstBone)));
        QVERIFY2(worstReach <= kMaxStretch, qPrintable(QString::number(worstReach)));
    }

    // The truth moves smoothly: no joint jumps between frames (C2 curves, no IK flips).
    void motionIsSmooth()
    {
        for (Motion m : {Motion::SwordSequence, Motion::GolfSwing}) {
            const SyntheticTake s = make(m, 1);
            const double dt = 1.0 / s.take.rate;
            double worstJerkish = 0;
            for (int f = 2; f < s.take.frameCount(); ++f)
                for (Joint j : {Joint::LeftElbow, Joint::RightElbow, Joint::LeftKnee, Joint::RightKnee, Joint::Chest}) {
                    const Vec3 a = (at(s.truth[size_t(f)], j) - 2.0 * at(s.truth[size_t(f - 1)], j)
                                    + at(s.truth[size_t(f - 2)], j))
                        / (dt * dt);
                    worstJerkish = std::max(worstJerkish, a.norm());
                }
            // Elbows in a golf downswing reach a few hundred m/s^2; a flip would be >> 1e4.
            QVERIFY2(worstJerkish < (m == Motion::GolfSwing ? 2000.0 : 50.0), qPrintable(QString::number(worstJerkish)));
        }
    }

    void shoulderYawCrossesThirtyDegreesOnlyInWaki_data()
    {
        QTest::addColumn<int>("motion");
        QTest::addColumn<double>("sign");   // +1 left, -1 right, 0 stays in front
        QTest::newRow("waki-left") << int(Motion::WakiLeft) << 1.0;
        QTest::newRow("waki-right") << int(Motion::WakiRight) << -1.0;
        QTest::newRow("chudan-jodan") << int(Motion::ChudanJodan) << 0.0;
    }

    void shoulderYawCrossesThirtyDegreesOnlyInWaki()
    {
        QFETCH(int, motion);
        QFETCH(double, sign);
        const SyntheticTake s = make(Motion(motion));
        const double yaw0 = yawDeg(s.take.samples[0][0].pose.rotation);
        double lo = 0, hi = 0;
        for (int f = 0; f < s.take.frameCount(); ++f) {
            const double yaw = std::remainder(yawDeg(s.take.samples[0][size_t(f)].pose.rotation) - yaw0, 360.0);
            lo = std::min(lo, yaw);
            hi = std::max(hi, yaw);
        }
        const QString range = QString("%1 .. %2 deg").arg(lo).arg(hi);
        const QString side = sign > 0 ? "left" : "right";
        if (sign == 0.0) {
            QVERIFY2(lo > -30.0 && hi < 30.0, qPrintable(range));
            QVERIFY(std::all_of(s.upperState.begin(), s.upperState.end(), [](const QString& x) { return x == "front"; }));
        } else {
            const double peak = sign > 0 ? hi : -lo;
            QVERIFY2(peak > 45.0 && peak < 70.0, qPrintable(range));
            QVERIFY2((sign > 0 ? -lo : hi) < 1e-9, qPrintable(range));   // never the other way
            QVERIFY(s.upperState.front() == "front" && s.upperState.back() == "front");
            const int side_frames = int(std::count(s.upperState.begin(), s.upperState.end(), side));
            QVERIFY(side_frames > s.take.frameCount() / 10);
            QVERIFY(has(s.phase, "waki_" + side) && has(s.phase, "to_waki_" + side));
        }
    }

    void squatDropsTheWaistAndOpensTheKnees()
    {
        const SyntheticTake s = make(Motion::Squat);
        const double y0 = at(s.truth.front(), Joint::Waist).y();
        double deepest = 0, kneesAtDeepest = 0;
        for (int f = 0; f < s.take.frameCount(); ++f) {
            const double drop = y0 - at(s.truth[size_t(f)], Joint::Waist).y();
            if (drop > deepest) {
                deepest = drop;
                kneesAtDeepest = std::min(s.swivelDeg[2][size_t(f)], s.swivelDeg[3][size_t(f)]);
            }
        }
        QVERIFY2(deepest >= 0.2 && deepest <= 0.4, qPrintable(QString::number(deepest)));
        QVERIFY(kneesAtDeepest > s.swivelDeg[2].front());   // outward, more than standing
        QVERIFY(has(s.phase, "squat") && has(s.phase, "down") && has(s.phase, "up"));
    }

    void waistTurnsSixtyDegreesEachWayOverPlantedFeet()
    {
        const SyntheticTake s = make(Motion::WaistTurn, 1);
        double lo = 0, hi = 0;
        for (int f = 0; f < s.take.frameCount(); ++f) {
            const double yaw = yawDeg(s.take.samples[1][size_t(f)].pose.rotation);
            lo = std::min(lo, yaw);
            hi = std::max(hi, yaw);
        }
        QVERIFY2(std::abs(hi - 60.0) < 1e-6 && std::abs(lo + 60.0) < 1e-6, qPrintable(QString("%1 %2").arg(lo).arg(hi)));
        QVERIFY(has(s.lowerState, "left") && has(s.lowerState, "right") && has(s.lowerState, "front"));
    }

    // Clubhead speed, tempo, rotations and hinge of the drive (golf_swing.h).
    void golfSwingIsAPlausibleDrive()
    {
        const SyntheticTake s = make(Motion::GolfSwing, 3);
        QCOMPARE(int(s.swings.size()), 3);
        const GolfSwing model(s.dims, 3);
        for (const SwingEvents& e : s.swings) {
            const int fi = int(std::lround(e.impact * s.take.rate));
            const double speed = tipSpeed(s, fi);
            QVERIFY2(speed >= 35.0 && speed <= 45.0, qPrintable(QString::number(speed)));
            const double tempo = (e.top - e.takeaway) / (e.impact - e.top);
            QVERIFY2(tempo >= 2.5 && tempo <= 3.5, qPrintable(QString::number(tempo)));
            QVERIFY(e.top - e.takeaway >= 0.7 && e.top - e.takeaway <= 1.0);
            QVERIFY(e.impact - e.top >= 0.25 && e.impact - e.top <= 0.3);
            // The top is the clubhead's slowest frame between takeaway and impact.
            int slowest = -1;
            double slowestSpeed = 1e9;
            for (int f = int(e.takeaway * s.take.rate) + 12; f < fi - 6; ++f)
                if (tipSpeed(s, f) < slowestSpeed) {
                    slowestSpeed = tipSpeed(s, f);
                    slowest = f;
                }
            QVERIFY2(std::abs(slowest / s.take.rate - e.top) <= 1.0 / s.take.rate,
                     qPrintable(QString("%1 vs %2").arg(slowest / s.take.rate).arg(e.top)));
            // The clubhead meets the ball at impact.
            const Vec3 tip = model.drive(e.impact).tool.apply(Vec3(0, s.dims.toolLength, 0));
            QVERIFY2((tip - model.ball()).norm() < 0.005, qPrintable(QString::number((tip - model.ball()).norm())));
            // Peak turns in the backswing (world yaw): pelvis ~45, shoulders ~90.
            double pelvis = 0, shoulders = 0;
            for (int f = int(e.takeaway * s.take.rate); f < fi; ++f) {
                pelvis = std::min(pelvis, yawDeg(rot(s.truth[size_t(f)], Joint::Waist)));
                shoulders = std::min(shoulders, yawDeg(rot(s.truth[size_t(f)], Joint::Chest)));
            }
            QVERIFY2(pelvis < -35.0 && pelvis > -55.0, qPrintable(QString::number(pelvis)));
            QVERIFY2(shoulders < -85.0 && shoulders > -110.0, qPrintable(QString::number(shoulders)));
            // Lead-arm/shaft hinge: about 90 deg at the top, nearly released at impact.
            auto hinge = [&](double t) {
                const BodyDrive d = model.drive(t);
                const Vec3 shoulder = d.chest.apply(s.dims.limbRoot_ls(Limb::LeftArm));
                const Vec3 hand = d.tool.apply(Vec3(0, s.dims.grip[0], 0));
                const Vec3 shaft = d.tool.rotation * Vec3(0, 1, 0);
                return std::acos(std::clamp((hand - shoulder).normalized().dot(shaft), -1.0, 1.0)) * 180.0 / M_PI;
            };
            QVERIFY2(std::abs(hinge(e.top) - 90.0) < 10.0, qPrintable(QString::number(hinge(e.top))));
            QVERIFY2(hinge(e.impact) < 20.0, qPrintable(QString::number(hinge(e.impact))));
            // The pelvis shifts toward the target in the downswing.
            const double shift = model.drive(e.impact).waist.position.x() - model.drive(e.top).waist.position.x();
            QVERIFY2(shift >= 0.05 && shift <= 0.1, qPrintable(QString::number(shift)));
        }
        // Phases in order, and the classifier's truth.
        QCOMPARE(s.phase.front(), QString("address"));
        QVERIFY(has(s.phase, "backswing") && has(s.phase, "follow_through") && has(s.phase, "return"));
        for (int f = 0; f < s.take.frameCount(); ++f) {
            const bool down = s.phase[size_t(f)] == "downswing" || s.phase[size_t(f)] == "follow_through";
            QCOMPARE(s.upperState[size_t(f)], QString(down ? "downswing" : "backswing"));
        }
    }

    void takeRoundTripsThroughItsFile()
    {
        QTemporaryDir dir;
        for (Motion m : {Motion::GolfSwing, Motion::ChudanJodan}) {
            const SyntheticTake s = make(m, 1, 2.0, 0.5);
            const QString path = dir.filePath(QString(motionName(m)) + ".csv");
            QString error;
            QVERIFY2(take::saveTake(path, s.take, &error), qPrintable(error));
            take::Take back;
            QVERIFY2(take::loadTake(path, &back, &error), qPrintable(error));
            QCOMPARE(back.trackers, s.take.trackers);
            QCOMPARE(back.rate, s.take.rate);
            QCOMPARE(back.source, s.take.source);
            QVERIFY(back.times == s.take.times);
            for (int t = 0; t < back.trackers.size(); ++t)
                for (int f = 0; f < back.frameCount(); ++f) {
                    const TrackerSample& a = s.take.samples[size_t(t)][size_t(f)];
                    const TrackerSample& b = back.samples[size_t(t)][size_t(f)];
                    QVERIFY(a.valid && b.valid);
                    QVERIFY(a.pose.position == b.pose.position);
                    QVERIFY(a.pose.rotation.coeffs() == b.pose.rotation.coeffs());
                }
        }
    }

    void deterministicForASeedAndNoisyOnlyOnTheMainTrackers()
    {
        const SyntheticTake a = make(Motion::WakiLeft, 1, 2.0, 0.5, 7);
        const SyntheticTake b = make(Motion::WakiLeft, 1, 2.0, 0.5, 7);
        const SyntheticTake c = make(Motion::WakiLeft, 1, 2.0, 0.5, 8);
        const SyntheticTake clean = make(Motion::WakiLeft, 1);
        QCOMPARE(take::takeToCsv(a.take), take::takeToCsv(b.take));
        QVERIFY(take::takeToCsv(a.take) != take::takeToCsv(c.take));
        for (int f = 0; f < a.take.frameCount(); ++f) {
            for (Joint j : {Joint::LeftElbow, Joint::RightKnee, Joint::ToolTip})
                QCOMPARE(at(a.truth[size_t(f)], j), at(clean.truth[size_t(f)], j));   // the truth is never noisy
            for (int t = 3; t < 7; ++t)
                QCOMPARE(a.take.samples[size_t(t)][size_t(f)].pose.position,
                         clean.take.samples[size_t(t)][size_t(f)].pose.position);
        }
    }

    void noiseHasTheRequestedSpread()
    {
        const SyntheticTake noisy = make(Motion::Squat, 3, 2.0, 0.5, 3);
        const SyntheticTake clean = make(Motion::Squat, 3);
        double p2 = 0, r2 = 0;
        long n = 0;
        for (int t = 0; t < 3; ++t)
            for (int f = 0; f < noisy.take.frameCount(); ++f) {
                const Transform& a = noisy.take.samples[size_t(t)][size_t(f)].pose;
                const Transform& b = clean.take.samples[size_t(t)][size_t(f)].pose;
                p2 += (a.position - b.position).squaredNorm();
                const Eigen::AngleAxisd d(b.rotation.conjugate() * a.rotation);
                r2 += std::pow(d.angle(), 2);
                ++n;
            }
        const double sigmaP = std::sqrt(p2 / (3.0 * n)) * 1000.0;                   // mm per axis
        const double sigmaR = std::sqrt(r2 / (3.0 * n)) * 180.0 / M_PI;             // deg per component
        QVERIFY2(std::abs(sigmaP - 2.0) < 0.1, qPrintable(QString::number(sigmaP)));
        QVERIFY2(std::abs(sigmaR - 0.5) < 0.03, qPrintable(QString::number(sigmaR)));
    }

    // The bundled example takes are this generator's output (examples/takes/SYNTHETIC.md
    // says how to regenerate them when the generator changes).
    void bundledExampleTakesAreTheGeneratorsOutput_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("motion");
        QTest::newRow("golf") << "golf-swing.csv" << int(Motion::GolfSwing);
        QTest::newRow("sword") << "sword-synthetic.csv" << int(Motion::SwordSequence);
    }

    void bundledExampleTakesAreTheGeneratorsOutput()
    {
        QFETCH(QString, file);
        QFETCH(int, motion);
        take::Take bundled;
        QString error;
        QVERIFY2(take::loadTake(KG_SOURCE_DIR "/examples/takes/" + file, &bundled, &error), qPrintable(error));
        SyntheticTake s;
        QVERIFY(generate(defaultSpec(Motion(motion)), &s, &error));
        QCOMPARE(bundled.trackers, s.take.trackers);
        QCOMPARE(bundled.rate, s.take.rate);
        QCOMPARE(bundled.frameCount(), s.take.frameCount());
        double worst = 0;
        for (int t = 0; t < bundled.trackers.size(); ++t)
            for (int f = 0; f < bundled.frameCount(); ++f) {
                const Transform& a = bundled.samples[size_t(t)][size_t(f)].pose;
                const Transform& b = s.take.samples[size_t(t)][size_t(f)].pose;
                worst = std::max({worst, (a.position - b.position).norm(), (a.rotation.coeffs() - b.rotation.coeffs()).norm()});
            }
        QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
        QVERIFY(QFileInfo(KG_SOURCE_DIR "/examples/takes/" + file).size() < 2 * 1024 * 1024);
    }

    void invalidSpecsAndUnreachableTargetsFail()
    {
        SyntheticTake out;
        QString error;
        SyntheticSpec spec = defaultSpec(Motion::Squat);
        spec.rate = 0;
        QVERIFY(!generate(spec, &out, &error));
        QVERIFY(error.contains("rate"));
        spec = defaultSpec(Motion::Squat);
        spec.repetitions = 0;
        QVERIFY(!generate(spec, &out, &error));
        QVERIFY(error.contains("repetitions"));
        spec = defaultSpec(Motion::Squat);
        spec.noisePosition = -1;
        QVERIFY(!generate(spec, &out, &error));
        QVERIFY(error.contains("noise"));
        spec = defaultSpec(Motion::ChudanJodan);
        spec.dims.upperArm = {0.12, 0.12};
        spec.dims.forearm = {0.12, 0.12};
        QVERIFY(!generate(spec, &out, &error));
        QVERIFY2(error.contains("frame 0") && error.contains("arm"), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestSynthetic)
#include "tst_synthetic.moc"
