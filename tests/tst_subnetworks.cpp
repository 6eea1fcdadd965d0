// Subnetworks (editor layout): collapse and explode as single undo steps, removal of
// members, the crossing ports, the graph file (round trip, byte-identical re-save,
// bad files with their JSON paths), and the plan: a graph compiles to the same plan
// with and without its subnetworks.
#include "graph/compiler.h"
#include "graph/graph_file.h"
#include "graph/subnetwork_commands.h"
#include "graph/subnetwork_ports.h"
#include "support/test_nodes.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

namespace {

// a -> b -> c -> d, and a -> d.b: collapsing {b, c} crosses a.time (in) and c.out (out).
bool buildChain(GraphDocument& doc)
{
    return test::buildGraph(doc, "a=time.clock b=math.muladd c=math.muladd d=math.muladd",
                            {"a.time->b.a", "b.out->c.a", "c.out->d.a", "a.time->d.b", "a.time->c.b"});
}

QByteArray graphJson(const QByteArray& subnetworks)
{
    return R"({"format": "kinegraph-graph", "version": 1,
               "nodes": [{"id": 1, "type": "math.muladd", "name": "m1"}, {"id": 2, "type": "math.muladd", "name": "m2"},
                         {"id": 3, "type": "math.muladd", "name": "m3"}],
               "links": [], "layout": {"subnetworks": )"
        + subnetworks + "}}";
}

// Op order, types, names and each op's slots: what the scheduler runs.
QStringList planSignature(const Plan& plan)
{
    QStringList out;
    for (std::size_t i = 0; i < plan.opCount(); ++i) {
        const Plan::OpInfo& op = plan.opInfo(i);
        QStringList ins, outs;
        for (int s : op.inputSlots)
            ins << QString::number(s);
        for (int s : op.outputSlots)
            outs << QString::number(s);
        out << QStringLiteral("%1 %2 in[%3] out[%4]").arg(op.type, op.name, ins.join(','), outs.join(','));
    }
    return out;
}

} // namespace

class TestSubnetworks : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void collapseIsOneUndoStep()
    {
        GraphDocument doc(registry_);
        QVERIFY(buildChain(doc));
        const int before = doc.undoStack()->count();
        QSignalSpy changed(&doc, &GraphDocument::changed);
        QSignalSpy added(&doc, &GraphDocument::subnetworkAdded);
        const NodeId b = doc.findNode("b"), c = doc.findNode("c");
        const int id = collapseIntoSubnetwork(doc, {c, b, c}, "Middle", QPointF(10, 20));
        QVERIFY(id > 0);
        QCOMPARE(doc.undoStack()->count(), before + 1);
        QCOMPARE(added.size(), 1);
        QCOMPARE(changed.size(), 0);   // layout only: no recompile
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{b, c}));
        QCOMPARE(doc.subnetwork(id)->name, QStringLiteral("Middle"));
        QCOMPARE(doc.subnetworkOf(b), id);
        QCOMPARE(doc.subnetworkOf(doc.findNode("a")), 0);
        doc.undoStack()->undo();
        QVERIFY(doc.subnetworks().isEmpty());
        QCOMPARE(doc.subnetworkOf(b), 0);
        doc.undoStack()->redo();
        QCOMPARE(doc.subnetworks().size(), 1);
        QCOMPARE(doc.subnetworks().first().members, (QList<NodeId>{b, c}));
        QCOMPARE(changed.size(), 0);
    }

    void collapseRefusals()
    {
        GraphDocument doc(registry_);
        QVERIFY(buildChain(doc));
        const int before = doc.undoStack()->count();
        QString why;
        QCOMPARE(collapseIntoSubnetwork(doc, {}, "x", {}, &why), 0);
        QVERIFY(!why.isEmpty());
        QCOMPARE(collapseIntoSubnetwork(doc, {99}, "x", {}, &why), 0);
        QVERIFY(why.contains("99"));
        QVERIFY(collapseIntoSubnetwork(doc, {doc.findNode("b")}, "first", {}) > 0);
        QCOMPARE(collapseIntoSubnetwork(doc, {doc.findNode("b"), doc.findNode("c")}, "second", {}, &why), 0);
        QVERIFY2(why.contains("b") && why.contains("first"), qPrintable(why));
        QCOMPARE(doc.undoStack()->count(), before + 1);
        // An empty name gets one.
        const int other = collapseIntoSubnetwork(doc, {doc.findNode("d")}, "  ", {});
        QCOMPARE(doc.subnetwork(other)->name, QStringLiteral("Subnetwork %1").arg(other));
    }

    void explodeRenameMoveAreUndoable()
    {
        GraphDocument doc(registry_);
        QVERIFY(buildChain(doc));
        const int id = collapseIntoSubnetwork(doc, {doc.findNode("b"), doc.findNode("c")}, "Middle", {});
        const LayoutSubnetwork made = *doc.subnetwork(id);
        QVERIFY(renameSubnetwork(doc, id, "Core"));
        QVERIFY(!renameSubnetwork(doc, id, "Core"));
        {
            GraphDocument::Gesture drag(doc, "Move Core");   // a drag: one step
            QVERIFY(moveSubnetwork(doc, id, QPointF(5, 5)));
            QVERIFY(moveSubnetwork(doc, id, QPointF(50, 50)));
        }
        const int steps = doc.undoStack()->count();
        QVERIFY(explodeSubnetwork(doc, id));
        QVERIFY(!explodeSubnetwork(doc, id));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(doc.subnetworks().isEmpty());
        doc.undoStack()->undo();   // explode
        QCOMPARE(doc.subnetwork(id)->position, QPointF(50, 50));
        doc.undoStack()->undo();   // both moves
        QCOMPARE(doc.subnetwork(id)->position, QPointF());
        doc.undoStack()->undo();   // rename
        QCOMPARE(*doc.subnetwork(id), made);
    }

    void removingMembers()
    {
        GraphDocument doc(registry_);
        QVERIFY(buildChain(doc));
        const NodeId b = doc.findNode("b"), c = doc.findNode("c");
        const int id = collapseIntoSubnetwork(doc, {b, c}, "Middle", {});
        const QByteArray saved = graphToJson(doc);
        QVERIFY(doc.removeNode(b));
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{c}));
        // The last member takes the subnetwork with it, in the same step.
        const int steps = doc.undoStack()->count();
        QVERIFY(doc.removeNode(c));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(doc.subnetworks().isEmpty());
        doc.undoStack()->undo();
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{c}));
        doc.undoStack()->undo();
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{b, c}));
        QCOMPARE(graphToJson(doc), saved);
        // Replacing a member keeps it in its subnetwork.
        const QStringList types = doc.replacementTypes(b);
        if (!types.isEmpty()) {
            QVERIFY(doc.replaceNode(b, types.first()));
            QCOMPARE(doc.subnetworkOf(b), id);
        }
    }

    void portsAreTheCrossingSources()
    {
        GraphDocument doc(registry_);
        QVERIFY(buildChain(doc));
        const NodeId a = doc.findNode("a"), b = doc.findNode("b"), c = doc.findNode("c");
        const SubnetworkPorts p = subnetworkPorts(doc, {b, c});
        // a.time feeds b.a and c.b: one input; c.out leaves: one output; b.out -> c.a stays inside.
        QCOMPARE(p.inputs, (QList<ProbeRef>{{a, "time"}}));
        QCOMPARE(p.outputs, (QList<ProbeRef>{{c, "out"}}));
    }

    void fileRoundTrip()
    {
        GraphDocument doc(registry_);
        QVERIFY(buildChain(doc));
        for (NodeId id : doc.nodeIds())
            doc.moveNodes({{id, QPointF(100.0 * id, 0)}});
        const int id = collapseIntoSubnetwork(doc, {doc.findNode("b"), doc.findNode("c")}, "Middle ▸ part",
                                              QPointF(150.5, -20));
        QTemporaryDir dir;
        const QString path = dir.filePath("g.kgraph");
        QString why;
        QVERIFY2(saveGraph(path, doc, &why), qPrintable(why));
        GraphDocument back(registry_);
        const GraphLoadResult r = loadGraph(path, back);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QCOMPARE(back.subnetworks(), doc.subnetworks());
        QCOMPARE(back.subnetwork(id)->name, QStringLiteral("Middle ▸ part"));
        QCOMPARE(graphToJson(back), graphToJson(doc));
        QVERIFY(back.undoStack()->isClean());
        // A graph without subnetworks writes no "subnetworks" key.
        QVERIFY(explodeSubnetwork(doc, id));
        QVERIFY(!graphToJson(doc).contains("subnetworks"));
    }

    void badFiles_data()
    {
        QTest::addColumn<QByteArray>("subnetworks");
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("message");
        QTest::newRow("not an array") << QByteArray(R"({})") << "$.layout.subnetworks" << "array";
        QTest::newRow("not an object") << QByteArray(R"([3])") << "$.layout.subnetworks[0]" << "expected";
        QTest::newRow("bad id") << QByteArray(R"([{"id": 0, "name": "s", "members": [1], "position": [0, 0]}])")
                                << "$.layout.subnetworks[0].id" << "positive integer";
        QTest::newRow("id twice")
            << QByteArray(R"([{"id": 1, "name": "s", "members": [1], "position": [0, 0]},
                              {"id": 1, "name": "t", "members": [2], "position": [0, 0]}])")
            << "$.layout.subnetworks[1].id" << "used by another";
        QTest::newRow("no name") << QByteArray(R"([{"id": 1, "members": [1], "position": [0, 0]}])")
                                 << "$.layout.subnetworks[0].name" << "name";
        QTest::newRow("bad position") << QByteArray(R"([{"id": 1, "name": "s", "members": [1], "position": [0]}])")
                                      << "$.layout.subnetworks[0].position" << "[x, y]";
        QTest::newRow("no members") << QByteArray(R"([{"id": 1, "name": "s", "members": [], "position": [0, 0]}])")
                                    << "$.layout.subnetworks[0].members" << "non-empty";
        QTest::newRow("missing node")
            << QByteArray(R"([{"id": 1, "name": "s", "members": [1, 2, 7], "position": [0, 0]}])")
            << "$.layout.subnetworks[0].members[2]" << "no node with id 7";
        QTest::newRow("member twice")
            << QByteArray(R"([{"id": 1, "name": "s", "members": [2, 2], "position": [0, 0]}])")
            << "$.layout.subnetworks[0].members[1]" << "listed twice";
        QTest::newRow("node in two")
            << QByteArray(R"([{"id": 1, "name": "s", "members": [1, 2], "position": [0, 0]},
                              {"id": 2, "name": "t", "members": [3, 2], "position": [0, 0]}])")
            << "$.layout.subnetworks[1].members[1]" << "already in subnetwork 1";
    }

    void badFiles()
    {
        QFETCH(QByteArray, subnetworks);
        QFETCH(QString, path);
        QFETCH(QString, message);
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(graphJson(subnetworks), "bad.kgraph", doc);
        QVERIFY(!r.ok);
        QCOMPARE(r.errors.first().jsonPath, path);
        QVERIFY2(r.errors.first().message.contains(message), qPrintable(r.errors.first().message));
        QVERIFY2(r.errorText().startsWith("bad.kgraph: " + path), qPrintable(r.errorText()));
        QVERIFY(doc.nodeIds().isEmpty());
        QVERIFY(doc.subnetworks().isEmpty());
    }

    void membersLoadAscending()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 4, "name": "s", "members": [3, 1], "position": [1, 2]}])"), "ok.kgraph", doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QCOMPARE(doc.subnetwork(4)->members, (QList<NodeId>{1, 3}));   // kept ascending
        QCOMPARE(doc.nextSubnetworkId(), 5);
    }

    // The plan of every example with a subnetwork equals the plan of the same graph
    // with its subnetworks exploded: the compiler never sees them.
    void planEqualsTheFlatGraphs_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* f : {"sword.kgraph", "sword-paper.kgraph", "bat.kgraph"})
            QTest::newRow(f) << QString::fromLatin1(f);
    }

    void planEqualsTheFlatGraphs()
    {
        QFETCH(QString, file);
        GraphDocument grouped(registry_);
        const GraphLoadResult r = loadGraph(KG_SOURCE_DIR "/examples/graphs/" + file, grouped);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        if (grouped.subnetworks().isEmpty())   // make one when the example has none
            QVERIFY(collapseIntoSubnetwork(grouped, {grouped.findNode("truth")}, "Truth ghost", {}) > 0);
        GraphDocument flat(registry_);
        QVERIFY(loadGraphFromJson(graphToJson(grouped), "flat", flat).ok);
        flat.setBaseDirectory(grouped.baseDirectory());
        while (!flat.subnetworks().isEmpty())
            QVERIFY(explodeSubnetwork(flat, flat.subnetworks().first().id));
        QVERIFY(!grouped.subnetworks().isEmpty());
        QCOMPARE(flat.links(), grouped.links());
        auto a = test::compileOrFail(grouped, nullptr, 120.0);
        auto b = test::compileOrFail(flat, nullptr, 120.0);
        QVERIFY(a && b);
        QCOMPARE(a->opCount(), b->opCount());
        QCOMPARE(a->slotCount(), b->slotCount());
        QCOMPARE(planSignature(*a), planSignature(*b));
        QCOMPARE(a->dump(), b->dump());
    }
};

QTEST_GUILESS_MAIN(TestSubnetworks)
#include "tst_subnetworks.moc"
