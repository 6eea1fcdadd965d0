// body/: the skeleton definition, the swivel (UA) definition and its signs, and the
// two-bone IK: FK(IK(x)) = x, limits, degenerate cases, bone frames.
#include "body/skeleton.h"
#include "body/swivel.h"
#include "body/two_bone_ik.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <random>
#include <utility>

using namespace kg;
using namespace kg::body;

Q_DECLARE_METATYPE(kg::Vec3)

namespace {

double wrapPi(double a) { return std::remainder(a, 2.0 * M_PI); }

TwoBoneIkJob armJob(const Vec3& root, const Vec3& target, double swivel)
{
    const SwivelReference ref = swivelReference(Limb::LeftArm);
    TwoBoneIkJob job;
    job.root_ws = root;
    job.target_ws = target;
    job.upperLength = 0.29;
    job.lowerLength = 0.27;
    job.primary_ws = ref.primary_ls;
    job.fallback_ws = ref.fallback_ls;
    job.sign = ref.sign;
    job.swivel = swivel;
    return job;
}

} // namespace

class TestBody : public QObject {
    Q_OBJECT

private slots:
    void skeletonDefinitionIsATree()
    {
        QCOMPARE(parentOf(Joint::Waist), Joint::Count);
        for (int i = 1; i < kJointCount; ++i) {
            QVERIFY(idx(parentOf(Joint(i))) < i);   // parents come first: one pass of FK suffices
            Joint back;
            QVERIFY(jointFromName(jointName(Joint(i)), &back));
            QCOMPARE(back, Joint(i));
        }
        for (Limb l : {Limb::LeftArm, Limb::RightArm, Limb::LeftLeg, Limb::RightLeg}) {
            const LimbJoints j = limbJoints(l);
            QCOMPARE(parentOf(j.mid), j.root);
            QCOMPARE(parentOf(j.end), j.mid);
        }
    }

    void restPoseMatchesDimensions()
    {
        BodyDimensions d;
        d.thigh = {0.45, 0.43};
        const Pose p = restPose(d, Transform{Vec3(0, 1.0, 0), Quat::Identity()});
        QCOMPARE(p.jointCount, kJointCount);
        auto at = [&](Joint j) { return p.joints[size_t(idx(j))].position; };
        QVERIFY(std::abs((at(Joint::LeftKnee) - at(Joint::LeftHip)).norm() - 0.45) < 1e-12);
        QVERIFY(std::abs((at(Joint::RightKnee) - at(Joint::RightHip)).norm() - 0.43) < 1e-12);
        QVERIFY(at(Joint::LeftShoulder).x() > 0 && at(Joint::RightShoulder).x() < 0);   // +x is the left
        QVERIFY(at(Joint::Head).y() > at(Joint::Chest).y());
        QVERIFY(at(Joint::LeftAnkle).y() < at(Joint::LeftKnee).y());
    }

    void dimensionsJsonRoundTripAndErrors()
    {
        BodyDimensions d;
        d.upperArm = {0.31, 0.32};
        d.grip = {0.1, 0.3};
        BodyDimensions back;
        QString why;
        QVERIFY(BodyDimensions::fromJson(d.toJson(), &back, &why));
        QCOMPARE(back.upperArm[1], 0.32);
        QCOMPARE(back.grip[1], 0.3);
        QVERIFY(!BodyDimensions::fromJson(QJsonObject{{"thigh", 0.4}}, &back, &why));
        QVERIFY2(why.startsWith("$.thigh"), qPrintable(why));
        QVERIFY(!BodyDimensions::fromJson(QJsonObject{{"tool_length", -1}}, &back, &why));
        QVERIFY(why.contains("tool_length"));
    }

    // Body files before the _ps suffix named two keys "left_hip_ws" and "chest_ws":
    // such a file loads to the same dimensions; both names of one key are refused.
    void dimensionsJsonReadsTheOldKeyNames()
    {
        QFile f(QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.body.json"));
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
        const QJsonObject current = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(current.contains("left_hip_ps") && current.contains("chest_ps"));
        QVERIFY(!current.contains("left_hip_ws") && !current.contains("chest_ws"));

        QJsonObject old = current;
        old.remove("left_hip_ps");
        old.remove("chest_ps");
        old.insert("left_hip_ws", current.value("left_hip_ps"));
        old.insert("chest_ws", current.value("chest_ps"));

        BodyDimensions a, b;
        QString why;
        QVERIFY2(BodyDimensions::fromJson(current, &a, &why), qPrintable(why));
        QVERIFY2(BodyDimensions::fromJson(old, &b, &why), qPrintable(why));
        QVERIFY(a.leftHip_ps != BodyDimensions{}.leftHip_ps);
        QVERIFY(a.chest_ps != BodyDimensions{}.chest_ps);
        QCOMPARE(b.leftHip_ps, a.leftHip_ps);
        QCOMPARE(b.chest_ps, a.chest_ps);
        QCOMPARE(b.toJson(), a.toJson());   // every field
        QCOMPARE(b.toJson().keys(), current.keys());   // written back with the new names
        QVERIFY(!b.toJson().contains("left_hip_ws") && !b.toJson().contains("chest_ws"));

        for (const auto& [key, oldKey] : {std::pair{"left_hip_ps", "left_hip_ws"}, std::pair{"chest_ps", "chest_ws"}}) {
            QJsonObject both = current;
            both.insert(oldKey, current.value(key));
            BodyDimensions c;
            QVERIFY(!BodyDimensions::fromJson(both, &c, &why));
            QVERIFY2(why.contains(QLatin1String(key)) && why.contains(QLatin1String(oldKey)), qPrintable(why));
        }
    }

    // Outward (away from the midline) is a positive swivel on every limb.
    void outwardIsPositiveOnEveryLimb_data()
    {
        QTest::addColumn<int>("limb");
        QTest::newRow("left arm") << int(Limb::LeftArm);
        QTest::newRow("right arm") << int(Limb::RightArm);
        QTest::newRow("left leg") << int(Limb::LeftLeg);
        QTest::newRow("right leg") << int(Limb::RightLeg);
    }

    void outwardIsPositiveOnEveryLimb()
    {
        QFETCH(int, limb);
        const Limb l = Limb(limb);
        const SwivelReference ref = swivelReference(l);
        const double outward = sideOf(l) == Side::Left ? 1.0 : -1.0;   // world x of "away from midline"
        const Vec3 root = isArm(l) ? Vec3(0.18 * outward, 1.45, 0) : Vec3(0.09 * outward, 0.95, 0);
        // Arms: hands forward on a tool; legs: feet below the hips.
        const Vec3 end = isArm(l) ? root + Vec3(-0.1 * outward, -0.3, 0.35) : root + Vec3(0, -0.85, 0.02);
        const Vec3 axis = (end - root).normalized();
        Vec3 out = Vec3(outward, 0, 0);
        out = (out - out.dot(axis) * axis).normalized();
        const Vec3 mid = root + 0.5 * (end - root) + 0.1 * out;
        const double phi = swivelAngle(root, mid, end, ref.primary_ls, ref.fallback_ls, ref.sign);
        QVERIFY2(phi > 0.5 && phi < M_PI - 0.5, qPrintable(QString::number(phi * 180 / M_PI)));
        const Vec3 midIn = root + 0.5 * (end - root) - 0.1 * out;
        QVERIFY(swivelAngle(root, midIn, end, ref.primary_ls, ref.fallback_ls, ref.sign) < -0.5);
    }

    void fkOfIkReproducesTargetsAndSwivel()
    {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-1, 1), sw(-M_PI + 0.01, M_PI - 0.01);
        int tested = 0;
        for (int i = 0; i < 2000; ++i) {
            const Vec3 root(u(rng), 1.4 + u(rng) * 0.1, u(rng));
            Vec3 dir(u(rng), u(rng), u(rng));
            if (dir.norm() < 0.1)
                continue;
            dir.normalize();
            const double dist = 0.2 + 0.35 * (u(rng) + 1.0) * 0.5;   // 0.2 .. 0.55 < 0.56 (reachable)
            const double swivel = sw(rng);
            TwoBoneIkJob job = armJob(root, root + dist * dir, swivel);
            Vec3 mid, end;
            bool reached = false;
            job.mid_ws = &mid;
            job.end_ws = &end;
            job.reached = &reached;
            QVERIFY(job.Run());
            QVERIFY(reached);
            QVERIFY((end - job.target_ws).norm() < 1e-12);
            QVERIFY(std::abs((mid - root).norm() - 0.29) < 1e-12);
            QVERIFY(std::abs((end - mid).norm() - 0.27) < 1e-12);
            const double back = swivelAngle(root, mid, end, job.primary_ws, job.fallback_ws, job.sign);
            QVERIFY2(std::abs(wrapPi(back - swivel)) < 1e-9, qPrintable(QString("%1 vs %2").arg(back).arg(swivel)));
            ++tested;
        }
        QVERIFY(tested > 1500);
    }

    void unreachableTargetsAreClampedAndFlagged()
    {
        const Vec3 root(0, 1.4, 0);
        Vec3 mid, end;
        bool reached = true;
        TwoBoneIkJob far = armJob(root, root + Vec3(0, 0, 2.0), 0.3);
        far.mid_ws = &mid;
        far.end_ws = &end;
        far.reached = &reached;
        QVERIFY(far.Run());
        QVERIFY(!reached);
        QVERIFY((end - (root + Vec3(0, 0, 0.56))).norm() < 1e-12);   // straight, along the target line
        QVERIFY(((mid - root).normalized() - Vec3(0, 0, 1)).norm() < 1e-6);
        // Too close: folded only down to minInterior.
        TwoBoneIkJob near = armJob(root, root + Vec3(0, -0.02, 0.01), 0.0);
        near.minInterior = 30.0 * M_PI / 180.0;
        near.mid_ws = &mid;
        near.end_ws = &end;
        near.reached = &reached;
        QVERIFY(near.Run());
        QVERIFY(!reached);
        const double interior = std::acos((root - mid).normalized().dot((end - mid).normalized()));
        QVERIFY(std::abs(interior - near.minInterior) < 1e-9);
    }

    void neverBendsBackwardsOrHyperextends()
    {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int i = 0; i < 500; ++i) {
            const Vec3 root = Vec3::Zero();
            const Vec3 target(u(rng), u(rng), u(rng));
            const double swivel = u(rng) * M_PI;
            TwoBoneIkJob job = armJob(root, target, swivel);
            Vec3 mid, end, hinge, axis;
            job.mid_ws = &mid;
            job.end_ws = &end;
            job.hinge_ws = &hinge;
            job.axis_ws = &axis;
            QVERIFY(job.Run());
            const Vec3 u1 = mid - root, u2 = end - mid;
            const double interior = std::acos(std::clamp((-u1).normalized().dot(u2.normalized()), -1.0, 1.0));
            QVERIFY(interior >= job.minInterior - 1e-9);
            QVERIFY(interior <= M_PI + 1e-12);
            // The limb folds about the reported hinge, always the same way round.
            if (u1.cross(u2).norm() > 1e-9)
                QVERIFY(u1.cross(u2).normalized().dot(hinge) < -0.999 || u1.cross(u2).normalized().dot(hinge) > 0.999);
            QVERIFY(u1.cross(u2).dot(hinge) >= -1e-12);
        }
    }

    void targetOnTheRootUsesThePreviousAxis()
    {
        const Vec3 root(0, 1.4, 0);
        Vec3 endA, endB, midA, midB;
        TwoBoneIkJob a = armJob(root, root + Vec3(0, -1e-4, 1e-4), 0.2);
        a.previousAxis_ws = Vec3(0, -1, 1).normalized();
        a.end_ws = &endA;
        a.mid_ws = &midA;
        QVERIFY(a.Run());
        TwoBoneIkJob b = armJob(root, root, 0.2);
        b.previousAxis_ws = Vec3(0, -1, 1).normalized();
        b.end_ws = &endB;
        b.mid_ws = &midB;
        QVERIFY(b.Run());
        QVERIFY((endA - endB).norm() < 1e-3);   // no jump as the target reaches the root
        QVERIFY((midA - midB).norm() < 1e-3);
    }

    // Limb axes swept through the poles of their primary reference (an arm from
    // hanging, forward, to overhead; sideways; a leg from down to forward and back):
    // the mid joint moves continuously.
    void referenceParallelToTheAxisHasNoJump_data()
    {
        QTest::addColumn<int>("limb");
        QTest::addColumn<Vec3>("plane");   // the sweep turns "down" towards this direction
        QTest::addColumn<double>("from");  // degrees from straight down
        QTest::addColumn<double>("to");
        QTest::newRow("arm down-forward-overhead") << int(Limb::LeftArm) << Vec3(0, 0, 1) << 0.0 << 190.0;
        QTest::newRow("arm down-sideways-overhead") << int(Limb::LeftArm) << Vec3(1, 0, 0) << 0.0 << 190.0;
        QTest::newRow("right arm across the body") << int(Limb::RightArm) << Vec3(1, 0, 0) << 0.0 << 120.0;
        // Up to 10 deg past the primary's pole (horizontal): further on is the
        // singular side (swivel.h), a kick past horizontal.
        QTest::newRow("leg down-forward-horizontal") << int(Limb::LeftLeg) << Vec3(0, 0, 1) << 0.0 << 100.0;
        QTest::newRow("leg down-back-horizontal") << int(Limb::RightLeg) << Vec3(0, 0, -1) << 0.0 << 100.0;
        QTest::newRow("leg down-sideways") << int(Limb::LeftLeg) << Vec3(1, 0, 0) << -30.0 << 100.0;
    }

    void referenceParallelToTheAxisHasNoJump()
    {
        QFETCH(int, limb);
        QFETCH(Vec3, plane);
        QFETCH(double, from);
        QFETCH(double, to);
        const SwivelReference ref = swivelReference(Limb(limb));
        const Vec3 root(0.18, 1.0, 0);
        Vec3 previous;
        double worst = 0;
        const int steps = 3000;
        for (int i = 0; i <= steps; ++i) {
            const double angle = (from + (to - from) * i / steps) * M_PI / 180.0;
            const Vec3 target = root + 0.45 * (std::cos(angle) * Vec3(0, -1, 0) + std::sin(angle) * plane);
            TwoBoneIkJob job = armJob(root, target, 0.4);
            job.primary_ws = ref.primary_ls;
            job.fallback_ws = ref.fallback_ls;
            job.sign = ref.sign;
            Vec3 mid;
            job.mid_ws = &mid;
            QVERIFY(job.Run());
            if (i > 0)
                worst = std::max(worst, (mid - previous).norm());
            previous = mid;
        }
        // The target moves 0.45 m * step angle (<= 1.1 mm) a step; the elbow (0.29 m
        // from the root) may turn faster in the blend band, but never jump.
        QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
    }

    void boneRotationMapsRestToCurrent()
    {
        const Vec3 dir = Vec3(0.3, -0.8, 0.5).normalized();
        Vec3 hinge = Vec3(1, 0, 0);
        hinge = (hinge - hinge.dot(dir) * dir).normalized();
        const Quat q = boneRotation(dir, hinge, Vec3(-1, 0, 0));
        QVERIFY((q * Vec3(0, -1, 0)).isApprox(dir, 1e-12));
        QVERIFY((q * Vec3(-1, 0, 0)).isApprox(hinge, 1e-12));
        QVERIFY(boneRotation(Vec3(0, -1, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)).isApprox(Quat::Identity(), 1e-12));
    }

    void invalidJobsAreRefused()
    {
        TwoBoneIkJob job = armJob(Vec3::Zero(), Vec3(0, -0.3, 0), 0);
        Vec3 mid(7, 7, 7);
        job.mid_ws = &mid;
        job.upperLength = 0;
        QVERIFY(!job.Run());
        QCOMPARE(mid, Vec3(7, 7, 7));   // outputs untouched
        job.upperLength = 0.3;
        job.target_ws = Vec3(std::nan(""), 0, 0);
        QVERIFY(!job.Validate());
        job.target_ws = Vec3(0, -0.3, 0);
        job.sign = 0.5;
        QVERIFY(!job.Validate());
    }
};

QTEST_GUILESS_MAIN(TestBody)
#include "tst_body.moc"
