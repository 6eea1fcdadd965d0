// Value types: the type table, CSV columns, JSON forms, transform algebra, and the
// Euler YXZ convention of the paper's Rx, Ry, Rz.
#include "graph/value_types.h"
#include "body/euler.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTest>

#include <numbers>
#include <random>

using namespace kg;

namespace {
struct PluginType {
    double a = 1.5;
};
} // namespace

template <>
struct kg::ValueTraits<PluginType> {
    static constexpr const char* name = "test.PluginType";
    static QStringList columns() { return {"a"}; }
    static void toColumns(const PluginType& v, double* out) { out[0] = v.a; }
    static bool fromJson(const QJsonValue& j, PluginType& v, QString*)
    {
        v.a = j.toDouble();
        return true;
    }
    static QJsonValue toJson(const PluginType& v) { return v.a; }
};

class TestValueTypes : public QObject {
    Q_OBJECT

private slots:
    void builtinTypesHaveDistinctIdsAndNames()
    {
        const std::vector<TypeId> ids{typeId<Scalar>(), typeId<Vec3>(), typeId<Quat>(), typeId<Transform>(),
                                      typeId<State>(), typeId<TrackerSample>(), typeId<Pose>()};
        const QStringList names{"Scalar", "Vec3", "Quat", "Transform", "State", "TrackerSample", "Pose"};
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const TypeInfo* t = TypeTable::instance().find(ids[i]);
            QVERIFY(t);
            QCOMPARE(t->name, names[qsizetype(i)]);
            QCOMPARE(TypeTable::instance().find(names[qsizetype(i)]), t);
            for (std::size_t j = i + 1; j < ids.size(); ++j)
                QVERIFY(ids[i] != ids[j]);
        }
        QCOMPARE(TypeTable::instance().find(QStringLiteral("NoSuchType")), nullptr);
        QCOMPARE(TypeTable::instance().find(TypeId(4000)), nullptr);
    }

    void pluginTypesRegisterTheSameWay()
    {
        const TypeId id = registerValueType<PluginType>();
        QCOMPARE(typeId<PluginType>(), id);
        const TypeInfo* t = TypeTable::instance().find(id);
        QCOMPARE(t->name, QString("test.PluginType"));
        QCOMPARE(t->size, sizeof(PluginType));
        alignas(PluginType) unsigned char buf[sizeof(PluginType)];
        t->construct(buf);
        double col = 0;
        t->toColumns(buf, &col);
        QCOMPARE(col, 1.5);
        t->destroy(buf);
        // Registering the same name again returns the existing id.
        TypeInfo dup = makeTypeInfo<PluginType>();
        QCOMPARE(TypeTable::instance().add(dup), id);
    }

    void columnsMatchTheirCount()
    {
        Transform t{Vec3(1, 2, 3), Quat(0.5, 0.5, 0.5, 0.5)};
        const TypeInfo* info = TypeTable::instance().find(typeId<Transform>());
        QCOMPARE(info->columns, (QStringList{"px", "py", "pz", "qw", "qx", "qy", "qz"}));
        double out[7];
        info->toColumns(&t, out);
        QCOMPARE(out[0], 1.0);
        QCOMPARE(out[2], 3.0);
        QCOMPARE(out[3], 0.5);
        TrackerSample s{t, 4.0, 0.5f, true};
        double cols[10];
        TypeTable::instance().find(typeId<TrackerSample>())->toColumns(&s, cols);
        QCOMPARE(cols[7], 4.0);
        QCOMPARE(cols[8], 1.0);
        QCOMPARE(cols[9], 0.5);
    }

    void jsonFormsRoundTripAndRejectBadShapes()
    {
        QString err;
        Vec3 v;
        QVERIFY(ValueTraits<Vec3>::fromJson(QJsonArray{1, 2, 3}, v, &err));
        QCOMPARE(v, Vec3(1, 2, 3));
        QVERIFY(!ValueTraits<Vec3>::fromJson(QJsonArray{1, 2}, v, &err));
        QVERIFY(err.contains("3 numbers"));
        QVERIFY(!ValueTraits<Vec3>::fromJson(QJsonArray{1, "x", 3}, v, &err));
        QVERIFY(err.contains("element 1"));
        Quat q;
        QVERIFY(!ValueTraits<Quat>::fromJson(QJsonArray{0, 0, 0, 0}, q, &err));
        QVERIFY2(err.contains("unit length") && err.contains("length is 0"), qPrintable(err));
        // Not unit: refused before any normalisation (issue 24), naming the tolerance.
        QVERIFY(!ValueTraits<Quat>::fromJson(QJsonArray{2, 0, 0, 0}, q, &err));
        QVERIFY2(err.contains("within 0.001") && err.contains("length is 2"), qPrintable(err));
        // Within the tolerance (a file's rounding): accepted, the residual normalised.
        QVERIFY2(ValueTraits<Quat>::fromJson(QJsonArray{0.9995, 0, 0, 0}, q, &err), qPrintable(err));
        QCOMPARE(q.w(), 1.0);
        // A Transform gives both members; a missing one is not invented.
        Transform partial;
        QVERIFY(!ValueTraits<Transform>::fromJson(QJsonObject{{"rotation", QJsonArray{1, 0, 0, 0}}}, partial, &err));
        QVERIFY2(err.startsWith("position: missing"), qPrintable(err));
        QVERIFY(!ValueTraits<Transform>::fromJson(QJsonObject{}, partial, &err));
        Transform t{Vec3(1, 2, 3), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()))}, t2;
        QVERIFY(ValueTraits<Transform>::fromJson(ValueTraits<Transform>::toJson(t), t2, &err));
        QVERIFY(t2.position.isApprox(t.position) && t2.rotation.isApprox(t.rotation));
        State s;
        s.value = 1;
        s.setLabel("a label much longer than the fixed capacity of a state label");
        QCOMPARE(std::strlen(s.label.data()), State::kLabelCapacity - 1);   // truncated, terminated
        State s2;
        QVERIFY(ValueTraits<State>::fromJson(ValueTraits<State>::toJson(s), s2, &err));
        QCOMPARE(s2.value, 1);
        Pose p;
        p.jointCount = 5;
        QVERIFY(ValueTraits<Pose>::fromJson(QJsonArray(), p, &err));
        QCOMPARE(p.jointCount, 0);
        QJsonArray tooMany;
        for (int i = 0; i < Pose::kMaxJoints + 1; ++i)
            tooMany.append(ValueTraits<Transform>::toJson(t));
        QVERIFY(!ValueTraits<Pose>::fromJson(tooMany, p, &err));
    }

    void transformAlgebra()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int i = 0; i < 100; ++i) {
            const Transform a{Vec3(u(rng), u(rng), u(rng)), Quat::UnitRandom()};
            const Transform b{Vec3(u(rng), u(rng), u(rng)), Quat::UnitRandom()};
            const Vec3 p(u(rng), u(rng), u(rng));
            QVERIFY((a * b).apply(p).isApprox(a.apply(b.apply(p)), 1e-12));
            QVERIFY(a.inverse().apply(a.apply(p)).isApprox(p, 1e-12));
            QVERIFY((a * a.inverse()).position.norm() < 1e-12);
        }
    }

    void eulerYXZConvention()
    {
        constexpr double d = std::numbers::pi / 180.0;
        // Pure yaw of +90 deg turns +z (forward) into +x.
        const Quat yaw = body::quatFromEulerYXZ({0, 90 * d, 0});
        QVERIFY((yaw * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
        QCOMPARE(body::eulerYXZFromQuat(yaw).ry, 90 * d);
        // The order is R = Ry * Rx * Rz.
        const body::EulerYXZ e{20 * d, -130 * d, 45 * d};
        const Quat expected = Quat(Eigen::AngleAxisd(e.ry, Vec3::UnitY())) * Quat(Eigen::AngleAxisd(e.rx, Vec3::UnitX()))
                            * Quat(Eigen::AngleAxisd(e.rz, Vec3::UnitZ()));
        QVERIFY(body::quatFromEulerYXZ(e).isApprox(expected, 1e-12));
        // Round trip over the whole range.
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> yawRoll(-179.9, 179.9), pitch(-89.9, 89.9);
        for (int i = 0; i < 1000; ++i) {
            const body::EulerYXZ in{pitch(rng) * d, yawRoll(rng) * d, yawRoll(rng) * d};
            const body::EulerYXZ out = body::eulerYXZFromQuat(body::quatFromEulerYXZ(in));
            QVERIFY(std::abs(out.rx - in.rx) < 1e-9);
            QVERIFY(std::abs(out.ry - in.ry) < 1e-9);
            QVERIFY(std::abs(out.rz - in.rz) < 1e-9);
        }
        // Gimbal lock: the rotation is still reproduced exactly.
        const Quat lock = body::quatFromEulerYXZ({90 * d, 30 * d, 10 * d});
        const body::EulerYXZ l = body::eulerYXZFromQuat(lock);
        QCOMPARE(l.rz, 0.0);
        QVERIFY(body::quatFromEulerYXZ(l).isApprox(lock, 1e-9) || body::quatFromEulerYXZ(l).isApprox(Quat(-lock.coeffs()), 1e-9));
    }
};

QTEST_GUILESS_MAIN(TestValueTypes)
#include "tst_value_types.moc"
