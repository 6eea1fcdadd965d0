// Foot sensors: body.foot_lock with a tracker on each shoe (left_ankle /
// right_ankle inputs, sensor_offset, planted_speed; the left_foot_frame /
// right_foot_frame outputs) and without one (exactly the planting rule as before),
// dropouts and the blend back, non-finite samples; body.pole_swivel's knee pole
// from the foot frames (foot_heading = frame) and zero = first_frame.
#include "body/euler.h"
#include "body/pivot_calibration.h"
#include "body/swivel.h"
#include "nodes/body/swivel_estimator.h"
#include "nodes/builtin_library.h"
#include "support/node_harness.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace kg;
using kg::test::Harness;

namespace {

constexpr double kDeg = M_PI / 180.0;

// body.foot_lock's ports.
namespace fl {
enum In { waist, body, leftAnkle, rightAnkle };
enum Out { leftFoot, rightFoot, leftPlanted, rightPlanted, leftFrame, rightFrame };
} // namespace fl

Quat yaw(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitY())); }
Quat euler(double rxDeg, double ryDeg, double rzDeg) { return body::quatFromEulerYXZ({rxDeg * kDeg, ryDeg * kDeg, rzDeg * kDeg}); }

TrackerSample sample(const Vec3& p, const Quat& q, bool valid = true)
{
    TrackerSample s;
    s.pose = Transform{p, q};
    s.valid = valid;
    s.quality = 1.0f;
    return s;
}

// Angle between two rotations, degrees.
double angleDeg(const Quat& a, const Quat& b) { return a.angularDistance(b) / kDeg; }

// The planting rule as body.foot_lock had it before it had sensor inputs
// (calibrate mode, replant on), transcribed: the reference for "unchanged".
struct OldFootLock {
    bool init = false;
    std::array<Vec3, 2> planted{}, offset{}, from{}, to{};
    std::array<double, 2> stepLeft{0, 0}, limit{0, 0};
    double reach = 0.97, stepTime = 0.3, margin = 0.03;
    std::array<double, 2> plantedFlag{1, 1};
    void run(const Transform& waist, const body::BodyDimensions& b, double dt)
    {
        const Quat yawOnly(Eigen::AngleAxisd(body::eulerYXZFromQuat(waist.rotation).ry, Vec3::UnitY()));
        for (int s = 0; s < 2; ++s) {
            const Vec3 hip = waist.apply(b.limbRoot_ls(s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg));
            const Vec3 below(hip.x(), b.ankleHeight, hip.z());
            const double leg = b.thigh[size_t(s)] + b.shank[size_t(s)];
            if (!init) {
                planted[size_t(s)] = below + yawOnly * b.stanceOffset[size_t(s)];
                offset[size_t(s)] = yawOnly.conjugate() * (planted[size_t(s)] - below);
                limit[size_t(s)] = std::max(reach * leg, (hip - planted[size_t(s)]).norm() + margin);
            }
            if (stepLeft[size_t(s)] <= 0 && (hip - planted[size_t(s)]).norm() > limit[size_t(s)]) {
                from[size_t(s)] = planted[size_t(s)];
                to[size_t(s)] = below + yawOnly * offset[size_t(s)];
                stepLeft[size_t(s)] = std::max(stepTime, 1e-6);
            }
            bool p = true;
            if (stepLeft[size_t(s)] > 0) {
                stepLeft[size_t(s)] -= dt;
                const double u = std::clamp(1.0 - stepLeft[size_t(s)] / std::max(stepTime, 1e-6), 0.0, 1.0);
                const double w = u * u * (3 - 2 * u);
                planted[size_t(s)] = from[size_t(s)] + w * (to[size_t(s)] - from[size_t(s)]);
                p = stepLeft[size_t(s)] <= 0;
            }
            plantedFlag[size_t(s)] = p ? 1.0 : 0.0;
        }
        init = true;
    }
};

// A waist that stands, turns 70 deg left in place, then walks 1.2 m along its
// heading while turning back (steps), at 100 Hz.
Transform waistAt(int f)
{
    const double t = f / 100.0;
    const double turn = t < 0.5 ? 0.0 : t < 1.5 ? 70.0 * (t - 0.5) : 70.0;
    const double walk = t < 2.0 ? 0.0 : std::min(1.2, 0.8 * (t - 2.0));
    const double back = t < 2.0 ? 0.0 : std::min(40.0, 30.0 * (t - 2.0));
    const Quat q = euler(4.0 * std::sin(3 * t), turn - back, 2.0 * std::cos(2 * t));
    return Transform{Vec3(walk * std::sin(70 * kDeg), 0.90 + 0.02 * std::sin(5 * t), walk * std::cos(70 * kDeg)), q};
}

} // namespace

class TestFootSensors : public QObject {
    Q_OBJECT
    NodeRegistry r_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(r_); }

    void portsAppendedAfterTheExistingOnes()
    {
        const NodeTypeInfo* t = r_.find("body.foot_lock");
        QVERIFY(t && t->create);
        QCOMPARE(t->inputIndex("waist"), 0);
        QCOMPARE(t->inputIndex("body"), 1);
        QCOMPARE(t->inputIndex("left_ankle"), 2);
        QCOMPARE(t->inputIndex("right_ankle"), 3);
        QCOMPARE(t->outputIndex("left_foot"), 0);
        QCOMPARE(t->outputIndex("right_planted"), 3);
        QCOMPARE(t->outputIndex("left_foot_frame"), 4);
        QCOMPARE(t->outputIndex("right_foot_frame"), 5);
        QCOMPARE(t->version, 1);
    }

    // With a sensor the ankle target is the sensor pose applied to sensor_offset
    // (the right foot's offset mirrored in x), exactly, wherever the sensors go.
    void sensorAnkleFollowsTheSensorWithItsOffset()
    {
        const Vec3 offset(0.03, -0.06, 0.09);
        Harness h(r_, "body.foot_lock", {{"sensor_offset", QVariantList{offset.x(), offset.y(), offset.z()}}});
        QVERIFY(h.configured());
        h.in<body::BodyDimensions>(fl::body) = body::BodyDimensions{};
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), yaw(10)};
        for (int f = 0; f < 120; ++f) {
            const double t = f / 60.0;
            const Quat ql = euler(20 * std::sin(t), 30 + 40 * t, 10 * std::cos(2 * t));
            const Quat qr = euler(-15 * t, -20 * std::sin(3 * t), 5 * t);
            const Vec3 pl(0.1 + 0.3 * t, 0.08 + 0.1 * std::sin(4 * t), 0.5 * t);
            const Vec3 pr(-0.1, 0.09, -0.2 * t);
            h.in<TrackerSample>(fl::leftAnkle) = sample(pl, ql);
            h.in<TrackerSample>(fl::rightAnkle) = sample(pr, qr);
            h.run(f, 60.0);
            const Vec3 wantL = ql * offset + pl;
            const Vec3 wantR = qr * Vec3(-offset.x(), offset.y(), offset.z()) + pr;
            QVERIFY2((h.out<Vec3>(fl::leftFoot) - wantL).norm() < 1e-12, qPrintable(QString::number(f)));
            QVERIFY2((h.out<Vec3>(fl::rightFoot) - wantR).norm() < 1e-12, qPrintable(QString::number(f)));
            QVERIFY((h.out<Transform>(fl::leftFrame).position - wantL).norm() < 1e-12);
            QVERIFY((h.out<Transform>(fl::rightFrame).position - wantR).norm() < 1e-12);
        }
        // The mirror matters: with a lateral offset the two feet differ from the
        // unmirrored formula by 2 * offset.x along the sensor's x.
        const Quat qr = euler(-15 * 119 / 60.0, -20 * std::sin(3 * 119 / 60.0), 5 * 119 / 60.0);
        QVERIFY((h.out<Vec3>(fl::rightFoot) - (qr * offset + Vec3(-0.1, 0.09, -0.2 * 119 / 60.0))).norm() > 0.05);
    }

    // sensor_calibration on the first sample (the calibration pose), a sensor on the
    // laces 10 cm in front of the ankle and 4 cm above it, tilted with the instep:
    //   floor: the ankle lands at floor_y + the body's ankle height; the horizontal
    //          lever stays as given (here measured: exact then; 0: off by the lever);
    //   stance: the ankle lands on the calibration stance, whatever sensor_offset says;
    // and the offset found is kept in the sensor's frame as the foot moves.
    void sensorOffsetCalibratedOnTheFirstSample()
    {
        body::BodyDimensions b;
        b.stanceOffset[0] = Vec3(0.02, 0.0, 0.12);
        b.stanceOffset[1] = Vec3(-0.03, 0.0, -0.10);
        const double floorY = 0.015;
        const Transform waist{Vec3(0.1, 0.92, -0.2), yaw(25)};
        const Quat heading = yaw(25);
        const Vec3 lever(0.0, 0.04, 0.10);                     // sensor minus ankle, foot frame (left)
        const Quat tilt = heading * euler(25, 0, 0);           // the instep's slope
        auto trueAnkle = [&](int s, int f) {                   // the stance, then a step forward
            const Vec3 hip = waist.apply(b.limbRoot_ls(s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg));
            const Vec3 step(0.0, f > 20 ? 0.05 : 0.0, 0.3 * std::min(1.0, f / 40.0));
            Vec3 a(hip.x(), floorY + b.ankleHeight, hip.z());
            a += heading * b.stanceOffset[size_t(s)];
            a += heading * step;
            return a;
        };
        auto sensorAt = [&](int s, int f) {
            const Quat q = tilt * euler(f > 20 ? -10.0 : 0.0, 0, 0);
            Vec3 l = lever;
            if (s == 1)
                l.x() = -l.x();
            const Vec3 inSensor = tilt.conjugate() * (heading * l);
            const Vec3 p = trueAnkle(s, f) + q * inSensor;
            return sample(p, q);
        };
        struct Case { const char* mode; Vec3 given; double maxErr, minErr; };
        // The given offset in the sensor's frame: the ankle is `lever` behind / below.
        const Vec3 measured = tilt.conjugate() * (heading * -lever);
        const Vec3 horizontalOnly = tilt.conjugate() * (heading * Vec3(0, 0, -lever.z()));
        for (const Case& c : {Case{"none", measured, 1e-9, 0.0}, Case{"none", Vec3::Zero(), 0.2, 0.09},
                              Case{"floor", horizontalOnly, 1e-9, 0.0}, Case{"floor", Vec3::Zero(), 0.11, 0.09},
                              Case{"stance", Vec3(0.3, 0.3, 0.3), 1e-9, 0.0}}) {
            Harness h(r_, "body.foot_lock", {{"sensor_calibration", c.mode}, {"floor_y", floorY},
                                             {"sensor_offset", QVariantList{c.given.x(), c.given.y(), c.given.z()}}});
            QVERIFY(h.configured());
            h.in<body::BodyDimensions>(fl::body) = b;
            h.in<Transform>(fl::waist) = waist;
            double worst = 0.0, first = 0.0;
            for (int f = 0; f < 60; ++f) {
                h.in<TrackerSample>(fl::leftAnkle) = sensorAt(0, f);
                h.in<TrackerSample>(fl::rightAnkle) = sensorAt(1, f);
                h.run(f, 100.0);
                for (int s = 0; s < 2; ++s) {
                    const double e = (h.out<Vec3>(fl::leftFoot + s) - trueAnkle(s, f)).norm();
                    worst = std::max(worst, e);
                    if (f == 0)
                        first = std::max(first, std::abs(h.out<Vec3>(fl::leftFoot + s).y() - (floorY + b.ankleHeight)));
                }
            }
            const QString what = QStringLiteral("%1 (%2, %3, %4): worst %5 m").arg(c.mode).arg(c.given.x()).arg(c.given.y())
                                     .arg(c.given.z()).arg(worst);
            QVERIFY2(worst <= c.maxErr && worst >= c.minErr, qPrintable(what));
            if (QByteArray(c.mode) != "none")
                QVERIFY2(first < 1e-9, qPrintable(what + " (height at calibration)"));
        }
        QVERIFY(r_.find("body.foot_lock")->create);
    }

    // Pivot calibration: a sensor on the laces turning about the ankle (the shank still,
    // the foot circled) gives its offset to the ankle; noise costs millimetres; a
    // turn about one axis, too small a turn, a wandering pivot and too few samples are
    // refused with what to do.
    void pivotCalibrationFindsTheAnkle()
    {
        const Vec3 pivot(0.2, 0.1, 0.3), offset(0.01, -0.04, -0.10);
        const Quat base = yaw(30) * euler(25, 0, 0);
        auto recording = [&](double pitchDeg, double sideDeg, double noiseMm, double noiseDeg, double wanderM) {
            std::mt19937 rng(3);
            std::normal_distribution<double> n(0.0, 1.0);
            std::vector<TrackerSample> out;
            for (int i = 0; i < 400; ++i) {
                const double t = i / 120.0;
                const Quat circle = euler(pitchDeg * std::sin(2.0 * t), sideDeg * std::cos(2.0 * t), 0.5 * sideDeg * std::sin(2.0 * t));
                const Quat noise = euler(noiseDeg * n(rng), noiseDeg * n(rng), noiseDeg * n(rng));
                const Quat q = (noise * base * circle).normalized();
                const Vec3 moved = pivot + Vec3(wanderM * std::sin(7.0 * t), 0.0, wanderM * std::cos(5.0 * t));
                const Vec3 p = moved - q * offset + 0.001 * noiseMm * Vec3(n(rng), n(rng), n(rng));
                out.push_back(sample(p, q, i % 50 != 7));   // a few invalid samples
            }
            return out;
        };
        const std::vector<TrackerSample> clean = recording(30, 20, 0.0, 0.0, 0.0);
        const body::PivotFit exact = body::fitPivot(clean);
        QVERIFY2(exact.ok, qPrintable(exact.error));
        QVERIFY((exact.offset - offset).norm() < 1e-9 && (exact.pivot - pivot).norm() < 1e-9);
        QCOMPARE(exact.total, 400);
        QCOMPARE(exact.used, 392);
        QVERIFY(exact.mainAxisDeg > 15.0 && exact.secondAxisDeg > 5.0);

        const body::PivotFit noisy = body::fitPivot(recording(30, 20, 0.5, 0.2, 0.0));
        QVERIFY2(noisy.ok, qPrintable(noisy.error));
        QVERIFY2((noisy.offset - offset).norm() < 0.003, qPrintable(QString::number((noisy.offset - offset).norm())));
        QVERIFY(noisy.rmsM < 0.002);

        const body::PivotFit hinge = body::fitPivot(recording(30, 0, 0.5, 0.2, 0.0));
        QVERIFY(!hinge.ok);
        QVERIFY2(hinge.error.contains("one axis") && hinge.error.contains("circle"), qPrintable(hinge.error));
        const body::PivotFit still = body::fitPivot(recording(5, 3, 0.5, 0.2, 0.0));
        QVERIFY(!still.ok && still.error.contains("turned"));
        const body::PivotFit wander = body::fitPivot(recording(30, 20, 0.0, 0.0, 0.04));
        QVERIFY(!wander.ok);
        QVERIFY2(wander.error.contains("wanders"), qPrintable(wander.error));
        const body::PivotFit few = body::fitPivot(std::span<const TrackerSample>(clean.data(), 20));
        QVERIFY(!few.ok && few.error.contains("usable samples"));
    }

    // Planted with a sensor: 1 while the sensed ankle is slower than planted_speed.
    void plantedFromTheSensedSpeed()
    {
        Harness h(r_, "body.foot_lock", {{"planted_speed", 0.3}});
        h.in<body::BodyDimensions>(fl::body) = body::BodyDimensions{};
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), Quat::Identity()};
        Vec3 p(0.09, 0.08, 0);
        for (int f = 0; f < 40; ++f) {
            const double speed = f < 10 ? 0.0 : f < 20 ? 0.2 : f < 30 ? 0.5 : 0.05;   // m/s
            p.z() += speed / 100.0;
            h.in<TrackerSample>(fl::leftAnkle) = sample(p, Quat::Identity());
            h.run(f, 100.0);
            QCOMPARE(h.out<Scalar>(fl::leftPlanted), (f >= 20 && f < 30) ? 0.0 : 1.0);
        }
    }

    // The foot frame with a sensor: at the first sample it is the pelvis heading
    // frame (the waist's yaw only, not its pitch and roll); then it turns exactly as
    // the sensor turns, whatever the pelvis does.
    void sensorFrameCalibratesToThePelvisHeadingThenFollowsTheSensor()
    {
        Harness h(r_, "body.foot_lock");
        h.in<body::BodyDimensions>(fl::body) = body::BodyDimensions{};
        const Quat waist0 = euler(12, 35, -8);
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), waist0};
        const Quat sensorL0 = euler(-70, 100, 25), sensorR0 = euler(30, -160, 80);   // arbitrary mounting
        h.in<TrackerSample>(fl::leftAnkle) = sample(Vec3(0.1, 0.08, 0.05), sensorL0);
        h.in<TrackerSample>(fl::rightAnkle) = sample(Vec3(-0.1, 0.08, -0.05), sensorR0);
        h.run(0, 60.0);
        for (int o : {fl::leftFrame, fl::rightFrame}) {
            const Quat frame = h.out<Transform>(o).rotation;
            QVERIFY2(angleDeg(frame, yaw(35)) < 1e-9, qPrintable(QString::number(angleDeg(frame, yaw(35)))));
            QVERIFY(angleDeg(frame, waist0) > 10);   // the heading only
            QVERIFY(std::abs((frame * Vec3::UnitY()).y() - 1.0) < 1e-12);   // +y up
        }
        // The left sensor turns 30 deg about world y and pitches 20 deg about world x;
        // the pelvis turns too (it must not matter).
        const Quat turn = Quat(Eigen::AngleAxisd(20 * kDeg, Vec3::UnitX())) * yaw(30);
        for (int f = 1; f <= 10; ++f) {
            h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), euler(0, 35 - 6 * f, 0)};
            const Quat partial = Quat::Identity().slerp(f / 10.0, turn);
            h.in<TrackerSample>(fl::leftAnkle) = sample(Vec3(0.1, 0.08, 0.05), partial * sensorL0);
            h.run(f, 60.0);
            QVERIFY(angleDeg(h.out<Transform>(fl::leftFrame).rotation, partial * yaw(35)) < 1e-9);
            QVERIFY(angleDeg(h.out<Transform>(fl::rightFrame).rotation, yaw(35)) < 1e-9);
        }
        // Forward (+z) of the frame: the heading turned by the sensor's turn.
        const Vec3 forward = h.out<Transform>(fl::leftFrame).rotation * Vec3::UnitZ();
        QVERIFY((forward - turn * (yaw(35) * Vec3::UnitZ())).norm() < 1e-9);
    }

    // A sensor that drops out: the foot stays where the sensor last put it; when it
    // comes back the foot moves to it over step_time (smoothstep: no frame moves it
    // more than 1.5 * dt / step_time of the gap, plus the sensor's own motion), not
    // planted meanwhile, then follows it exactly again. The frame blends likewise.
    void dropoutHoldsAndTheReturnBlendsOverStepTime()
    {
        const double stepTime = 0.2, rate = 100.0;
        Harness h(r_, "body.foot_lock", {{"step_time", stepTime}});
        h.in<body::BodyDimensions>(fl::body) = body::BodyDimensions{};
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), Quat::Identity()};
        const Quat q0 = euler(-60, 0, 0);
        int f = 0;
        Vec3 p(0.09, 0.08, 0.0);
        for (; f < 20; ++f) {
            p.z() = 0.002 * f;
            h.in<TrackerSample>(fl::leftAnkle) = sample(p, q0);
            h.run(f, rate);
        }
        const Vec3 held = h.out<Vec3>(fl::leftFoot);
        const Quat heldFrame = h.out<Transform>(fl::leftFrame).rotation;
        QVERIFY((held - p).norm() < 1e-12);
        // Out for 30 frames; the pose it carries is garbage (the device's last) and
        // must be ignored.
        for (; f < 50; ++f) {
            h.in<TrackerSample>(fl::leftAnkle) = sample(Vec3(5, 5, 5), euler(0, 90, 0), false);
            h.run(f, rate);
            QCOMPARE(h.out<Vec3>(fl::leftFoot), held);
            QCOMPARE(h.out<Transform>(fl::leftFrame).rotation.coeffs(), heldFrame.coeffs());
            QCOMPARE(h.out<Scalar>(fl::leftPlanted), 1.0);
        }
        // Back, 25 cm away and turned 50 deg, still moving slowly.
        const Quat q1 = yaw(50) * q0;
        const Vec3 back(0.09 + 0.15, 0.08, 0.2);
        const int blendFrames = int(std::lround(stepTime * rate));
        Vec3 last = held;
        double worst = 0.0, allowed = 0.0;
        for (int k = 0; k < blendFrames + 10; ++k, ++f) {
            const Vec3 sensed = back + Vec3(0, 0, 0.001 * k);
            h.in<TrackerSample>(fl::leftAnkle) = sample(sensed, q1);
            h.run(f, rate);
            const Vec3 out = h.out<Vec3>(fl::leftFoot);
            const double u = std::min(1.0, (k + 1) / double(blendFrames));
            const double w = u * u * (3 - 2 * u);
            QVERIFY2((out - (held + w * (sensed - held))).norm() < 1e-9, qPrintable(QString::number(k)));
            allowed = 1.5 / blendFrames * (sensed - held).norm() + 0.001 + 1e-9;
            worst = std::max(worst, (out - last).norm() / allowed);
            last = out;
            if (k == 0)
                QVERIFY2((out - sensed).norm() > 0.2, "no jump to the sensor");
            if (k < blendFrames - 1)
                QCOMPARE(h.out<Scalar>(fl::leftPlanted), 0.0);
            if (k >= blendFrames) {
                QVERIFY((out - sensed).norm() < 1e-12);
                QCOMPARE(h.out<Scalar>(fl::leftPlanted), 1.0);
                // The frame: the sensor's turn on top of the calibration.
                QVERIFY(angleDeg(h.out<Transform>(fl::leftFrame).rotation, yaw(50) * heldFrame) < 1e-9);
            } else {
                QVERIFY(std::abs(angleDeg(h.out<Transform>(fl::leftFrame).rotation, heldFrame) - 50 * w) < 1e-6);
            }
        }
        QVERIFY2(worst <= 1.0, qPrintable(QString("largest step %1 of what the smoothstep allows").arg(worst)));
    }

    // A dropout while the body walks away: the held foot re-plants by the rule, from
    // where the sensor left it, to below the hip plus the stance offset measured by
    // the sensor on the first frame.
    void dropoutHandsTheFootToThePlantingRule()
    {
        Harness h(r_, "body.foot_lock", {{"step_time", 0.1}});
        const body::BodyDimensions b;
        h.in<body::BodyDimensions>(fl::body) = b;
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), Quat::Identity()};
        const Vec3 stance(b.leftHip_ps.x() + 0.04, b.ankleHeight, 0.10);   // 4 cm out, 10 cm forward
        h.in<TrackerSample>(fl::leftAnkle) = sample(stance, Quat::Identity());
        h.run(0, 100.0);
        QVERIFY((h.out<Vec3>(fl::leftFoot) - stance).norm() < 1e-12);
        h.in<TrackerSample>(fl::leftAnkle).valid = false;
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 1.0), Quat::Identity()};
        for (int f = 1; f < 40; ++f)
            h.run(f, 100.0);
        QVERIFY((h.out<Vec3>(fl::leftFoot) - (stance + Vec3(0, 0, 1.0))).norm() < 1e-9);
        QCOMPARE(h.out<Scalar>(fl::leftPlanted), 1.0);
    }

    // Without sensors -- unconnected (the default sample), invalid, or valid but not
    // finite -- the ankles and planted flags are exactly the planting rule's as the
    // node had it before sensors, on a waist that turns and walks; the foot frames'
    // headings hold while the pelvis turns in place and turn after a step.
    void withoutSensorsTheRuleIsUnchanged_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("unconnected") << 0;
        QTest::newRow("invalid") << 1;
        QTest::newRow("NaN position, valid") << 2;
        QTest::newRow("NaN rotation, valid") << 3;
        QTest::newRow("infinite position, valid") << 4;
        QTest::newRow("zero quaternion, valid") << 5;
    }

    void withoutSensorsTheRuleIsUnchanged()
    {
        QFETCH(int, kind);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        Harness h(r_, "body.foot_lock");
        body::BodyDimensions b;
        b.stanceOffset[0] = Vec3(0.02, 0.0, 0.12);
        b.stanceOffset[1] = Vec3(-0.03, 0.0, -0.10);
        h.in<body::BodyDimensions>(fl::body) = b;
        TrackerSample bad;   // kind 0: the default, as an unconnected input gets
        if (kind == 1)
            bad = sample(Vec3(0.3, 0.1, 0.2), euler(10, 20, 30), false);
        else if (kind == 2)
            bad = sample(Vec3(nan, 0.1, 0.2), Quat::Identity());
        else if (kind == 3)
            bad = sample(Vec3(0.3, 0.1, 0.2), Quat(nan, 0, 0, 0));
        else if (kind == 4)
            bad = sample(Vec3(0.3, std::numeric_limits<double>::infinity(), 0.2), Quat::Identity());
        else if (kind == 5)
            bad = sample(Vec3(0.3, 0.1, 0.2), Quat(0, 0, 0, 0));
        h.in<TrackerSample>(fl::leftAnkle) = bad;
        h.in<TrackerSample>(fl::rightAnkle) = bad;
        OldFootLock ref;
        int landings = 0;
        std::array<double, 2> wasPlanted{1, 1};
        for (int f = 0; f < 500; ++f) {
            const Transform w = waistAt(f);
            h.in<Transform>(fl::waist) = w;
            h.run(f, 100.0);
            ref.run(w, b, 0.01);
            const double pelvisHeading = body::eulerYXZFromQuat(w.rotation).ry / kDeg;
            if (f == 160)   // turned in place: the pelvis heading is 70 deg
                QVERIFY(std::abs(pelvisHeading - 70) < 1e-6);
            for (int s = 0; s < 2; ++s) {
                const Vec3& foot = h.out<Vec3>(fl::leftFoot + s);
                QVERIFY(foot.allFinite());
                QVERIFY2(foot == ref.planted[size_t(s)], qPrintable(QString("frame %1 side %2").arg(f).arg(s)));   // bitwise
                QCOMPARE(h.out<Scalar>(fl::leftPlanted + s), ref.plantedFlag[size_t(s)]);
                const Transform& frame = h.out<Transform>(fl::leftFrame + s);
                QVERIFY(frame.position == foot);
                QVERIFY(frame.rotation.coeffs().allFinite());
                QVERIFY(std::abs((frame.rotation * Vec3::UnitY()).y() - 1.0) < 1e-12);   // a heading: +y up
                const double heading = body::eulerYXZFromQuat(frame.rotation).ry / kDeg;
                if (f < 150)   // standing, then turning 70 deg in place: no step, the heading stays
                    QVERIFY2(std::abs(heading) < 1e-9, qPrintable(QString("frame %1: %2 deg").arg(f).arg(heading)));
                const double planted = h.out<Scalar>(fl::leftPlanted + s);
                if (planted == 1.0 && wasPlanted[size_t(s)] == 0.0) {   // a step lands: the pelvis heading now
                    QVERIFY2(std::abs(heading - pelvisHeading) < 1e-9,
                             qPrintable(QString("frame %1: %2 vs %3 deg").arg(f).arg(heading).arg(pelvisHeading)));
                    ++landings;
                }
                wasPlanted[size_t(s)] = planted;
            }
        }
        QVERIFY2(landings >= 2, qPrintable(QString::number(landings)));
        // The last landing set each foot's heading to the pelvis heading of that
        // moment (between 30 and 70 deg: turning back while walking).
        for (int s = 0; s < 2; ++s) {
            const double heading = body::eulerYXZFromQuat(h.out<Transform>(fl::leftFrame + s).rotation).ry / kDeg;
            QVERIFY2(heading > 29 && heading < 71, qPrintable(QString::number(heading)));
        }
        const bool poisoned = kind >= 2;
        QCOMPARE(h.node().problem() != nullptr, poisoned);
    }

    // A NaN in the middle of a sensed run: that frame counts as a dropout (the last
    // sensed ankle held), and the outputs stay finite.
    void nanSampleMidRunIsADropout()
    {
        Harness h(r_, "body.foot_lock");
        h.in<body::BodyDimensions>(fl::body) = body::BodyDimensions{};
        h.in<Transform>(fl::waist) = Transform{Vec3(0, 0.92, 0), Quat::Identity()};
        h.in<TrackerSample>(fl::leftAnkle) = sample(Vec3(0.1, 0.08, 0.02), yaw(20));
        h.run(0, 60.0);
        const Vec3 p0 = h.out<Vec3>(fl::leftFoot);
        h.in<TrackerSample>(fl::leftAnkle) = sample(Vec3(0.1, std::nan(""), 0.02), yaw(20));
        h.run(1, 60.0);
        QCOMPARE(h.out<Vec3>(fl::leftFoot), p0);
        QVERIFY(h.out<Transform>(fl::leftFrame).rotation.coeffs().allFinite());
        QVERIFY(h.node().problem() != nullptr);
        h.in<TrackerSample>(fl::leftAnkle) = sample(Vec3(0.1, 0.08, 0.02), yaw(20));
        h.run(2, 60.0);
        QVERIFY(h.node().problem() == nullptr);
        QVERIFY((h.out<Vec3>(fl::leftFoot) - p0).norm() < 1e-12);
    }

    // body.pole_swivel, foot_heading = frame: the knee lies in the plane through the
    // leg axis that contains w * the frame's +z + (1 - w) * the pelvis's forward axis
    // -- the frame's full axis (a pitched foot is not made horizontal).
    void poleFromTheFootFrame_data()
    {
        QTest::addColumn<double>("weight");
        QTest::addColumn<double>("pitch");
        QTest::newRow("w 1") << 1.0 << 0.0;
        QTest::newRow("w 0.5") << 0.5 << 0.0;
        QTest::newRow("w 1, toe down 25 deg") << 1.0 << 25.0;
    }

    void poleFromTheFootFrame()
    {
        QFETCH(double, weight);
        QFETCH(double, pitch);
        using I = nodes::SwivelIn;
        body::BodyDimensions b;
        b.calibrationSwivel = {20, 20, 4, -6};
        const Transform waist{Vec3(0, 0.90, 0), Quat::Identity()};
        const Vec3 hipL = waist.apply(b.limbRoot_ls(body::Limb::LeftLeg));
        const Vec3 hipR = waist.apply(b.limbRoot_ls(body::Limb::RightLeg));
        const Vec3 ankleL = hipL + Vec3(0.02, -0.78, 0.06), ankleR = hipR + Vec3(-0.01, -0.79, -0.04);
        // The left foot turned 30 deg outward (left), pitched toe down; the right foot
        // turned 30 deg to the right.
        const Quat left = yaw(30) * Quat(Eigen::AngleAxisd(pitch * kDeg, Vec3::UnitX()));
        const Quat right = yaw(-30);
        auto run = [&](const QString& heading) {
            auto h = std::make_unique<Harness>(r_, "body.pole_swivel",
                                               QVariantMap{{"foot_heading", heading}, {"foot_weight", weight}});
            if (!h->configured())
                return std::unique_ptr<Harness>();
            h->in<body::BodyDimensions>(I::body) = b;
            h->in<Transform>(I::waist) = waist;
            h->in<Transform>(I::shoulder) = Transform{Vec3(0, 1.35, 0), Quat::Identity()};
            h->in<Vec3>(I::leftHand) = Vec3(0.1, 1.0, 0.3);
            h->in<Vec3>(I::rightHand) = Vec3(-0.1, 1.0, 0.3);
            h->in<Vec3>(I::leftFoot) = ankleL;
            h->in<Vec3>(I::rightFoot) = ankleR;
            h->in<Transform>(I::leftFootFrame) = Transform{ankleL, left};
            h->in<Transform>(I::rightFootFrame) = Transform{ankleR, right};
            h->run(0);
            return h;
        };
        const auto frame = run("frame");
        const auto memory = run("memory");
        QVERIFY(frame && memory);
        const Vec3 pelvis = Vec3::UnitZ();
        for (int s = 0; s < 2; ++s) {
            const body::Limb limb = s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg;
            const Vec3 root = s == 0 ? hipL : hipR, end = s == 0 ? ankleL : ankleR;
            const Vec3 foot = (s == 0 ? left : right) * Vec3::UnitZ();
            if (s == 0 && pitch > 0)
                QVERIFY(foot.y() < -0.4);   // the full axis, pointing down
            const Vec3 pole = weight * foot + (1 - weight) * pelvis;
            // Geometry: a knee pushed from the axis's midpoint toward the pole.
            const Vec3 axis = (end - root).normalized();
            const Vec3 toward = (pole - pole.dot(axis) * axis).normalized();
            const Vec3 knee = 0.5 * (root + end) + 0.1 * toward;
            const body::SwivelReference ref = body::swivelReference(limb);
            const double phi = body::swivelAngle(root, knee, end, waist.rotation * ref.primary_ls,
                                                 waist.rotation * ref.fallback_ls, ref.sign) / kDeg;
            const double want = std::remainder(phi - b.calibrationSwivel[size_t(limb)], 360.0);
            const double got = frame->out<Scalar>(nodes::SwivelOut::leftArm + int(limb));
            QVERIFY2(std::abs(got - want) < 1e-9, qPrintable(QString("%1: %2 vs %3").arg(s).arg(got).arg(want)));
            // ... and poleSwivelAngle agrees.
            double phi2 = 0;
            QVERIFY(body::poleSwivelAngle(limb, root, end, pole, waist.rotation, &phi2));
            QVERIFY(std::abs(phi2 / kDeg - phi) < 1e-9);
            // The memory heading (the pelvis's, straight ahead) is another plane: the
            // foot's 30 deg turn moves the knee by several degrees.
            const double mem = memory->out<Scalar>(nodes::SwivelOut::leftArm + int(limb));
            QVERIFY2(std::abs(got - mem) > 3 * weight, qPrintable(QString("%1 vs %2").arg(got).arg(mem)));
            // Turned outward on both sides: the knee swivels outward (positive).
            if (pitch == 0)
                QVERIFY2(got > mem, qPrintable(QString("%1 vs %2").arg(got).arg(mem)));
        }
        // The arms do not read the frames.
        QCOMPARE(frame->out<Scalar>(nodes::SwivelOut::leftArm), memory->out<Scalar>(nodes::SwivelOut::leftArm));
    }

    // body.pole_swivel memory mode, max_foot_turn: a planted foot keeps its heading
    // while the pelvis turns, but never farther than the bound from the pelvis's.
    void poleMemoryHeadingBound()
    {
        using I = nodes::SwivelIn;
        body::BodyDimensions b;
        for (const double bound : {180.0, 30.0}) {
            Harness h(r_, "body.pole_swivel", QVariantMap{{"foot_weight", 1.0}, {"max_foot_turn", bound}});
            QVERIFY(h.configured());
            h.in<body::BodyDimensions>(I::body) = b;
            h.in<Transform>(I::shoulder) = Transform{Vec3(0, 1.35, 0), Quat::Identity()};
            const Vec3 ankleL(0.12, 0.08, 0.05), ankleR(-0.12, 0.08, 0.02);   // planted: never move
            h.in<Vec3>(I::leftFoot) = ankleL;
            h.in<Vec3>(I::rightFoot) = ankleR;
            Transform waist{Vec3(0, 0.90, 0), Quat::Identity()};
            h.in<Transform>(I::waist) = waist;
            h.run(0);
            waist.rotation = yaw(60);   // the pelvis turns 60 deg left over the planted feet
            h.in<Transform>(I::waist) = waist;
            h.run(1);
            const Vec3 pelvis = waist.rotation * Vec3::UnitZ();
            // Unbounded: the feet still point where they did (+z); bounded: 30 deg from the pelvis.
            const Vec3 heading = bound >= 180 ? Vec3(Vec3::UnitZ()) : Vec3(yaw(-30) * pelvis);
            const body::Limb limb = body::Limb::LeftLeg;
            double phi = 0;
            QVERIFY(body::poleSwivelAngle(limb, waist.apply(b.limbRoot_ls(limb)), ankleL, heading, waist.rotation, &phi));
            const double want = std::remainder(phi / kDeg - b.calibrationSwivel[size_t(limb)], 360.0);
            const double got = h.out<Scalar>(nodes::SwivelOut::leftLeg);
            QVERIFY2(std::abs(got - want) < 1e-9, qPrintable(QString("bound %1: %2 vs %3").arg(bound).arg(got).arg(want)));
        }
    }

    // zero = first_frame: every limb's UA is 0 on frame 0 and afterwards the rule's
    // phi minus its phi on frame 0 (the zero = body output shifted by its frame-0
    // value), whatever the body's calibration swivel.
    void zeroOnTheFirstFrame()
    {
        using I = nodes::SwivelIn;
        body::BodyDimensions b;
        b.calibrationSwivel = {25, -15, 8, -12};
        auto make = [&](const QString& zero) {
            auto h = std::make_unique<Harness>(r_, "body.pole_swivel", QVariantMap{{"zero", zero}, {"foot_heading", "frame"}});
            h->in<body::BodyDimensions>(I::body) = b;
            return h;
        };
        const auto first = make("first_frame"), body = make("body");
        QVERIFY(first->configured() && body->configured());
        std::array<double, 4> base{};
        for (int f = 0; f < 30; ++f) {
            const double t = f / 60.0;
            const Transform waist{Vec3(0, 0.9, 0), yaw(10 * t)};
            const Transform chest{Vec3(0, 1.35, 0), yaw(30 * t)};
            for (Harness* h : {first.get(), body.get()}) {
                h->in<Transform>(I::waist) = waist;
                h->in<Transform>(I::shoulder) = chest;
                h->in<Vec3>(I::leftHand) = Vec3(0.1 + 0.8 * t, 1.0 + 0.6 * t, 0.3);
                h->in<Vec3>(I::rightHand) = Vec3(-0.1, 1.0 - 0.2 * t, 0.35);
                h->in<Vec3>(I::leftFoot) = Vec3(0.12, 0.08, 0.1);
                h->in<Vec3>(I::rightFoot) = Vec3(-0.1, 0.08, -0.1);
                h->in<Transform>(I::leftFootFrame) = Transform{Vec3(0.12, 0.08, 0.1), yaw(20 + 30 * t)};
                h->in<Transform>(I::rightFootFrame) = Transform{Vec3(-0.1, 0.08, -0.1), yaw(-10)};
                h->run(f);
            }
            for (int l = 0; l < 4; ++l) {
                const double got = first->out<Scalar>(nodes::SwivelOut::leftArm + l);
                const double ref = body->out<Scalar>(nodes::SwivelOut::leftArm + l);
                if (f == 0) {
                    QCOMPARE(got, 0.0);
                    QVERIFY(std::abs(ref) > 0.5);   // the body's zero is another one
                    base[size_t(l)] = ref;
                } else {
                    QVERIFY2(std::abs(got - std::remainder(ref - base[size_t(l)], 360.0)) < 1e-9,
                             qPrintable(QString("frame %1 limb %2: %3 vs %4").arg(f).arg(l).arg(got).arg(ref - base[size_t(l)])));
                }
            }
        }
        // It moved: frame 29 is not frame 0 on the arms and the left knee.
        QVERIFY2(std::abs(first->out<Scalar>(nodes::SwivelOut::leftArm)) > 1.0,
                 qPrintable(QString::number(first->out<Scalar>(nodes::SwivelOut::leftArm))));
        QVERIFY2(std::abs(first->out<Scalar>(nodes::SwivelOut::leftLeg)) > 1.0,
                 qPrintable(QString::number(first->out<Scalar>(nodes::SwivelOut::leftLeg))));
    }
};

QTEST_GUILESS_MAIN(TestFootSensors)
#include "tst_foot_sensors.moc"
