// Compiler: topological order, slot assignment (golden dump), constant inputs,
// refusal reasons, and skipped recompiles.
#include "graph/compiler.h"
#include "graph/graph_file.h"
#include "graph/scheduler.h"
#include "support/test_nodes.h"

#include <QFile>
#include <QTest>

using namespace kg;

namespace {

QString readText(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    return QString::fromUtf8(f.readAll());
}

} // namespace

class TestCompiler : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    // The compiled plan of examples/graphs/turning-tracker.kgraph, compared line by
    // line with a committed golden file. Set KG_UPDATE_GOLDEN=1 to rewrite it.
    void goldenDump()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraph(KG_SOURCE_DIR "/examples/graphs/turning-tracker.kgraph", doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        ProbeSet probes;
        probes.add(doc.findNode("yaw_error"), "out", typeId<Scalar>());
        auto plan = test::compileOrFail(doc, &probes, 120.0);
        QVERIFY(plan);
        const QString golden = KG_SOURCE_DIR "/tests/golden/turning-tracker.plan.txt";
        const QString dump = plan->dump();
        if (qEnvironmentVariableIsSet("KG_UPDATE_GOLDEN")) {
            QFile f(golden);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Text));
            f.write(dump.toUtf8());
        }
        const QStringList want = readText(golden).split('\n');
        const QStringList got = dump.split('\n');
        for (int i = 0; i < std::max(want.size(), got.size()); ++i)
            QCOMPARE(got.value(i), want.value(i));
    }

    void orderRespectsEdgesAndIsStable()
    {
        // A diamond added in reverse id order: d <- b, c <- a.
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "d=math.scalar c=math.muladd b=math.muladd a=time.clock",
                                 {"a.time->b.a", "a.time->c.a", "b.out->d.a", "c.out->d.b"}));
        auto plan = test::compileOrFail(doc);
        QVERIFY(plan);
        QStringList order;
        for (std::size_t i = 0; i < plan->opCount(); ++i)
            order << plan->opInfo(i).name;
        QCOMPARE(order, (QStringList{"a", "c", "b", "d"}));   // ready nodes by ascending id (c=2, b=3)
        // Links share the producer's slot; unconnected inputs get their own.
        const auto& b = plan->opInfo(size_t(plan->opIndexOf(doc.findNode("b"))));
        const auto& c = plan->opInfo(size_t(plan->opIndexOf(doc.findNode("c"))));
        const auto& a = plan->opInfo(size_t(plan->opIndexOf(doc.findNode("a"))));
        QCOMPARE(b.inputSlots[0], a.outputSlots[0]);
        QCOMPARE(c.inputSlots[0], a.outputSlots[0]);
        QVERIFY(b.inputLinked[0]);
        QVERIFY(!b.inputLinked[1]);
        QVERIFY(b.inputSlots[1] != c.inputSlots[1]);
    }

    void unconnectedInputsUseSameNamedParameters()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "m=math.muladd", {}));
        const NodeId m = doc.findNode("m");
        QVERIFY(doc.setParam(m, "a", 3.0));
        QVERIFY(doc.setParam(m, "b", 4.0));
        QVERIFY(doc.setParam(m, "c", 0.5));
        ProbeSet probes;
        auto ring = probes.add(m, "out", typeId<Scalar>());
        Scheduler s;
        s.submit(test::compileOrFail(doc, &probes));
        s.runOffline(1, 60);
        double out = 0;
        QCOMPARE(ring->drain([&](std::int64_t, double, const void* v) { out = *static_cast<const double*>(v); }), 1u);
        QCOMPARE(out, 12.5);
    }

    void refusesUnknownTypeCycleAndDoubleDriver()
    {
        GraphDocument doc(registry_);
        // Raw edits: what a hand-edited file could hold and the document's checks refuse.
        doc.applyInsertNode({1, "math.muladd", "m1", {}});
        doc.applyInsertNode({2, "math.muladd", "m2", {}});
        doc.applyInsertNode({3, "nosuch.type", "ghost", {}});
        doc.applyInsertLink({1, "out", 2, "a"});
        doc.applyInsertLink({2, "out", 1, "a"});
        Compiler compiler;
        CompileResult r = compiler.compile(doc, nullptr, {});
        QVERIFY(!r.ok());
        QVERIFY(!r.plan);
        QVERIFY2(r.errorText().contains("ghost: unknown node type 'nosuch.type'"), qPrintable(r.errorText()));
        QVERIFY2(r.errorText().contains("cycle through m1, m2"), qPrintable(r.errorText()));

        GraphDocument doc2(registry_);
        doc2.applyInsertNode({1, "time.clock", "c", {}});
        doc2.applyInsertNode({2, "math.muladd", "m", {}});
        doc2.applyInsertLink({1, "time", 2, "a"});
        doc2.applyInsertLink({1, "frame", 2, "a"});
        doc2.applyInsertLink({1, "nope", 2, "b"});
        r = compiler.compile(doc2, nullptr, {});
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains("m.a is already driven by c.time (not also by c.frame)"), qPrintable(r.errorText()));
        QVERIFY2(r.errorText().contains("c.nope: no such output"), qPrintable(r.errorText()));
        QCOMPARE(r.errors.first().node, 2);
        QCOMPARE(r.errors.first().port, QString("a"));
        QCOMPARE(r.errors.first().kind, CompileErrorKind::Link);
        QCOMPARE(r.errors.first().link, LinkError::InputAlreadyDriven);
    }

    // One rule, one wording (graph/link_rules.h): each link the document refuses to
    // make, the compiler refuses in a graph that holds it anyway (a hand-edited file),
    // with the same kind and the same message.
    void documentAndCompilerRefuseALinkAlike()
    {
        struct Case {
            Link link;
            LinkError error;
        };
        const Case cases[] = {
            {{1, "nope", 2, "b"}, LinkError::UnknownPort},
            {{1, "time", 2, "zz"}, LinkError::UnknownPort},
            {{3, "value", 2, "b"}, LinkError::TypeMismatch},   // Vec3 into Scalar
            {{1, "frame", 2, "a"}, LinkError::InputAlreadyDriven},
            {{2, "out", 2, "b"}, LinkError::SameNode},
        };
        for (const Case& c : cases) {
            GraphDocument doc(registry_);
            doc.applyInsertNode({1, "time.clock", "c", {}});
            doc.applyInsertNode({2, "math.muladd", "m", {}});
            doc.applyInsertNode({3, "const.vec3", "v", {}});
            QVERIFY(doc.connectPorts({1, "time", 2, "a"}).ok());
            const LinkCheck refused = doc.canConnect(c.link);
            QCOMPARE(refused.error, c.error);
            doc.applyInsertLink(c.link);   // raw: what a hand-edited file could hold
            Compiler compiler;
            const CompileResult r = compiler.compile(doc, nullptr, {});
            QVERIFY(!r.ok());
            bool found = false;
            for (const CompileError& e : r.errors)
                if (e.kind == CompileErrorKind::Link && e.link == c.error) {
                    QCOMPARE(e.message, refused.message);
                    found = true;
                }
            QVERIFY2(found, qPrintable(linkErrorName(c.error) + ": " + r.errorText()));
        }
    }

    void skipsRecompilesThatChangeNothing()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        Compiler compiler;
        ProbeSet probes;
        CompileResult r = compiler.compileIfChanged(doc, &probes, {});
        QVERIFY(r.plan);
        QVERIFY(compiler.compileIfChanged(doc, &probes, {}).unchanged);
        QVERIFY(doc.renameNode(doc.findNode("m"), "renamed"));   // names do not shape the plan
        QVERIFY(compiler.compileIfChanged(doc, &probes, {}).unchanged);
        QVERIFY(doc.setParam(doc.findNode("renamed"), "b", 2.0));
        r = compiler.compileIfChanged(doc, &probes, {});
        QVERIFY(!r.unchanged && r.plan);
        probes.add(doc.findNode("c"), "time", typeId<Scalar>());
        r = compiler.compileIfChanged(doc, &probes, {});
        QVERIFY(!r.unchanged && r.plan);
        QCOMPARE(r.plan->tapCount(), 1u);
        r = compiler.compileIfChanged(doc, &probes, PrepareContext{120.0});
        QVERIFY(!r.unchanged && r.plan);
        doc.undoStack()->undo();   // the parameter edit
        QVERIFY(!compiler.compileIfChanged(doc, &probes, PrepareContext{120.0}).unchanged);
    }

    void probeOnMissingPortIsSkipped()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock", {}));
        ProbeSet probes;
        probes.add(doc.findNode("c"), "nope", typeId<Scalar>());
        probes.add(doc.findNode("c"), "time", typeId<Vec3>());   // wrong type for the port
        auto plan = test::compileOrFail(doc, &probes);
        QVERIFY(plan);
        QCOMPARE(plan->tapCount(), 0u);
    }

    void configureFailureNamesTheNode()
    {
        GraphDocument doc(registry_);
        doc.applyInsertNode({1, "math.scalar", "bad_op", {{"op", "frobnicate"}}});
        Compiler compiler;
        const CompileResult r = compiler.compile(doc, nullptr, {});
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().startsWith("bad_op:"), qPrintable(r.errorText()));
    }

    void slotsAreAligned()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "k=const.scalar t=const.transform v=vec3.compose d=transform.decompose",
                                 {"t.value->d.in"}));
        auto plan = test::compileOrFail(doc);
        QVERIFY(plan);
        for (std::size_t i = 0; i < plan->slotCount(); ++i) {
            const TypeInfo* t = TypeTable::instance().find(plan->slot(i).type);
            QCOMPARE(reinterpret_cast<quintptr>(plan->slotValue(i)) % t->align, quintptr(0));
        }
    }
};

QTEST_GUILESS_MAIN(TestCompiler)
#include "tst_compiler.moc"
