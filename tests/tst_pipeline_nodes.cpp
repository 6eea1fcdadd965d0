// The paper's pipeline nodes, each alone in a harness: yaw state machine
// thresholds, hysteresis and travel; regression up-vector transitions (A1, A2, B,
// the 5-frame and the ms blend, no jump at a switch); segment hold on bad samples;
// grip; foot lock and re-planting; IK node; pose assembler; render channel; take
// player; the triple buffer across threads.
#include "body/euler.h"
#include "body/regression.h"
#include "body/swivel.h"
#include "take/take.h"
#include "graph/triple_buffer.h"
#include "nodes/body/pose_channel.h"
#include "nodes/body/view_frame.h"
#include "nodes/builtin_library.h"
#include "support/node_harness.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <thread>

using namespace kg;
using kg::test::Harness;

namespace {
constexpr double kDeg = M_PI / 180.0;
Transform yawed(double deg, Vec3 p = Vec3(0, 1.4, 0)) { return Transform{p, body::quatFromEulerYXZ({0, deg * kDeg, 0})}; }
State state(int v, const char* label)
{
    State s;
    s.value = v;
    s.setLabel(label);
    return s;
}
} // namespace

class TestPipelineNodes : public QObject {
    Q_OBJECT
    NodeRegistry r_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(r_); }

    void yawStateThresholdsHysteresisAndTravel()
    {
        Harness h(r_, "body.yaw_state", {{"threshold", 30.0}, {"hysteresis", 2.0}});
        // The calibration heading is 100 deg absolute: states are relative to it.
        std::vector<double> yaws;
        for (int i = 0; i <= 60; ++i) yaws.push_back(i);          // 0 -> 60 (left)
        for (int i = 60; i >= -60; --i) yaws.push_back(i);        // back through front to the right
        for (int i = -60; i <= 0; ++i) yaws.push_back(i);
        int f = 0;
        QStringList seen;
        for (double y : yaws) {
            h.in<Transform>(0) = yawed(100 + y);
            h.run(f++, 60.0);
            const State& s = h.out<State>(0);
            const QString label = s.label.data();
            QVERIFY(std::abs(h.out<Scalar>(1) - y) < 1e-9);
            if (y > 32.0 + 1e-9 && y <= 60 && label != "left" && seen.last() != "left")
                QFAIL(qPrintable(QString("yaw %1 should be left, is %2").arg(y).arg(label)));
            if (std::abs(y) < 28.0)
                QCOMPARE(label, QString("front"));
            if (y < -32.0)
                QCOMPARE(label, QString("right"));
            if (seen.isEmpty() || seen.last() != label)
                seen << label;
            if (f > 10 && f < 55)
                QCOMPARE(h.out<Scalar>(2), 1.0);   // moving away from front: toward the side
            if (f > 70 && f < 115 && y > 5)
                QCOMPARE(h.out<Scalar>(2), 2.0);   // coming back: toward the front
        }
        QCOMPARE(seen, (QStringList{"front", "left", "front", "right", "front"}));
        // Inside the hysteresis band a state does not flicker.
        Harness n(r_, "body.yaw_state");
        n.in<Transform>(0) = yawed(0);
        n.run(0);
        int switches = 0;
        QString last = "front";
        for (int i = 1; i < 200; ++i) {
            n.in<Transform>(0) = yawed(i < 20 ? 2.0 * i : 31.0 + ((i % 2) ? 1.5 : -1.5));   // jitter at 31 +- 1.5
            n.run(i);
            const QString label = n.out<State>(0).label.data();
            if (label != last)
                ++switches;
            last = label;
        }
        QVERIFY2(switches <= 1, qPrintable(QString::number(switches)));
    }

    void regressionBlendsEverySwitchWithoutAJump_data()
    {
        QTest::addColumn<QString>("mode");
        QTest::addColumn<int>("windowFrames");   // at 120 Hz
        QTest::newRow("5 frames") << "frames" << 5;
        QTest::newRow("100 ms") << "ms" << 12;
    }

    void regressionBlendsEverySwitchWithoutAJump()
    {
        QFETCH(QString, mode);
        QFETCH(int, windowFrames);
        Harness h(r_, "body.regression_swivel", {{"source", "paper"}, {"blend", mode}, {"blend_frames", 5}, {"blend_ms", 100.0}});
        const body::RegressionSet paper = body::paperTable3();
        h.in<State>(2) = state(0, "front");
        h.in<Transform>(5) = Transform{Vec3(0, 1.0, 0), Quat::Identity()};
        h.in<Transform>(6) = Transform{Vec3(0, 1.0, 0.4), Quat::Identity()};
        // Timeline: front (A) -> right toward side (A1) -> right toward front -> front (A2)
        // -> left, then straight to right inside one window (B).
        struct Step { const char* label; int value; int travel; double yaw; int frames; };
        // The shoulder yaw is held still, so every change of the output comes from a
        // formula switch and its blend.
        const Step steps[] = {{"front", 0, 0, -35, 20}, {"right", 2, 1, -35, 20}, {"right", 2, 2, -35, 20},
                              {"front", 0, 2, -35, 20}, {"left", 1, 1, -35, 2}, {"front", 0, 1, -35, 1},
                              {"right", 2, 1, -35, 30}};
        // (Relative to calibration the yaw is 0 throughout: formulas differ by their
        // constants, which is what the switches test.)
        int f = 0;
        double previous = 0;
        double worstJump = 0, worstOffset = 0;
        int switches = 0;
        for (const Step& s : steps) {
            for (int k = 0; k < s.frames; ++k, ++f) {
                h.in<State>(0) = state(s.value, s.label);
                h.in<Scalar>(1) = s.travel;
                h.in<Transform>(4) = yawed(s.yaw, Vec3(0, 1.4, 0));
                h.run(f, 120.0);
                const double ua = h.out<Scalar>(0);
                // The formula value the output settles to.
                bool mirrored = false;
                const body::Formula* fm = paper.find(body::Limb::LeftArm, s.label, body::Travel(s.travel), &mirrored);
                QVERIFY(fm);
                std::array<Transform, 3> segs{yawed(s.yaw), h.in<Transform>(5), h.in<Transform>(6)};
                // The node calibrates on the first frame.
                std::array<Transform, 3> cal{yawed(steps[0].yaw), h.in<Transform>(5), h.in<Transform>(6)};
                const double settled = fm->evaluate(body::channelsOf(segs, &cal));
                if (k == 0 && f > 0) {
                    ++switches;
                    worstOffset = std::max(worstOffset, std::abs(settled - previous));
                    // At a switch the output continues from the last frame: no jump.
                    QVERIFY2(std::abs(ua - previous) < 1e-9 || std::abs(settled - previous) < 1e-9,
                             qPrintable(QString("frame %1: %2 after %3").arg(f).arg(ua).arg(previous)));
                }
                if (k >= windowFrames)
                    QVERIFY2(std::abs(ua - settled) < 1e-9, qPrintable(QString("frame %1 not settled").arg(f)));
                if (f > 0)
                    worstJump = std::max(worstJump, std::abs(ua - previous));
                previous = ua;
            }
        }
        QCOMPARE(switches, 6);
        // The largest change per frame is the largest switch offset spread over the
        // window (the output never jumps by the offset itself).
        QVERIFY(worstOffset > 5.0);   // the switches were real
        QVERIFY2(worstJump <= worstOffset / windowFrames + 1e-9,
                 qPrintable(QString("%1 > %2 / %3").arg(worstJump).arg(worstOffset).arg(windowFrames)));
        QCOMPARE(h.node().problem(), nullptr);
    }

    void regressionReportsAStateWithoutFormula()
    {
        Harness h(r_, "body.regression_swivel");
        h.in<State>(0) = state(7, "backswing");   // the paper set has no golf
        h.in<State>(2) = state(0, "front");
        h.run(0, 60.0);
        QVERIFY(h.node().problem());
        QCOMPARE(h.out<Scalar>(0), 0.0);
    }

    void segmentAppliesOffsetAndHoldsOnBadSamples()
    {
        Harness h(r_, "body.segment", {{"segment", "waist"}});
        body::BodyDimensions b;
        b.waistTrackerToWaist = Transform{Vec3(0, 0, 0.1), Quat::Identity()};
        h.in<body::BodyDimensions>(1) = b;
        TrackerSample s;
        s.valid = true;
        s.pose = yawed(90, Vec3(1, 1, 1));
        h.in<TrackerSample>(0) = s;
        h.run(0);
        QVERIFY(h.out<Transform>(0).position.isApprox(Vec3(1.1, 1, 1), 1e-12));   // +z of a tracker turned left is +x
        QCOMPARE(h.out<Scalar>(1), 1.0);
        s.valid = false;
        s.pose.position = Vec3(9, 9, 9);
        h.in<TrackerSample>(0) = s;
        h.run(1);
        QVERIFY(h.out<Transform>(0).position.isApprox(Vec3(1.1, 1, 1), 1e-12));
        QCOMPARE(h.out<Scalar>(1), 0.0);
        QVERIFY(h.node().problem());
        s.valid = true;
        s.pose.position = Vec3(std::nan(""), 0, 0);
        h.in<TrackerSample>(0) = s;
        h.run(2);
        QVERIFY(h.out<Transform>(0).position.allFinite());
        QVERIFY(QString(h.node().problem()).contains("finite"));
    }

    void gripAndTip()
    {
        Harness h(r_, "body.tool_grip");
        body::BodyDimensions b;
        b.grip = {0.05, 0.25};
        b.toolLength = 1.0;
        h.in<Transform>(0) = Transform{Vec3(0, 1, 0.3), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()))};   // shaft forward
        h.in<body::BodyDimensions>(1) = b;
        h.run();
        QVERIFY(h.out<Vec3>(0).isApprox(Vec3(0, 1, 0.35), 1e-12));
        QVERIFY(h.out<Vec3>(1).isApprox(Vec3(0, 1, 0.55), 1e-12));
        QVERIFY(h.out<Vec3>(2).isApprox(Vec3(0, 1, 1.3), 1e-12));
    }

    // A rear foot planted farther than reach * leg in the stance does not step at
    // once; it steps when the hip gets `margin` farther than in the stance.
    void stretchedStanceStepsOnlyBeyondItsMargin()
    {
        Harness h(r_, "body.foot_lock", {{"step_time", 0.1}, {"margin", 0.03}});
        body::BodyDimensions b;
        const double leg = b.thigh[1] + b.shank[1];
        b.stanceOffset = {Vec3::Zero(), Vec3(0, 0, -0.30)};   // right foot 30 cm behind
        h.in<body::BodyDimensions>(1) = b;
        const Vec3 waist0(0, b.ankleHeight + 0.98 * leg - b.leftHip_ps.y(), 0);
        h.in<Transform>(0) = Transform{waist0, Quat::Identity()};
        h.run(0, 100.0);
        const Vec3 hip = waist0 + Vec3(-b.leftHip_ps.x(), b.leftHip_ps.y(), 0);
        const double d0 = (hip - h.out<Vec3>(1)).norm();
        QVERIFY2(d0 > 0.97 * leg, "the stance stretches the rear leg beyond reach");
        QCOMPARE(h.out<Scalar>(3), 1.0);
        const Vec3 planted = h.out<Vec3>(1);
        // Forward 2 cm: farther from the rear foot, but within the margin: it stays.
        h.in<Transform>(0) = Transform{waist0 + Vec3(0, 0, 0.02), Quat::Identity()};
        for (int f = 1; f < 5; ++f)
            h.run(f, 100.0);
        QCOMPARE(h.out<Vec3>(1), planted);
        QCOMPARE(h.out<Scalar>(3), 1.0);
        // Forward 10 cm: beyond the margin: it steps.
        h.in<Transform>(0) = Transform{waist0 + Vec3(0, 0, 0.10), Quat::Identity()};
        h.run(5, 100.0);
        QCOMPARE(h.out<Scalar>(3), 0.0);
    }

    void regressionInputsAreTheRegressionNodesChannels()
    {
        Harness h(r_, "body.regression_inputs");
        QVERIFY(h.configured());
        const std::array<Transform, 3> calib{Transform{Vec3(0, 1.4, 0), Quat::Identity()},
                                             Transform{Vec3(0, 1.0, 0), Quat::Identity()},
                                             Transform{Vec3(0.1, 1.1, 0.3), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX()))}};
        for (int i = 0; i < 3; ++i)
            h.in<Transform>(i) = calib[size_t(i)];
        h.run(0);
        for (int o = 0; o < 18; ++o)
            QCOMPARE(h.out<Scalar>(o) + 1.0, 1.0);   // relative to the first frame: all zero
        const std::array<Transform, 3> now{Transform{Vec3(0.05, 1.3, 0.1), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY()))},
                                           Transform{Vec3(0, 0.9, 0), Quat(Eigen::AngleAxisd(-0.3, Vec3::UnitY()))},
                                           Transform{Vec3(0.2, 1.5, 0.4), Quat(Eigen::AngleAxisd(1.2, Vec3::UnitX()))}};
        for (int i = 0; i < 3; ++i)
            h.in<Transform>(i) = now[size_t(i)];
        h.run(1);
        const body::ChannelValues expect = body::channelsOf(now, &calib);
        for (int t = 0; t < 3; ++t)
            for (int c = 0; c < 6; ++c)
                QCOMPARE(h.out<Scalar>(t * 6 + c), expect.v[size_t(t)][size_t(c)]);
        QVERIFY(std::abs(h.out<Scalar>(1 * 6 + 1) - (-0.1)) < 1e-12);   // waist_ty: 0.1 m lower
        QVERIFY(std::abs(h.out<Scalar>(1 * 6 + 4) - (-0.3 * 180 / M_PI)) < 1e-9);   // waist_ry, degrees
        // Output names are the variables' names with '_' for '.'.
        const NodeTypeInfo* info = r_.find("body.regression_inputs");
        QCOMPARE(info->outputs[7].name, QStringLiteral("waist_ty"));
        body::Variable v;
        QVERIFY(body::Variable::parse(QString(info->outputs[7].name).replace('_', '.'), &v));
        QCOMPARE(int(v.tracker), int(body::Tracker::Waist));
        QCOMPARE(int(v.channel), int(body::Channel::Ty));
    }

    void footLockCalibratesAndReplants()
    {
        Harness h(r_, "body.foot_lock", {{"step_time", 0.25}});
        body::BodyDimensions b;
        h.in<body::BodyDimensions>(1) = b;
        h.in<Transform>(0) = Transform{Vec3(0, 0.95, 0), Quat::Identity()};
        h.run(0, 100.0);
        const Vec3 left0 = h.out<Vec3>(0);
        QVERIFY(left0.isApprox(Vec3(b.leftHip_ps.x(), b.ankleHeight, 0), 1e-12));
        QCOMPARE(h.out<Scalar>(2), 1.0);
        // A small move: the feet stay.
        h.in<Transform>(0) = Transform{Vec3(0.1, 0.9, 0.05), Quat::Identity()};
        h.run(1, 100.0);
        QCOMPARE(h.out<Vec3>(0), left0);
        // Walk 1 m forward: both feet step, over 0.25 s, to below the hips.
        h.in<Transform>(0) = Transform{Vec3(0, 0.95, 1.0), Quat::Identity()};
        int frames = 0;
        for (int f = 2; f < 60; ++f) {
            h.run(f, 100.0);
            if (h.out<Scalar>(2) == 0.0)
                ++frames;
        }
        QVERIFY(frames >= 24 && frames <= 26);
        QVERIFY(h.out<Vec3>(0).isApprox(Vec3(b.leftHip_ps.x(), b.ankleHeight, 1.0), 1e-9));
        QCOMPARE(h.out<Scalar>(2), 1.0);
    }

    void footLockPlantsTheCalibrationStanceAndKeepsItWhenStepping()
    {
        Harness h(r_, "body.foot_lock", {{"step_time", 0.1}});
        body::BodyDimensions b;
        b.stanceOffset = {Vec3(0.05, 0.0, 0.20), Vec3(-0.02, 0.01, -0.15)};   // left foot forward
        h.in<body::BodyDimensions>(1) = b;
        // Waist turned 90 degrees left: its heading's +z (forward) is world +x.
        const Quat turn(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
        h.in<Transform>(0) = Transform{Vec3(0, 0.95, 0), turn};
        h.run(0, 100.0);
        const Vec3 hipL = turn * b.leftHip_ps + Vec3(0, 0.95, 0);
        const Vec3 expectL = Vec3(hipL.x(), b.ankleHeight, hipL.z()) + turn * b.stanceOffset[0];
        QVERIFY2(h.out<Vec3>(0).isApprox(expectL, 1e-12), "left ankle at the turned stance");
        QVERIFY(std::abs(h.out<Vec3>(0).x() - 0.20) < 1e-12);   // 0.20 m forward = world +x
        // Walk 1 m along the heading: the foot re-plants with the same stance offset.
        h.in<Transform>(0) = Transform{Vec3(1.0, 0.95, 0), turn};
        for (int f = 1; f < 40; ++f)
            h.run(f, 100.0);
        QVERIFY(h.out<Vec3>(0).isApprox(expectL + Vec3(1.0, 0, 0), 1e-9));
        QCOMPARE(h.out<Scalar>(2), 1.0);
    }

    // stance_turns = false: a re-planted foot lands at the stance offset as it was
    // calibrated in the world, not turned with the pelvis.
    void footLockStanceFixedInTheWorld()
    {
        for (const bool turns : {true, false}) {
            Harness h(r_, "body.foot_lock", {{"step_time", 0.1}, {"stance_turns", turns}});
            body::BodyDimensions b;
            b.stanceOffset = {Vec3(0.05, 0.0, 0.20), Vec3(-0.02, 0.01, -0.15)};
            h.in<body::BodyDimensions>(1) = b;
            h.in<Transform>(0) = Transform{Vec3(0, 0.95, 0), Quat::Identity()};
            h.run(0, 100.0);
            // Turn 90 degrees left and move 1 m: the left foot steps.
            const Quat turn(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
            const Transform waist{Vec3(1.0, 0.95, 0), turn};
            h.in<Transform>(0) = waist;
            for (int f = 1; f < 40; ++f)
                h.run(f, 100.0);
            const Vec3 hipL = waist.apply(b.leftHip_ps);
            const Vec3 below(hipL.x(), b.ankleHeight, hipL.z());
            const Vec3 expect = below + (turns ? turn * b.stanceOffset[0] : b.stanceOffset[0]);
            QVERIFY2(h.out<Vec3>(0).isApprox(expect, 1e-9), turns ? "turned" : "world");
        }
    }

    void ikNodeUsesCalibrationSwivelAndFlagsReach()
    {
        Harness h(r_, "body.two_bone_ik", {{"limb", "left_arm"}});
        body::BodyDimensions b;
        b.calibrationSwivel[0] = 25.0;
        h.in<Transform>(0) = Transform{Vec3(0, 1.4, 0), Quat::Identity()};
        const Vec3 root = h.in<Transform>(0).apply(b.limbRoot_ls(body::Limb::LeftArm));
        h.in<Vec3>(1) = root + Vec3(-0.05, -0.3, 0.3);
        h.in<Scalar>(2) = 10.0;
        h.in<body::BodyDimensions>(3) = b;
        h.run();
        QCOMPARE(h.out<Scalar>(3), 1.0);
        QVERIFY(std::abs(h.out<Scalar>(4) - 35.0) < 1e-9);
        const body::SwivelReference ref = body::swivelReference(body::Limb::LeftArm);
        const double phi = body::swivelAngle(h.out<Vec3>(0), h.out<Vec3>(1), h.out<Vec3>(2), ref.primary_ls,
                                             ref.fallback_ls, ref.sign);
        QVERIFY(std::abs(phi / kDeg - 35.0) < 1e-9);
        QVERIFY(std::abs((h.out<Vec3>(1) - h.out<Vec3>(0)).norm() - b.upperArm[0]) < 1e-12);
        h.in<Vec3>(1) = root + Vec3(0, 0, 3.0);
        h.run(1);
        QCOMPARE(h.out<Scalar>(3), 0.0);
        h.in<Scalar>(2) = std::nan("");
        h.run(2);
        QVERIFY(h.node().problem());
        QVERIFY(std::abs(h.out<Scalar>(4) - 25.0) < 1e-9);
    }

    void poseAssemblerKeepsLengthsAndFrames()
    {
        Harness h(r_, "body.pose");
        body::BodyDimensions b;
        const Transform waist{Vec3(0, 1.0, 0), Quat::Identity()};
        const Transform chest{Vec3(0, 1.35, 0), Quat::Identity()};
        h.in<Transform>(0) = waist;
        h.in<Transform>(1) = chest;
        h.in<Transform>(2) = Transform{Vec3(0, 1.1, 0.3), Quat::Identity()};
        const Vec3 ls = chest.apply(b.limbRoot_ls(body::Limb::LeftArm));
        h.in<Vec3>(3) = ls + Vec3(0.05, -b.upperArm[0] * 0.95, -0.09);   // elbow
        h.in<Vec3>(4) = h.in<Vec3>(3) + Vec3(0, 0, b.forearm[0]);          // wrist
        for (int i = 5; i < 11; ++i)
            h.in<Vec3>(i) = Vec3(0, 0.5, 0);
        h.in<body::BodyDimensions>(11) = b;
        h.run();
        const Pose& p = h.out<Pose>(0);
        QCOMPARE(p.jointCount, body::kJointCount);
        const Transform& sh = p.joints[size_t(body::idx(body::Joint::LeftShoulder))];
        QVERIFY(sh.position.isApprox(ls, 1e-12));
        const Vec3 upperDir = (h.in<Vec3>(3) - ls).normalized();
        QVERIFY((sh.rotation * Vec3(0, -1, 0)).isApprox(upperDir, 1e-9));   // bone rotation maps rest -y to the bone
        const Transform& el = p.joints[size_t(body::idx(body::Joint::LeftElbow))];
        QVERIFY((el.rotation * Vec3(0, -1, 0)).isApprox(Vec3(0, 0, 1), 1e-9));
        QVERIFY(p.joints[size_t(body::idx(body::Joint::ToolTip))].position.isApprox(Vec3(0, 1.1 + b.toolLength, 0.3), 1e-12));
    }

    void renderPublishesOnItsChannel()
    {
        auto channel = nodes::poseChannel("tst_pipeline_nodes");
        Harness h(r_, "body.skeleton_render", {{"channel", "tst_pipeline_nodes"}});
        Pose p;
        p.jointCount = 3;
        p.joints[1].position = Vec3(1, 2, 3);
        h.in<Pose>(0) = p;
        h.run();
        nodes::ViewFrame got;
        QVERIFY(channel->readLatest(&got));
        QCOMPARE(got.pose.jointCount, 3);
        QCOMPARE(got.pose.joints[1].position, Vec3(1, 2, 3));
        QCOMPARE(got.ghost.jointCount, 0);
        for (bool reached : got.reached)
            QVERIFY(reached);   // unconnected *_reached: the parameter (1) stands in, nothing flagged
        QVERIFY(!got.trackerValid[0] && !got.planted[0]);
        QVERIFY(!channel->readLatest(&got));   // nothing new
    }

    void renderCarriesTrackersFeetFlagsAndStates()
    {
        auto channel = nodes::poseChannel("tst_pipeline_nodes_view");
        Harness h(r_, "body.skeleton_render", {{"channel", "tst_pipeline_nodes_view"}});
        const NodeTypeInfo& info = h.info();
        TrackerSample tool;
        tool.valid = true;
        tool.pose.position = Vec3(0.1, 1.2, 0.3);
        h.in<TrackerSample>(info.inputIndex("tool_tracker")) = tool;
        h.in<Scalar>(info.inputIndex("right_planted")) = 1.0;
        h.in<Vec3>(info.inputIndex("left_leg_target")) = Vec3(0.2, 0.1, 0.4);
        h.in<Scalar>(info.inputIndex("left_leg_reached")) = 0.0;
        State upper;
        upper.value = 1;
        upper.setLabel("left");
        h.in<State>(info.inputIndex("upper_state")) = upper;
        h.run();
        nodes::ViewFrame got;
        QVERIFY(channel->readLatest(&got));
        QVERIFY(got.trackerValid[nodes::ViewFrame::Tool]);
        QVERIFY(!got.trackerValid[nodes::ViewFrame::Shoulder]);
        QCOMPARE(got.trackers[nodes::ViewFrame::Tool].position, Vec3(0.1, 1.2, 0.3));
        QVERIFY(got.planted[nodes::ViewFrame::RightFoot] && !got.planted[nodes::ViewFrame::LeftFoot]);
        QVERIFY(!got.reached[size_t(body::Limb::LeftLeg)]);
        QVERIFY(got.reached[size_t(body::Limb::LeftArm)]);
        QCOMPARE(got.targets[size_t(body::Limb::LeftLeg)], Vec3(0.2, 0.1, 0.4));
        QCOMPARE(QString::fromLatin1(got.upperState.label.data()), QStringLiteral("left"));
        QCOMPARE(got.lowerState.label[0], '\0');
    }

    void truthPoseTakesTheJointTrackers()
    {
        Harness h(r_, "body.truth_pose");
        const NodeTypeInfo& info = h.info();
        body::BodyDimensions b;
        h.in<body::BodyDimensions>(info.inputIndex("body")) = b;
        Transform chest{Vec3(0, 1.4, 0), Quat::Identity()};
        h.in<Transform>(info.inputIndex("chest")) = chest;
        h.in<Transform>(info.inputIndex("waist")) = Transform{Vec3(0, 1.0, 0), Quat::Identity()};
        h.in<Transform>(info.inputIndex("tool")) = Transform{Vec3(0, 1.1, 0.3), Quat::Identity()};
        h.run();
        QCOMPARE(h.out<Pose>(0).jointCount, 0);   // no joint tracker yet: nothing stale is drawn
        QCOMPARE(h.out<Scalar>(1), 0.0);
        for (int j = 0; j < body::kJointCount; ++j) {
            const body::Joint joint = body::Joint(j);
            const int port = info.inputIndex(QLatin1String(body::jointName(joint)));
            if (port < 0 || info.inputs[size_t(port)].type != typeId<TrackerSample>())
                continue;
            TrackerSample s;
            s.valid = true;
            s.pose.position = Vec3(0.01 * j, 1.0 + 0.02 * j, 0.1);
            h.in<TrackerSample>(port) = s;
        }
        h.run();
        const Pose& p = h.out<Pose>(0);
        QCOMPARE(p.jointCount, body::kJointCount);
        QCOMPARE(h.out<Scalar>(1), 1.0);
        const int elbow = body::idx(body::Joint::LeftElbow);
        QCOMPARE(p.joints[size_t(elbow)].position, Vec3(0.01 * elbow, 1.0 + 0.02 * elbow, 0.1));
        QCOMPARE(p.joints[size_t(body::idx(body::Joint::Head))].position, chest.apply(b.head_cs));
        QVERIFY(p.joints[size_t(body::idx(body::Joint::ToolTip))].position.isApprox(Vec3(0, 1.1 + b.toolLength, 0.3), 1e-12));
    }

    void takePlayerPlaysHoldsAndLoops()
    {
        take::Take t;
        t.rate = 10;
        t.addTracker("waist");
        for (int f = 0; f < 5; ++f) {
            t.addFrame(f / 10.0);
            t.samples[0].back().valid = true;
            t.samples[0].back().pose.position = Vec3(f, 0, 0);
        }
        QTemporaryDir dir;
        QString why;
        QVERIFY(take::saveTake(dir.filePath("t.csv"), t, &why));
        Harness h(r_, "source.take", {{"file", dir.filePath("t.csv")}});
        QVERIFY(h.configured());
        QVERIFY(std::abs(h.node().sourceDuration() - 0.5) < 1e-12);
        for (int f = 0; f < 8; ++f) {
            h.run(f, 10.0);
            QCOMPARE(h.out<TrackerSample>(1).pose.position.x(), double(std::min(f, 4)));
            QCOMPARE(h.out<Scalar>(16), f > 4 ? 1.0 : 0.0);
            QVERIFY(!h.out<TrackerSample>(0).valid);   // no shoulder tracker in this take
        }
        Harness loop(r_, "source.take", {{"file", dir.filePath("t.csv")}, {"loop", true}});
        loop.run(7, 10.0);
        QCOMPARE(loop.out<TrackerSample>(1).pose.position.x(), 2.0);
        Harness missing(r_, "source.take", {{"file", dir.filePath("nope.csv")}});
        QVERIFY(!missing.configured());
    }

    void tripleBufferNeverTearsAcrossThreads()
    {
        struct Pair {
            std::int64_t a = 0, b = 0;
        };
        TripleBuffer<Pair> buf;
        std::atomic<bool> done{false};
        std::thread writer([&] {
            for (std::int64_t i = 1; i <= 200000; ++i)
                buf.publish(Pair{i, -i});
            done = true;
        });
        Pair got;
        std::int64_t last = 0;
        bool ok = true;
        int reads = 0;
        for (;;) {
            const bool finished = done.load();
            if (buf.readLatest(&got)) {
                ok = ok && got.a == -got.b && got.a > last;
                last = got.a;
                ++reads;
            } else if (finished) {
                break;
            }
        }
        QCOMPARE(last, std::int64_t(200000));   // the newest value always arrives
        writer.join();
        QVERIFY(ok);
        QVERIFY(reads > 0);
        QCOMPARE(buf.published(), std::uint64_t(200000));
    }
};

QTEST_GUILESS_MAIN(TestPipelineNodes)
#include "tst_pipeline_nodes.moc"
