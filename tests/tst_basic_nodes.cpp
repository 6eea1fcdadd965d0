// The basic node library: constants, clock, oscillator, scalar/vector/transform math,
// and compose/decompose into the paper's Tx..Rz. Each node runs alone in a harness
// that owns its port values.
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "support/node_harness.h"
#include "body/euler.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace kg;
using kg::test::Harness;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

} // namespace

class TestBasicNodes : public QObject {
    Q_OBJECT
    NodeRegistry r_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(r_); }

    void constants()
    {
        Harness s(r_, "const.scalar", {{"value", 2.5}});
        s.run();
        QCOMPARE(s.out<Scalar>(0), 2.5);
        Harness v(r_, "const.vec3", {{"value", "1,2,3"}});
        v.run();
        QCOMPARE(v.out<Vec3>(0), Vec3(1, 2, 3));
        Harness t(r_, "const.transform", {{"position", "0,1,0"}, {"rotation", "0,90,0"}});
        t.run();
        QCOMPARE(t.out<Transform>(0).position, Vec3(0, 1, 0));
        QVERIFY((t.out<Transform>(0).rotation * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
    }

    void clock()
    {
        Harness c(r_, "time.clock", {{"speed", 2.0}, {"offset", 1.0}});
        c.run(30, 60.0);
        QCOMPARE(c.out<Scalar>(0), 2.0);   // 0.5 s * 2 + 1
        QCOMPARE(c.out<Scalar>(1), 30.0);
        QCOMPARE(c.out<Scalar>(2), 2.0 / 60.0);
    }

    void oscillatorWaveforms_data()
    {
        QTest::addColumn<QString>("wave");
        QTest::addColumn<double>("atQuarter");
        QTest::addColumn<double>("atThreeQuarters");
        QTest::newRow("sine") << "sine" << 1.0 << -1.0;
        QTest::newRow("square") << "square" << 1.0 << -1.0;
        QTest::newRow("triangle") << "triangle" << 0.0 << 0.0;
        QTest::newRow("saw") << "saw" << -0.5 << 0.5;
    }

    void oscillatorWaveforms()
    {
        QFETCH(QString, wave);
        QFETCH(double, atQuarter);
        QFETCH(double, atThreeQuarters);
        // 1 Hz at 4 frames per second: frames 1 and 3 are a quarter and three quarters.
        Harness o(r_, "time.oscillator", {{"waveform", wave}, {"amplitude", 2.0}, {"offset", 10.0}});
        double y[4];
        for (int f = 0; f < 4; ++f) {
            o.run(f, 4.0);
            y[f] = o.out<Scalar>(0);
        }
        QVERIFY(std::abs(y[1] - (10.0 + 2.0 * atQuarter)) < 1e-12);
        QVERIFY(std::abs(y[3] - (10.0 + 2.0 * atThreeQuarters)) < 1e-12);
    }

    void oscillatorPhaseIsContinuousAndCarried()
    {
        Harness o(r_, "time.oscillator", {{"waveform", "saw"}, {"frequency", 1.0}});
        for (int f = 0; f < 10; ++f)
            o.run(f, 100.0);   // phase 0.09 after frame 9
        o.in<Scalar>(0) = 10.0;   // frequency jumps; the output must not
        const double before = o.out<Scalar>(0);
        o.run(10, 100.0);
        QVERIFY(std::abs(o.out<Scalar>(0) - before - 2.0 * 0.1) < 1e-12);   // advanced by 10 Hz * 0.01 s only
        // A new instance (a recompiled plan) takes the phase over.
        Harness next(r_, "time.oscillator", {{"waveform", "saw"}, {"frequency", 0.0}});
        next.node().adoptState(o.node());
        next.run(11, 100.0);
        QCOMPARE(next.out<Scalar>(0), o.out<Scalar>(0));
        o.in<Scalar>(0) = std::nan("");
        o.run(12, 100.0);
        QVERIFY(o.node().problem() != nullptr);
        QVERIFY(std::isfinite(o.out<Scalar>(0)));
        o.in<Scalar>(0) = 1.0;
        o.run(13, 100.0);
        QCOMPARE(o.node().problem(), nullptr);
    }

    void scalarMath_data()
    {
        QTest::addColumn<QString>("op");
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("b");
        QTest::addColumn<double>("expected");
        QTest::newRow("add") << "add" << 2.0 << 3.0 << 5.0;
        QTest::newRow("subtract") << "subtract" << 2.0 << 3.0 << -1.0;
        QTest::newRow("multiply") << "multiply" << 2.0 << 3.0 << 6.0;
        QTest::newRow("divide") << "divide" << 3.0 << 2.0 << 1.5;
        QTest::newRow("min") << "min" << 3.0 << 2.0 << 2.0;
        QTest::newRow("max") << "max" << 3.0 << 2.0 << 3.0;
        QTest::newRow("power") << "power" << 2.0 << 10.0 << 1024.0;
        QTest::newRow("atan2") << "atan2" << 1.0 << 1.0 << std::numbers::pi / 4;
        QTest::newRow("modulo") << "modulo" << 7.5 << 2.0 << 1.5;
    }

    void scalarMath()
    {
        QFETCH(QString, op);
        QFETCH(double, a);
        QFETCH(double, b);
        QFETCH(double, expected);
        Harness m(r_, "math.scalar", {{"op", op}, {"a", a}, {"b", b}});
        m.run();
        QCOMPARE(m.out<Scalar>(0), expected);
        QCOMPARE(m.node().problem(), nullptr);
    }

    void nonFiniteResultsAreFlaggedAndZeroed()
    {
        Harness d(r_, "math.scalar", {{"op", "divide"}, {"a", 1.0}, {"b", 0.0}});
        d.run();
        QCOMPARE(d.out<Scalar>(0), 0.0);
        QVERIFY(d.node().problem());
        d.in<Scalar>(1) = 4.0;
        d.run();
        QCOMPARE(d.out<Scalar>(0), 0.25);
        QCOMPARE(d.node().problem(), nullptr);
        Harness s(r_, "math.unary", {{"op", "sqrt"}, {"x", -1.0}});
        s.run();
        QCOMPARE(s.out<Scalar>(0), 0.0);
        QVERIFY(s.node().problem());
    }

    void unaryAndMulAdd()
    {
        Harness u(r_, "math.unary", {{"op", "rad_to_deg"}, {"x", std::numbers::pi}});
        u.run();
        QCOMPARE(u.out<Scalar>(0), 180.0);
        Harness ma(r_, "math.muladd", {{"a", 3.0}, {"b", 4.0}, {"c", -2.0}});
        ma.run();
        QCOMPARE(ma.out<Scalar>(0), 10.0);
        // An unknown op is refused by the parameter check, and a node handed one anyway
        // refuses to configure (the compiler then names it).
        QVERIFY(!checkParamValue(*r_.find("math.unary")->param("op"), "nope", nullptr));
        Harness bad(r_, "math.unary", {{"op", "nope"}});
        QVERIFY(!bad.configured());
    }

    void vectors()
    {
        Harness c(r_, "vec3.compose", {{"x", 1.0}, {"y", 2.0}, {"z", 3.0}});
        c.run();
        QCOMPARE(c.out<Vec3>(0), Vec3(1, 2, 3));
        Harness d(r_, "vec3.decompose");
        d.in<Vec3>(0) = Vec3(4, 5, 6);
        d.run();
        QCOMPARE(d.out<Scalar>(1), 5.0);
        Harness x(r_, "vec3.math", {{"op", "cross"}});
        x.in<Vec3>(0) = Vec3::UnitX();
        x.in<Vec3>(1) = Vec3::UnitY();
        x.run();
        QCOMPARE(x.out<Vec3>(0), Vec3::UnitZ());
        Harness m(r_, "vec3.measure");
        m.in<Vec3>(0) = Vec3(3, 4, 0);
        m.in<Vec3>(1) = Vec3(3, 0, 0);
        m.run();
        QCOMPARE(m.out<Scalar>(0), 9.0);
        QCOMPARE(m.out<Scalar>(1), 5.0);
        QCOMPARE(m.out<Scalar>(2), 4.0);
        Harness s(r_, "vec3.scale");
        s.in<Vec3>(0) = Vec3(1, 2, 3);
        s.in<Scalar>(1) = -2.0;
        s.run();
        QCOMPARE(s.out<Vec3>(0), Vec3(-2, -4, -6));
        Harness n(r_, "vec3.normalize");
        n.in<Vec3>(0) = Vec3(0, 3, 4);
        n.run();
        QCOMPARE(n.out<Vec3>(0), Vec3(0, 0.6, 0.8));
        n.in<Vec3>(0) = Vec3::Zero();
        n.run();
        QCOMPARE(n.out<Vec3>(0), Vec3(0, 0.6, 0.8));   // holds the last direction
        QVERIFY(n.node().problem());
    }

    void transforms()
    {
        const Transform a{Vec3(1, 0, 0), Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()))};
        const Transform b{Vec3(0, 0, 1), Quat::Identity()};
        Harness mul(r_, "transform.multiply");
        mul.in<Transform>(0) = a;
        mul.in<Transform>(1) = b;
        mul.run();
        QVERIFY(mul.out<Transform>(0).position.isApprox(Vec3(2, 0, 0), 1e-12));   // b's +z is a's +x
        Harness rel(r_, "transform.relative");
        rel.in<Transform>(0) = a;
        rel.in<Transform>(1) = mul.out<Transform>(0);
        rel.run();
        QVERIFY(rel.out<Transform>(0).position.isApprox(b.position, 1e-12));
        Harness inv(r_, "transform.inverse");
        inv.in<Transform>(0) = a;
        inv.run();
        QVERIFY((inv.out<Transform>(0) * a).position.norm() < 1e-12);
        Harness ap(r_, "transform.apply");
        ap.in<Transform>(0) = a;
        ap.in<Vec3>(1) = Vec3(0, 0, 1);
        ap.run();
        QVERIFY(ap.out<Vec3>(0).isApprox(Vec3(2, 0, 0), 1e-12));
        QVERIFY(ap.out<Vec3>(1).isApprox(Vec3(1, 0, 0), 1e-12));
    }

    void composeDecomposeChannels()
    {
        Harness c(r_, "transform.compose", {{"tx", 0.1}, {"ty", 1.2}, {"tz", -0.3}, {"rx", 15.0}, {"ry", -120.0}, {"rz", 30.0}});
        c.run();
        const Transform& t = c.out<Transform>(0);
        QVERIFY(t.rotation.isApprox(body::quatFromEulerYXZ({15 * kDeg, -120 * kDeg, 30 * kDeg}), 1e-12));
        Harness d(r_, "transform.decompose");
        d.in<Transform>(0) = t;
        d.run();
        const double want[] = {0.1, 1.2, -0.3, 15.0, -120.0, 30.0};
        for (int i = 0; i < 6; ++i)
            QVERIFY2(std::abs(d.out<Scalar>(i) - want[i]) < 1e-9, qPrintable(QString::number(i)));
        Harness rad(r_, "transform.decompose", {{"angle_unit", "rad"}});
        rad.in<Transform>(0) = t;
        rad.run();
        QVERIFY(std::abs(rad.out<Scalar>(4) + 120.0 * kDeg) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestBasicNodes)
#include "tst_basic_nodes.moc"
