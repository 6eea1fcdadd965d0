// GraphDocument: every edit is undoable and signals; every refused connection has
// its typed reason; layout and probes are undoable document state; the undo stack's
// clean state is the saved state.
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "support/test_nodes.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

class TestDocument : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void addNodeUndoRedo()
    {
        GraphDocument doc(registry_);
        QSignalSpy added(&doc, &GraphDocument::nodeAdded);
        QSignalSpy removed(&doc, &GraphDocument::nodeRemoved);
        QSignalSpy changed(&doc, &GraphDocument::changed);
        const NodeId id = doc.addNode("math.muladd");
        QVERIFY(id != kInvalidNode);
        QCOMPARE(doc.node(id)->name, QString("muladd1"));
        QCOMPARE(added.count(), 1);
        QVERIFY(changed.count() >= 1);
        doc.undoStack()->undo();
        QVERIFY(!doc.node(id));
        QCOMPARE(removed.count(), 1);
        doc.undoStack()->redo();
        QVERIFY(doc.node(id));   // same id after redo
        QCOMPARE(doc.addNode("math.muladd"), id + 1);
        QCOMPARE(doc.node(id + 1)->name, QString("muladd2"));
    }

    void undoneRemovalsKeepTheLinkOrder()
    {
        // An undone removal or disconnection saves the same file as before it.
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd n=math.muladd s=test.sink",
                                 {"c.time->m.a", "c.time->n.a", "m.out->s.x", "c.dt->m.b", "n.out->m.c"}));
        const QList<Link> before = doc.links();
        QVERIFY(doc.removeNode(doc.findNode("n")));
        doc.undoStack()->undo();
        QCOMPARE(doc.links(), before);
        QVERIFY(doc.disconnectPorts(before[1]));
        doc.undoStack()->undo();
        QCOMPARE(doc.links(), before);
    }

    void addNodeRefusals()
    {
        GraphDocument doc(registry_);
        QString why;
        QCOMPARE(doc.addNode("no.such.type", {}, &why), kInvalidNode);
        QVERIFY(why.contains("no.such.type"));
        QVERIFY(doc.addNode("const.scalar", "k") != kInvalidNode);
        QCOMPARE(doc.addNode("const.scalar", "k", &why), kInvalidNode);
        QVERIFY(why.contains("already exists"));
        QCOMPARE(doc.addNode("const.scalar", "has.dot", &why), kInvalidNode);
        QVERIFY(why.contains("not a valid node name"));
        QCOMPARE(doc.undoStack()->count(), 1);   // refusals push nothing
    }

    void removeNodeRestoresLinks()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd s=test.sink", {"c.time->m.a", "m.out->s.x"}));
        const NodeId m = doc.findNode("m");
        QVERIFY(doc.setParam(m, "b", 3.0));
        QCOMPARE(doc.links().size(), 2);
        QVERIFY(doc.removeNode(m));
        QVERIFY(!doc.node(m));
        QCOMPARE(doc.links().size(), 0);
        doc.undoStack()->undo();
        QVERIFY(doc.node(m));
        QCOMPARE(doc.node(m)->name, QString("m"));
        QCOMPARE(doc.links().size(), 2);
        QCOMPARE(doc.paramValue(m, "b").toDouble(), 3.0);
        doc.undoStack()->redo();
        QCOMPARE(doc.links().size(), 0);
        QVERIFY(!doc.removeNode(12345));
    }

    void connectDisconnectUndo()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {}));
        const Link l{doc.findNode("c"), "time", doc.findNode("m"), "a"};
        QSignalSpy linkAdded(&doc, &GraphDocument::linkAdded);
        QSignalSpy linkRemoved(&doc, &GraphDocument::linkRemoved);
        QVERIFY(doc.connectPorts(l).ok());
        QCOMPARE(doc.links(), QList<Link>{l});
        QCOMPARE(linkAdded.count(), 1);
        doc.undoStack()->undo();
        QVERIFY(doc.links().isEmpty());
        doc.undoStack()->redo();
        QVERIFY(doc.disconnectPorts(l));
        QVERIFY(doc.links().isEmpty());
        QCOMPARE(linkRemoved.count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.links(), QList<Link>{l});
        QVERIFY(!doc.disconnectPorts({l.fromNode, "frame", l.toNode, "a"}));
    }

    void connectRefusals_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<int>("error");
        QTest::addColumn<QString>("mentions");
        QTest::newRow("type mismatch") << "t.value" << "m.a" << int(LinkError::TypeMismatch) << "Transform";
        QTest::newRow("cycle") << "m2.out" << "m.b" << int(LinkError::Cycle) << "cycle";
        QTest::newRow("input already driven") << "c.frame" << "m.a" << int(LinkError::InputAlreadyDriven) << "c.time";
        QTest::newRow("unknown output") << "c.nope" << "m.b" << int(LinkError::UnknownPort) << "nope";
        QTest::newRow("unknown input") << "c.time" << "m.nope" << int(LinkError::UnknownPort) << "nope";
        QTest::newRow("output used as input") << "c.time" << "m2.out" << int(LinkError::UnknownPort) << "out";
        QTest::newRow("same node") << "m.out" << "m.b" << int(LinkError::SameNode) << "itself";
        QTest::newRow("unknown node") << "ghost.out" << "m.b" << int(LinkError::UnknownNode) << "does not exist";
    }

    void connectRefusals()
    {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(int, error);
        QFETCH(QString, mentions);
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd m2=math.muladd t=const.transform",
                                 {"c.time->m.a", "m.out->m2.a"}));
        const int undoBefore = doc.undoStack()->count();
        const auto [fn, fp] = std::pair(from.section('.', 0, 0), from.section('.', 1));
        const auto [tn, tp] = std::pair(to.section('.', 0, 0), to.section('.', 1));
        const Link l{doc.findNode(fn), fp, doc.findNode(tn), tp};
        const LinkCheck check = doc.connectPorts(l);
        QCOMPARE(int(check.error), error);
        QVERIFY2(check.message.contains(mentions), qPrintable(check.message));
        QCOMPARE(doc.undoStack()->count(), undoBefore);
        QCOMPARE(doc.links().size(), 2);
    }

    void setParamValidatesAndAGestureIsOneStep()
    {
        GraphDocument doc(registry_);
        const NodeId osc = doc.addNode("time.oscillator");
        QSignalSpy spy(&doc, &GraphDocument::paramChanged);
        const int base = doc.undoStack()->count();
        {
            GraphDocument::Gesture drag(doc, "Set osc.frequency");   // a slider drag
            QVERIFY(doc.setParam(osc, "frequency", 2.0));
            QVERIFY(doc.setParam(osc, "frequency", 3.0));
            QVERIFY(doc.setParam(osc, "frequency", "4.5"));   // text from a command line
        }
        QCOMPARE(doc.paramValue(osc, "frequency").toDouble(), 4.5);
        QCOMPARE(doc.undoStack()->count(), base + 1);       // a drag is one undo step
        QCOMPARE(spy.count(), 3);
        doc.undoStack()->undo();
        QCOMPARE(doc.paramValue(osc, "frequency").toDouble(), 1.0);   // back to the default
        QVERIFY(!doc.node(osc)->params.contains("frequency"));
        QString why;
        QVERIFY(!doc.setParam(osc, "phase", 999.0, &why));
        QVERIFY2(why.contains("range"), qPrintable(why));
        QVERIFY(!doc.setParam(osc, "waveform", "zigzag", &why));
        QVERIFY(why.contains("sine"));
        QVERIFY(!doc.setParam(osc, "frequency", "fast", &why));
        QVERIFY(!doc.setParam(osc, "nope", 1.0, &why));
        QVERIFY(why.contains("nope"));
        QVERIFY(!doc.setParam(999, "frequency", 1.0, &why));
        QVERIFY(doc.setParam(osc, "waveform", "saw"));
        QCOMPARE(doc.paramValue(osc, "waveform").toString(), QString("saw"));
        // Outside a gesture each edit is its own step (nothing merges).
        const int before = doc.undoStack()->count();
        QVERIFY(doc.setParam(osc, "frequency", 6.0));
        QVERIFY(doc.setParam(osc, "frequency", 7.0));
        QCOMPARE(doc.undoStack()->count(), before + 2);
    }

    void renameNode()
    {
        GraphDocument doc(registry_);
        const NodeId a = doc.addNode("const.scalar", "a");
        doc.addNode("const.scalar", "b");
        QString why;
        QVERIFY(!doc.renameNode(a, "b", &why));
        QVERIFY(!doc.renameNode(a, "1bad", &why));
        QVERIFY(!doc.renameNode(a, "has.dot", &why));
        QVERIFY(doc.renameNode(a, "speed"));
        QCOMPARE(doc.findNode("speed"), a);
        doc.undoStack()->undo();
        QCOMPARE(doc.node(a)->name, QString("a"));
    }

    void clearEmptiesEverything()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        QVERIFY(doc.moveNodes({{doc.findNode("m"), QPointF(5, 5)}}));
        doc.addComment({"c", QRectF(0, 0, 1, 1)});
        QVERIFY(doc.addProbe(doc.findNode("m"), "out"));
        QSignalSpy probeRemoved(&doc, &GraphDocument::probeRemoved);
        doc.clear();
        QVERIFY(doc.nodeIds().isEmpty());
        QVERIFY(doc.links().isEmpty());
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.layout().positions.isEmpty());
        QVERIFY(doc.comments().isEmpty());
        QVERIFY(doc.probes().isEmpty());
        QCOMPARE(probeRemoved.count(), 1);
    }

    void moveNodesUndoRedo()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "a=const.scalar b=const.scalar", {}));
        const NodeId a = doc.findNode("a"), b = doc.findNode("b");
        const int base = doc.undoStack()->count();
        QSignalSpy moved(&doc, &GraphDocument::nodeMoved);
        QSignalSpy layoutChanged(&doc, &GraphDocument::layoutChanged);
        QSignalSpy changed(&doc, &GraphDocument::changed);
        QVERIFY(!doc.hasPosition(a));
        QVERIFY(doc.moveNodes({{a, QPointF(10, 20)}, {b, QPointF(30, 40)}}));
        QCOMPARE(doc.position(a), QPointF(10, 20));
        QCOMPARE(doc.position(b), QPointF(30, 40));
        QCOMPARE(doc.undoStack()->count(), base + 1);
        QCOMPARE(moved.count(), 2);
        QVERIFY(layoutChanged.count() >= 1);
        doc.undoStack()->undo();
        QVERIFY(!doc.hasPosition(a));   // back to no position at all
        QVERIFY(!doc.hasPosition(b));
        doc.undoStack()->redo();
        QCOMPARE(doc.position(b), QPointF(30, 40));
        QCOMPARE(changed.count(), 0);   // moving never recompiles

        // Refusals and no-ops push nothing.
        QVERIFY(!doc.moveNodes({}));
        QVERIFY(!doc.moveNodes({{a, QPointF(1, 1)}, {12345, QPointF(1, 1)}}));
        QCOMPARE(doc.position(a), QPointF(10, 20));
        QVERIFY(doc.moveNodes({{a, QPointF(10, 20)}}));
        QCOMPARE(doc.undoStack()->count(), base + 1);
    }

    void movesAreStepsAndAGestureIsOne()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "a=const.scalar b=const.scalar", {}));
        const NodeId a = doc.findNode("a"), b = doc.findNode("b");
        QVERIFY(doc.moveNodes({{a, QPointF(0, 0)}}));
        QVERIFY(doc.moveNodes({{b, QPointF(100, 0)}}));
        const int base = doc.undoStack()->count();
        // Many small moves in one gesture (nested ones join it): one undo step.
        {
            GraphDocument::Gesture drag(doc, "Move 2 nodes");
            for (int i = 1; i <= 5; ++i) {
                GraphDocument::Gesture inner(doc, "inner");
                QVERIFY(doc.moveNodes({{a, QPointF(i, i)}, {b, QPointF(100 + i, i)}}));
            }
        }
        QCOMPARE(doc.undoStack()->count(), base + 1);
        QCOMPARE(doc.undoStack()->text(base), QString("Move 2 nodes"));
        { GraphDocument::Gesture nothing(doc, "nothing"); }   // no edit: nothing pushed
        QCOMPARE(doc.undoStack()->count(), base + 1);
        // Two moves of the same selection outside a gesture (two drags): two steps.
        QVERIFY(doc.moveNodes({{a, QPointF(50, 50)}}));
        QVERIFY(doc.moveNodes({{a, QPointF(60, 60)}}));
        QCOMPARE(doc.undoStack()->count(), base + 3);
        QVERIFY(doc.moveNodes({{a, QPointF(70, 70)}, {b, QPointF(170, 70)}}));
        QCOMPARE(doc.undoStack()->count(), base + 4);
        doc.undoStack()->undo();
        QCOMPARE(doc.position(a), QPointF(60, 60));
        QCOMPARE(doc.position(b), QPointF(105, 5));
        doc.undoStack()->undo();   // the second drag of {a}
        QCOMPARE(doc.position(a), QPointF(50, 50));
        doc.undoStack()->undo();   // the first
        QCOMPARE(doc.position(a), QPointF(5, 5));
        doc.undoStack()->undo();   // the whole gesture of {a, b}
        QCOMPARE(doc.position(a), QPointF(0, 0));
        QCOMPARE(doc.position(b), QPointF(100, 0));
        // A save point ends a drag: the next move is its own step.
        doc.undoStack()->redo();
        doc.undoStack()->setClean();
        const int saved = doc.undoStack()->index();
        QVERIFY(doc.moveNodes({{a, QPointF(6, 6)}, {b, QPointF(106, 6)}}));
        QCOMPARE(doc.undoStack()->index(), saved + 1);
        QVERIFY(!doc.undoStack()->isClean());
        doc.undoStack()->undo();
        QCOMPARE(doc.position(a), QPointF(5, 5));
        QVERIFY(doc.undoStack()->isClean());
    }

    void commentsUndoRedo()
    {
        GraphDocument doc(registry_);
        QSignalSpy added(&doc, &GraphDocument::commentAdded);
        QSignalSpy edited(&doc, &GraphDocument::commentChanged);
        QSignalSpy removed(&doc, &GraphDocument::commentRemoved);
        QSignalSpy layoutChanged(&doc, &GraphDocument::layoutChanged);
        QSignalSpy changed(&doc, &GraphDocument::changed);
        const LayoutComment one{"one", QRectF(0, 0, 10, 10)}, two{"two", QRectF(20, 0, 10, 10)};
        QCOMPARE(doc.addComment(one), 0);
        QCOMPARE(doc.addComment(two), 1);
        QCOMPARE(added.count(), 2);
        QCOMPARE(added.last().at(0).toInt(), 1);
        QCOMPARE(doc.undoStack()->count(), 2);

        // Resizing is many edits of one comment in one gesture: one undo step.
        {
            GraphDocument::Gesture resize(doc, "Resize comment");
            for (int w = 11; w <= 15; ++w)
                QVERIFY(doc.setComment(0, {"one", QRectF(0, 0, w, 10)}));
        }
        QCOMPARE(doc.undoStack()->count(), 3);
        QCOMPARE(edited.count(), 5);
        QCOMPARE(edited.last().at(0).toInt(), 0);
        QCOMPARE(doc.comments()[0].rect.width(), 15.0);
        QVERIFY(doc.setComment(1, {"two!", two.rect}));   // another comment: a new step
        QCOMPARE(doc.undoStack()->count(), 4);
        QVERIFY(doc.setComment(1, {"two!", two.rect}));   // no change: nothing pushed
        QCOMPARE(doc.undoStack()->count(), 4);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.comments(), (QList<LayoutComment>{one, two}));

        QVERIFY(doc.removeComment(0));
        QCOMPARE(removed.count(), 1);
        QCOMPARE(removed.last().at(0).toInt(), 0);
        QCOMPARE(doc.comments(), QList<LayoutComment>{two});
        doc.undoStack()->undo();   // back in its place
        QCOMPARE(doc.comments(), (QList<LayoutComment>{one, two}));

        QVERIFY(!doc.setComment(2, one));
        QVERIFY(!doc.setComment(-1, one));
        QVERIFY(!doc.removeComment(5));
        QVERIFY(layoutChanged.count() >= 8);
        QCOMPARE(changed.count(), 0);   // comments never recompile
    }

    void probesUndoRedo()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        const NodeId c = doc.findNode("c"), m = doc.findNode("m");
        const int base = doc.undoStack()->count();
        QSignalSpy added(&doc, &GraphDocument::probeAdded);
        QSignalSpy removed(&doc, &GraphDocument::probeRemoved);
        QSignalSpy changed(&doc, &GraphDocument::changed);
        QSignalSpy layoutChanged(&doc, &GraphDocument::layoutChanged);
        QVERIFY(doc.addProbe(m, "out"));
        QVERIFY(doc.addProbe(c, "time"));
        QVERIFY(doc.addProbe(m, "out"));   // each port once: nothing pushed
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{m, "out"}, {c, "time"}}));
        QVERIFY(doc.hasProbe(c, "time"));
        QCOMPARE(doc.undoStack()->count(), base + 2);
        QCOMPARE(added.count(), 2);
        QCOMPARE(added.first().at(0).value<NodeId>(), m);
        QCOMPARE(added.first().at(1).toString(), QString("out"));
        QCOMPARE(changed.count(), 2);   // a probe is a plan tap

        QVERIFY(doc.removeProbe(m, "out"));
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{c, "time"}}));
        QCOMPARE(removed.count(), 1);
        QCOMPARE(removed.first().at(0).value<NodeId>(), m);
        QCOMPARE(removed.first().at(1).toString(), QString("out"));
        QCOMPARE(changed.count(), 3);
        doc.undoStack()->undo();   // back first in the list
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{m, "out"}, {c, "time"}}));
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QVERIFY(doc.probes().isEmpty());
        doc.undoStack()->redo();
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{m, "out"}}));
        QCOMPARE(layoutChanged.count(), 0);   // probes are not layout

        QString why;
        QVERIFY(!doc.removeProbe(c, "time"));
        QVERIFY(!doc.addProbe(m, "nope", &why));
        QVERIFY2(why.contains("m.nope") && why.contains("math.muladd"), qPrintable(why));
        QVERIFY(!doc.addProbe(m, "a", &why));   // an input is no output
        QVERIFY2(why.contains("m.a"), qPrintable(why));
        QVERIFY(!doc.addProbe(999, "out", &why));
        QVERIFY2(why.contains("999"), qPrintable(why));
    }

    void probeOnUnknownTypeIsKept()
    {
        GraphDocument doc(registry_);
        NodeRecord r;
        r.id = 1;
        r.type = "plugin.fancy";
        r.name = "fancy";
        doc.applyInsertNode(r);
        QVERIFY(!doc.typeOf(1));
        QVERIFY(doc.addProbe(1, "whatever"));   // cannot be checked; kept for the round trip
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{1, "whatever"}}));
    }

    void removeNodeTakesLayoutAndProbesInOneStep()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd s=test.sink", {"c.time->m.a", "m.out->s.x"}));
        const NodeId c = doc.findNode("c"), m = doc.findNode("m"), s = doc.findNode("s");
        QVERIFY(doc.moveNodes({{c, QPointF(0, 0)}, {m, QPointF(200, 0)}, {s, QPointF(400, 0)}}));
        QVERIFY(doc.addProbe(c, "time"));
        QVERIFY(doc.addProbe(m, "out"));
        QVERIFY(doc.addProbe(c, "frame"));
        const QList<ProbeRef> probes = doc.probes();
        const QList<Link> links = doc.links();
        const int base = doc.undoStack()->count();
        QSignalSpy probeRemoved(&doc, &GraphDocument::probeRemoved);

        QVERIFY(doc.removeNode(m));
        QCOMPARE(doc.undoStack()->count(), base + 1);
        QVERIFY(!doc.hasPosition(m));
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{c, "time"}, {c, "frame"}}));
        QCOMPARE(probeRemoved.count(), 1);
        QVERIFY(doc.links().isEmpty());

        doc.undoStack()->undo();   // one step brings back links, position and probes
        QVERIFY(doc.node(m));
        QCOMPARE(doc.position(m), QPointF(200, 0));
        QCOMPARE(doc.probes(), probes);   // in their places
        QCOMPARE(doc.links(), links);
        doc.undoStack()->redo();
        QVERIFY(!doc.hasPosition(m));
        QCOMPARE(doc.probes().size(), 2);
        // Undoing back past the node's creation leaves nothing of it.
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(doc.nodeIds().isEmpty());
        QVERIFY(doc.layout().positions.isEmpty());
        QVERIFY(doc.probes().isEmpty());
    }

    void renameKeepsLayoutAndProbes()
    {
        GraphDocument doc(registry_);
        const NodeId m = doc.addNode("math.muladd", "m");
        QVERIFY(doc.moveNodes({{m, QPointF(3, 4)}}));
        QVERIFY(doc.addProbe(m, "out"));
        QVERIFY(doc.renameNode(m, "gain"));
        QCOMPARE(doc.position(m), QPointF(3, 4));
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{m, "out"}}));
        QCOMPARE(doc.describePort(m, "out"), QString("gain.out"));
        doc.undoStack()->undo();
        QCOMPARE(doc.position(m), QPointF(3, 4));
        QCOMPARE(doc.probes(), (QList<ProbeRef>{{m, "out"}}));
    }

    void cleanStateIsSavedState()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath("g.kgraph");
        GraphDocument doc(registry_);
        QVERIFY(doc.undoStack()->isClean());
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        const NodeId c = doc.findNode("c"), m = doc.findNode("m");
        QVERIFY(doc.moveNodes({{c, QPointF(-10, 5)}, {m, QPointF(150.5, 5)}}));
        doc.addComment({"timing", QRectF(-20, -20, 300, 60)});
        QVERIFY(doc.addProbe(m, "out"));
        QVERIFY(doc.addProbe(c, "time"));
        QVERIFY(!doc.undoStack()->isClean());
        QString error;
        QVERIFY2(saveGraph(path, doc, &error), qPrintable(error));
        QVERIFY(doc.undoStack()->isClean());
        QVERIFY(doc.moveNodes({{c, QPointF(0, 0)}}));   // a move is an unsaved edit too
        QVERIFY(!doc.undoStack()->isClean());
        doc.undoStack()->undo();
        QVERIFY(doc.undoStack()->isClean());

        GraphDocument loaded(registry_);
        QVERIFY(loaded.addNode("const.scalar") != kInvalidNode);   // an edit, replaced by the load
        QVERIFY(!loaded.undoStack()->isClean());
        const GraphLoadResult r = loadGraph(path, loaded);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QVERIFY(loaded.undoStack()->isClean());
        QCOMPARE(loaded.undoStack()->count(), 0);
        QCOMPARE(loaded.layout().positions, doc.layout().positions);
        QCOMPARE(loaded.comments(), doc.comments());
        QCOMPARE(loaded.probes(), doc.probes());
        QCOMPARE(graphToJson(loaded), graphToJson(doc));
        QVERIFY(loaded.removeProbe(m, "out"));
        QVERIFY(!loaded.undoStack()->isClean());

        // A failed load leaves an empty, clean document.
        QVERIFY(!loadGraph(dir.filePath("absent.kgraph"), loaded).ok);
        QVERIFY(loaded.undoStack()->isClean());
        QVERIFY(loaded.probes().isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "tst_document.moc"
