// NodeRegistry: built-in registration through the library interface, and every
// refusal of a malformed node type.
#include "graph/node_library.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "tests/support/type_builders.h"

#include <QTest>

using namespace kg;

namespace {

class Nop final : public Node {
public:
    void process(const FrameContext&, const PortIO&) override {}
};

NodeTypeInfo validType(const QString& name)
{
    NodeTypeInfo t;
    t.typeName = name;
    t.inputs = {test::port("x", typeId<Scalar>())};
    t.outputs = {test::port("y", typeId<Scalar>())};
    t.params = {test::scalarParam("gain", 1.0, 0.0, 10.0, {}, "Gain.")};
    t.create = test::factory<Nop>();
    return t;
}

class TwoTypeLibrary final : public NodeLibrary {
public:
    QString libraryName() const override { return "two"; }
    int apiVersion() const override { return kNodeApiVersion; }
    void registerNodes(NodeRegistry& r) override
    {
        r.add(validType("two.a"));
        r.add(validType("two.a"));   // duplicate: refused, reported by addLibrary
        r.add(validType("two.b"));
    }
};

} // namespace

class TestRegistry : public QObject {
    Q_OBJECT

private slots:
    void builtinsRegisterAsALibrary()
    {
        NodeRegistry r;
        nodes::registerBuiltinNodes(r);
        for (const char* t : {"const.scalar", "time.clock", "time.oscillator", "math.muladd", "math.scalar",
                              "transform.compose", "transform.decompose", "vec3.compose", "transform.multiply"}) {
            QVERIFY2(r.find(t), t);
            QCOMPARE(r.libraryOf(t), QString("kinegraph-builtin"));
            QVERIFY(r.find(t)->create() != nullptr);
        }
        QStringList sorted = r.typeNames();
        std::sort(sorted.begin(), sorted.end());
        QCOMPARE(r.typeNames(), sorted);
        QCOMPARE(r.find("nope"), nullptr);
    }

    void refusals_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("reason");
        QTest::newRow("empty name") << 0 << "empty type name";
        QTest::newRow("no factory") << 1 << "no factory";
        QTest::newRow("unknown port type") << 2 << "unregistered value type";
        QTest::newRow("duplicate port") << 3 << "duplicate port name";
        QTest::newRow("duplicate param") << 4 << "duplicate parameter";
        QTest::newRow("default out of range") << 5 << "outside the range";
        QTest::newRow("enum default not listed") << 6 << "expected one of";
    }

    void refusals()
    {
        QFETCH(int, which);
        QFETCH(QString, reason);
        NodeTypeInfo t = validType("bad.type");
        switch (which) {
        case 0: t.typeName.clear(); break;
        case 1: t.create = nullptr; break;
        case 2: t.outputs[0].type = TypeId(3999); break;
        case 3: t.inputs.push_back(test::port("x", typeId<Vec3>())); break;
        case 4: t.params.push_back(t.params[0]); break;
        case 5: t.params[0].defaultValue = 11.0; break;
        case 6: t.params.push_back(test::enumParam("mode", {"a", "b"}, "c", "Mode.")); break;
        }
        NodeRegistry r;
        QString why;
        QVERIFY(!r.add(t, &why));
        QVERIFY2(why.contains(reason), qPrintable(why));
        QVERIFY(r.typeNames().isEmpty());
    }

    void duplicateTypeNamesItsOwner()
    {
        NodeRegistry r;
        TwoTypeLibrary lib;
        QString why;
        QVERIFY(!r.addLibrary(lib, &why));
        QVERIFY2(why.contains("two.a") && why.contains("already registered by 'two'"), qPrintable(why));
        QVERIFY(r.find("two.a") && r.find("two.b"));   // the good ones stay
        QVERIFY(!r.add(validType("two.b"), &why));
        QVERIFY(why.contains("'two'"));
    }
};

QTEST_GUILESS_MAIN(TestRegistry)
#include "tst_registry.moc"
