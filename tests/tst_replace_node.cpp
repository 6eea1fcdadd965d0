// GraphDocument::replaceNode and replacementTypes: a node swapped for another type in
// one undo step keeps its id, name, position, bypass flag, links, the parameters the
// new type accepts and the probes it can carry; the signals read as a remove and an
// add of the same id; undo and redo round-trip the file byte for byte; a type that
// cannot take a wire is refused with the port named; the runtime runs the new type.
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "tests/support/type_builders.h"
#include "support/test_nodes.h"

#include <QSignalSpy>
#include <QTest>

using namespace kg;

namespace {

// out = a * b: the same ports as math.scalar's a and out, with b limited to [0, 1].
class NarrowNode final : public Node {
public:
    bool configure(const ParamValues& p, QString*) override
    {
        b_ = p.scalar("b");
        return true;
    }
    void process(const FrameContext&, const PortIO& io) override { io.output<Scalar>(0) = io.input<Scalar>(0) * b_; }

private:
    double b_ = 0.5;
};

class VecOutNode final : public Node {
public:
    void process(const FrameContext&, const PortIO& io) override { io.output<Vec3>(0) = Vec3::Zero(); }
};

// Everything a document holds about its nodes, links and probes, in order.
void recordEvents(GraphDocument& doc, QObject* context, QStringList* log)
{
    QObject::connect(&doc, &GraphDocument::nodeAdded, context, [log](NodeId id) { *log << QString("nodeAdded %1").arg(id); });
    QObject::connect(&doc, &GraphDocument::nodeRemoved, context, [log](NodeId id) { *log << QString("nodeRemoved %1").arg(id); });
    QObject::connect(&doc, &GraphDocument::nodeMoved, context, [log](NodeId id) { *log << QString("nodeMoved %1").arg(id); });
    QObject::connect(&doc, &GraphDocument::linkAdded, context, [log](const Link& l) {
        *log << QString("linkAdded %1.%2>%3.%4").arg(l.fromNode).arg(l.fromPort).arg(l.toNode).arg(l.toPort);
    });
    QObject::connect(&doc, &GraphDocument::linkRemoved, context, [log](const Link& l) {
        *log << QString("linkRemoved %1.%2>%3.%4").arg(l.fromNode).arg(l.fromPort).arg(l.toNode).arg(l.toPort);
    });
    QObject::connect(&doc, &GraphDocument::probeAdded, context,
                     [log](NodeId id, const QString& port) { *log << QString("probeAdded %1.%2").arg(id).arg(port); });
    QObject::connect(&doc, &GraphDocument::probeRemoved, context,
                     [log](NodeId id, const QString& port) { *log << QString("probeRemoved %1.%2").arg(id).arg(port); });
}

} // namespace

class TestReplaceNode : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase()
    {
        using namespace kg::test;
        test::registerTestNodes(registry_);
        NodeTypeInfo narrow;
        narrow.typeName = "test.narrow";
        narrow.category = "Test";
        narrow.inputs = {port("a", typeId<Scalar>())};
        narrow.outputs = {port("out", typeId<Scalar>())};
        narrow.params = {scalarParam("b", 0.5, 0.0, 1.0, {}, "Gain, 0..1.")};
        narrow.create = factory<NarrowNode>();
        narrow.version = 3;
        QVERIFY(registry_.add(narrow));
        NodeTypeInfo vecOut;
        vecOut.typeName = "test.vec_out";
        vecOut.category = "Test";
        vecOut.inputs = {port("a", typeId<Scalar>())};
        vecOut.outputs = {port("out", typeId<Vec3>())};
        vecOut.create = factory<VecOutNode>();
        QVERIFY(registry_.add(vecOut));
    }

    void replacementTypesTakeEveryWire()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd s=test.sink lone=math.muladd",
                                 {"c.time->m.a", "m.out->s.x"}));
        const QStringList types = doc.replacementTypes(doc.findNode("m"));
        QVERIFY(std::is_sorted(types.begin(), types.end()));
        QVERIFY(!types.contains("math.muladd"));      // its own type
        QVERIFY(types.contains("math.scalar"));       // inputs a, b; output out (Scalar)
        QVERIFY(types.contains("test.narrow"));
        QVERIFY(!types.contains("test.vec_out"));     // out is a Vec3
        QVERIFY(!types.contains("math.unary"));       // no input a
        QVERIFY(!types.contains("time.clock"));       // no input a, no output out
        // Each listed type has the wired ports, with their value types.
        for (const QString& t : types) {
            const NodeTypeInfo* info = registry_.find(t);
            QVERIFY2(info->inputIndex("a") >= 0 && info->inputs[size_t(info->inputIndex("a"))].type == typeId<Scalar>(),
                     qPrintable(t));
            QVERIFY2(info->outputIndex("out") >= 0
                         && info->outputs[size_t(info->outputIndex("out"))].type == typeId<Scalar>(),
                     qPrintable(t));
        }
        // An unwired node can become any other type.
        QCOMPARE(doc.replacementTypes(doc.findNode("lone")).size(), registry_.typeNames().size() - 1);
        QVERIFY(doc.replacementTypes(9999).isEmpty());
        doc.applyInsertNode({50, "no.such", "ghost", {}});
        QVERIFY(doc.replacementTypes(50).isEmpty());   // its ports are unknown
    }

    void replaceKeepsIdNameLinksAndFittingParams()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd s=test.sink k=math.muladd",
                                 {"c.time->m.a", "m.out->s.x", "c.frame->k.a"}));
        const NodeId m = doc.findNode("m");
        QVERIFY(doc.setParam(m, "b", 3.0));
        QVERIFY(doc.setParam(m, "c", 5.0));
        QVERIFY(doc.moveNodes({{m, QPointF(120, 40)}}));
        QVERIFY(doc.setBypassed(m, true));
        const QList<Link> linksBefore = doc.links();
        const int steps = doc.undoStack()->count();

        QVERIFY(doc.replaceNode(m, "math.scalar"));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.undoStack()->text(steps), QString("Replace m with math.scalar"));
        const NodeRecord* r = doc.node(m);
        QVERIFY(r);
        QCOMPARE(r->type, QString("math.scalar"));
        QCOMPARE(r->name, QString("m"));
        QVERIFY(r->bypassed);
        QCOMPARE(doc.position(m), QPointF(120, 40));
        QCOMPARE(r->params.value("b").toDouble(), 3.0);   // math.scalar has b
        QVERIFY(!r->params.contains("c"));                 // and no c: dropped
        QCOMPARE(doc.links(), linksBefore);                // every wire, in its place
        QCOMPARE(doc.findNode("m"), m);

        // A value the new type's ParamSpec refuses is dropped; one it takes is kept;
        // the record gets the new type's registered version.
        doc.undoStack()->undo();
        QVERIFY(doc.replaceNode(m, "test.narrow"));
        QCOMPARE(doc.node(m)->typeVersion, 3);
        QVERIFY(!doc.node(m)->params.contains("b"));      // 3 is outside [0, 1]
        doc.undoStack()->undo();
        QCOMPARE(doc.node(m)->typeVersion, 1);
        QVERIFY(doc.setParam(m, "b", 0.25));
        QVERIFY(doc.replaceNode(m, "test.narrow"));
        QCOMPARE(doc.node(m)->params.value("b").toDouble(), 0.25);
    }

    void refusalsNameThePort()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd s=test.sink", {"c.time->m.a", "m.out->s.x"}));
        const NodeId m = doc.findNode("m");
        const QByteArray before = graphToJson(doc);
        const int steps = doc.undoStack()->count();
        QString why;
        QVERIFY(!doc.replaceNode(m, "test.vec_out", &why));
        QVERIFY2(why.contains("m.out") && why.contains("Vec3"), qPrintable(why));
        QVERIFY(!doc.replaceNode(m, "math.unary", &why));
        QVERIFY2(why.contains("m.a") && why.contains("no input 'a'"), qPrintable(why));
        QVERIFY(!doc.replaceNode(m, "no.such.type", &why));
        QVERIFY(why.contains("no.such.type"));
        QVERIFY(!doc.replaceNode(m, "math.muladd", &why));
        QVERIFY(why.contains("already"));
        QVERIFY(!doc.replaceNode(4242, "math.scalar", &why));
        QVERIFY(why.contains("4242"));
        QCOMPARE(doc.undoStack()->count(), steps);
        QCOMPARE(graphToJson(doc), before);

        // The example graph's regression node takes the yaw states, which an IK node
        // has no inputs for: the refusal names the first such wire. (Another swivel
        // estimator has them all: swivel_estimator.h, tst_swivel_interface.)
        GraphDocument sword(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph", sword).ok);
        const NodeId swivel = sword.findNode("swivel");
        QVERIFY(!sword.replacementTypes(swivel).contains("body.two_bone_ik"));
        QVERIFY(!sword.replaceNode(swivel, "body.two_bone_ik", &why));
        QVERIFY2(why.contains("swivel.upper_state") && why.contains("no input 'upper_state'"), qPrintable(why));
    }

    // Probes on an output the new type has (same value type) stay at their place in
    // the list; the others go. Signals: the node's links and probes removed, the node
    // removed and added, its position, links and kept probes back.
    void probesAndSignals()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter k=math.muladd s=test.sink", {"n.time->k.a", "n.frame->s.x"}));
        const NodeId n = doc.findNode("n"), k = doc.findNode("k");
        QVERIFY(doc.addProbe(n, "count"));   // time.clock has no "count": removed
        QVERIFY(doc.addProbe(k, "out"));
        QVERIFY(doc.addProbe(n, "time"));    // kept, after k.out
        QVERIFY(doc.moveNodes({{n, QPointF(0, 10)}}));
        QVERIFY(doc.replacementTypes(n).contains("time.clock"));

        QStringList log;
        QObject context;
        recordEvents(doc, &context, &log);
        QSignalSpy changed(&doc, &GraphDocument::changed);
        QVERIFY(doc.replaceNode(n, "time.clock"));
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{k, "out"}, {n, "time"}}));
        QVERIFY(changed.count() >= 1);
        const QString id = QString::number(n);
        const QStringList expected{
            "linkRemoved " + id + ".time>" + QString::number(k) + ".a",
            "linkRemoved " + id + ".frame>" + QString::number(doc.findNode("s")) + ".x",
            "probeRemoved " + id + ".count",
            "probeRemoved " + id + ".time",
            "nodeRemoved " + id,
            "nodeAdded " + id,
            "nodeMoved " + id,
            "linkAdded " + id + ".time>" + QString::number(k) + ".a",
            "linkAdded " + id + ".frame>" + QString::number(doc.findNode("s")) + ".x",
            "probeAdded " + id + ".time",
        };
        QCOMPARE(log, expected);

        log.clear();
        doc.undoStack()->undo();
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{n, "count"}, {k, "out"}, {n, "time"}}));
        QCOMPARE(doc.node(n)->type, QString("test.counter"));
        QCOMPARE(log.indexOf("nodeRemoved " + id) + 1, log.indexOf("nodeAdded " + id));
        QVERIFY(log.contains("probeAdded " + id + ".count"));
    }

    // Undo and redo restore type, version, parameters, links and probes exactly: the
    // saved file is byte-identical each way.
    void undoRedoRoundTripsTheFile()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd s=test.sink k=math.muladd",
                                 {"c.time->m.a", "m.out->s.x", "m.out->k.b"}));
        const NodeId m = doc.findNode("m");
        QVERIFY(doc.setParam(m, "b", 0.75));
        QVERIFY(doc.setParam(m, "c", -2.0));
        QVERIFY(doc.addProbe(m, "out"));
        QVERIFY(doc.addProbe(doc.findNode("c"), "time"));
        QVERIFY(doc.moveNodes({{m, QPointF(5, 6)}, {doc.findNode("c"), QPointF(-100, 0)}}));
        const QByteArray before = graphToJson(doc);
        QVERIFY(doc.replaceNode(m, "test.narrow"));
        const QByteArray after = graphToJson(doc);
        QVERIFY(after != before);
        QVERIFY(after.contains("\"typeVersion\": 3"));
        for (int i = 0; i < 2; ++i) {
            doc.undoStack()->undo();
            QCOMPARE(graphToJson(doc), before);
            doc.undoStack()->redo();
            QCOMPARE(graphToJson(doc), after);
        }
        // And the file loads back as it was written.
        GraphDocument copy(registry_);
        QVERIFY(loadGraphFromJson(after, "after.kgraph", copy).ok);
        QCOMPARE(graphToJson(copy), after);
    }

    // The runtime compiles the replaced node as its new type under the same id, with
    // the probe it kept tapped.
    void runtimeRunsTheNewType()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter k=math.muladd", {"n.time->k.a"}));
        const NodeId n = doc.findNode("n"), k = doc.findNode("k");
        QVERIFY(doc.setParam(k, "b", 2.0));
        QVERIFY(doc.addProbe(k, "out"));
        GraphRuntime rt(doc, 100.0);
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(5, 100.0);
        QVERIFY(doc.replaceNode(k, "test.narrow"));   // b = 2 is out of range: default 0.5
        QVERIFY(doc.addProbe(n, "time"));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(5, 100.0);
        rt.drainProbes();
        const ProbeHistory* h = rt.history(k, "out");
        QVERIFY(h);
        // The kept probe's history goes on through the swap: 5 samples of the muladd
        // (a * 2), then 5 of the new type (a * 0.5). Each offline run starts at frame 0.
        QCOMPARE(h->size(), 10u);
        const Plan* plan = rt.scheduler().currentPlan();
        QCOMPARE(plan->opInfo(std::size_t(plan->opIndexOf(k))).type, QString("test.narrow"));
        for (std::size_t i = 0; i < 5; ++i) {
            QCOMPARE(h->values(i)[0], (double(i) / 100.0) * 2.0);
            QCOMPARE(h->values(i + 5)[0], (double(i) / 100.0) * 0.5);
        }
    }
};

QTEST_GUILESS_MAIN(TestReplaceNode)
#include "tst_replace_node.moc"
