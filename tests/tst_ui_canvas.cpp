// The canvas (ui/canvas): the scene is a view of the document; every gesture on the
// view (Tab palette, wire drags, keys, node drags) is a document command, refused
// wires say why where the user is looking and change nothing, and the whole history
// undoes to an empty document and redoes to an identical one. Offscreen platform;
// mouse and keys through QTest on the view's viewport.
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/canvas/comment_item.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/node_palette.h"
#include "ui/canvas/wire_item.h"

#include <QApplication>
#include <QClipboard>
#include <QMimeData>
#include <QLineEdit>
#include <QTest>

using namespace kg;
using namespace kg::ui;

namespace {

struct Canvas {
    GraphDocument& doc;
    GraphScene scene;
    GraphView view;
    explicit Canvas(GraphDocument& d) : doc(d), scene(d), view(&scene)
    {
        view.resize(1400, 900);
        view.show();
        view.resetTransform();
        view.centerOn(QPointF(500, 300));
        view.setFocus();
    }
    QPoint at(const QPointF& scenePos) const { return view.mapFromScene(scenePos); }
    QPoint port(NodeId id, PortSide side, const QString& name) const
    {
        return at(scene.nodeItem(id)->portScenePos(side, name));
    }
    void drag(const QPoint& from, const QPoint& to, Qt::MouseButton button = Qt::LeftButton)
    {
        QWidget* vp = view.viewport();
        QTest::mousePress(vp, button, {}, from);
        const int steps = 6;
        for (int i = 1; i <= steps; ++i)
            QTest::mouseMove(vp, from + (to - from) * i / steps);
        QTest::mouseRelease(vp, button, {}, to);
    }
    // Tab at a scene position, type the query, Enter: the node added there.
    NodeId addByPalette(const QPointF& scenePos, const QString& query, const QString& expectType)
    {
        QCursor::setPos(view.viewport()->mapToGlobal(at(scenePos)));
        QTest::keyClick(&view, Qt::Key_Tab);
        NodePalette* p = view.palette();
        if (!p->isVisible())
            return kInvalidNode;
        QTest::keyClicks(p->searchField(), query);
        if (p->currentType() != expectType)
            return kInvalidNode;
        const QList<NodeId> before = doc.nodeIds();
        QTest::keyClick(p->searchField(), Qt::Key_Return);
        const QList<NodeId> after = doc.nodeIds();
        return after.size() == before.size() + 1 ? after.last() : kInvalidNode;
    }
};

QString examplePath(const QString& name) { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/") + name; }

} // namespace

class TestUiCanvas : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void sceneMirrorsTheDocument()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        GraphScene scene(doc);
        QCOMPARE(int(doc.nodeIds().size()), 17);   // the pipeline, and body.truth_pose for the ghost
        for (NodeId id : doc.nodeIds()) {
            QVERIFY(scene.nodeItem(id));
            QCOMPARE(scene.nodeItem(id)->pos(), doc.position(id));
        }
        QCOMPARE(scene.wireCount(), int(doc.links().size()));
        QVERIFY(scene.commentItem(0));
        // Every wire starts at its output's circle and ends at its input's.
        for (const Link& l : doc.links()) {
            const WireItem* w = scene.wireItem(l);
            QVERIFY(w);
            QCOMPARE(w->path().elementAt(0), scene.nodeItem(l.fromNode)->portScenePos(PortSide::Output, l.fromPort));
            const QPainterPath p = w->path();
            QCOMPARE(QPointF(p.elementAt(p.elementCount() - 1)), scene.nodeItem(l.toNode)->portScenePos(PortSide::Input, l.toPort));
        }
        // Document edits show at once; undo brings them back.
        const NodeId take = doc.findNode("take");
        QVERIFY(doc.removeNode(take));
        QVERIFY(!scene.nodeItem(take));
        QCOMPARE(scene.wireCount(), int(doc.links().size()));
        doc.undoStack()->undo();
        QVERIFY(scene.nodeItem(take));
        QCOMPARE(scene.wireCount(), int(doc.links().size()));
        QVERIFY(doc.renameNode(take, "player"));
        QCOMPARE(scene.nodeItem(take)->geometry().size.isValid(), true);
        QVERIFY(doc.setBypassed(take, true));
        QVERIFY(scene.nodeItem(take)->bypassed());
        QVERIFY(doc.moveNodes({{take, QPointF(-300, 40)}}));
        QCOMPARE(scene.nodeItem(take)->pos(), QPointF(-300, 40));
    }

    void portTooltipsGiveTypeAndUnit()
    {
        GraphDocument doc(registry_);
        const NodeId id = doc.addNode("body.segment");
        GraphScene scene(doc);
        const NodeGeometry& g = scene.nodeItem(id)->geometry();
        QVERIFY(!g.inputs.isEmpty());
        for (const PortRow& row : g.inputs + g.outputs)
            QVERIFY2(!row.typeName.isEmpty(), qPrintable(row.name));
        QCOMPARE(g.inputs[0].name, QString("tracker"));
        QCOMPARE(g.inputs[0].typeName, QString("TrackerSample"));
        QVERIFY(g.inputs[0].description.contains("metres"));
    }

    void paletteSearch()
    {
        // Words match type name, palette name, category and description; name first.
        const QStringList take = matchNodeTypes(registry_, "take");
        QVERIFY(!take.isEmpty());
        // The two whose names start with it (Take Player, Take Recorder) before the rest.
        QVERIFY(take.size() > 2);
        QCOMPARE(QSet<QString>(take.begin(), take.begin() + 2), QSet<QString>({"source.take", "io.take_recorder"}));
        QVERIFY(matchNodeTypes(registry_, "two bone").contains("body.two_bone_ik"));
        QVERIFY(matchNodeTypes(registry_, "law of cosines").contains("body.two_bone_ik"));   // description
        QVERIFY(matchNodeTypes(registry_, "Vector").contains("vec3.scale"));                 // category
        QVERIFY(matchNodeTypes(registry_, "zzzz nothing").isEmpty());
        // A filter keeps only types with a port of that type on the wanted side.
        const QStringList takesBody = matchNodeTypes(registry_, "", PortFilter{"Body", true});
        QVERIFY(takesBody.contains("body.segment"));
        QVERIFY(!takesBody.contains("source.take"));
        for (const QString& t : takesBody) {
            bool has = false;
            for (const PortSpec& p : registry_.find(t)->inputs)
                has = has || TypeTable::instance().find(p.type)->name == "Body";
            QVERIFY2(has, qPrintable(t));
        }
    }

    // The issue's first acceptance test: the sword pipeline's first five nodes built
    // from an empty document with the Tab palette and wire drags, then undone to an
    // empty document and redone to an identical one.
    void buildSwordPipelineStartByHand()
    {
        GraphDocument doc(registry_);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const NodeId take = c.addByPalette({100, 100}, "take player", "source.take");
        QVERIFY(take != kInvalidNode);
        QCOMPARE(doc.position(take), c.view.mapToScene(c.at({100, 100})));
        QCOMPARE(doc.undoStack()->count(), 1);   // add + place: one step
        const NodeId performer = c.addByPalette({100, 480}, "performer", "body.performer");
        QVERIFY(performer != kInvalidNode);
        QList<NodeId> segments;
        for (int i = 0; i < 3; ++i) {
            const NodeId s = c.addByPalette({420, 60 + 150.0 * i}, "body segment", "body.segment");
            QVERIFY(s != kInvalidNode);
            segments << s;
        }
        // Names as the example has them (F2 in place).
        const QStringList names{"take", "performer", "shoulder", "waist", "tool"};
        const QList<NodeId> ids{take, performer, segments[0], segments[1], segments[2]};
        for (int i = 0; i < 5; ++i) {
            c.scene.selectNodes({ids[i]});
            QTest::keyClick(&c.view, Qt::Key_F2);
            QLineEdit* editor = c.view.renameEditor();
            QVERIFY(editor && editor->isVisible());
            editor->selectAll();
            QTest::keyClicks(editor, names[i]);
            QTest::keyClick(editor, Qt::Key_Return);
            QCOMPARE(doc.node(ids[i])->name, names[i]);
        }
        for (int i = 0; i < 3; ++i) {
            QVERIFY(doc.setParam(segments[i], "segment", names[2 + i]));
            c.drag(c.port(take, PortSide::Output, names[2 + i]), c.port(segments[i], PortSide::Input, "tracker"));
            // From the input back to the output works too.
            c.drag(c.port(segments[i], PortSide::Input, "body"), c.port(performer, PortSide::Output, "body"));
        }
        QCOMPARE(int(doc.links().size()), 6);
        // The same wiring as examples/graphs/sword-paper.kgraph's first five nodes.
        GraphDocument example(registry_);
        QVERIFY(loadGraph(examplePath("sword-paper.kgraph"), example).ok);
        for (const Link& l : example.links()) {
            const QString from = example.node(l.fromNode)->name, to = example.node(l.toNode)->name;
            if (!names.contains(from) || !names.contains(to))
                continue;
            QVERIFY2(doc.links().contains(Link{doc.findNode(from), l.fromPort, doc.findNode(to), l.toPort}),
                     qPrintable(from + "." + l.fromPort + " -> " + to + "." + l.toPort));
        }
        for (const QString& n : names)
            QCOMPARE(doc.node(doc.findNode(n))->type, example.node(example.findNode(n))->type);

        // A refused wire says why, at the drop, and changes nothing.
        const NodeId grip = c.addByPalette({760, 200}, "tool grip", "body.tool_grip");
        QVERIFY(grip != kInvalidNode);
        const int steps = doc.undoStack()->count();
        const QList<Link> links = doc.links();
        c.drag(c.port(take, PortSide::Output, "take_frame"), c.port(grip, PortSide::Input, "tool"));
        QVERIFY2(c.scene.lastMessage().contains("takes Transform"), qPrintable(c.scene.lastMessage()));
        QCOMPARE(doc.links(), links);
        QCOMPARE(doc.undoStack()->count(), steps);
        c.drag(c.port(take, PortSide::Output, "waist"), c.port(segments[0], PortSide::Input, "tracker"));
        QVERIFY2(c.scene.lastMessage().contains("already", Qt::CaseInsensitive), qPrintable(c.scene.lastMessage()));
        QCOMPARE(doc.links(), links);
        c.drag(c.port(take, PortSide::Output, "waist"), c.port(take, PortSide::Output, "tool"));
        QVERIFY(c.scene.lastMessage().contains("both outputs"));
        QCOMPARE(doc.undoStack()->count(), steps);

        // Undo everything to an empty document; redo to an identical one.
        const QByteArray built = graphToJson(doc);
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(doc.nodeIds().isEmpty());
        QCOMPARE(c.scene.wireCount(), 0);
        QVERIFY(c.scene.items().isEmpty() || c.scene.selectedNodes().isEmpty());
        while (doc.undoStack()->canRedo())
            doc.undoStack()->redo();
        QCOMPARE(graphToJson(doc), built);
        for (NodeId id : doc.nodeIds())
            QCOMPARE(c.scene.nodeItem(id)->pos(), doc.position(id));
    }

    void wireDroppedOnEmptyCanvasOffersCompatibleTypes()
    {
        GraphDocument doc(registry_);
        const NodeId performer = doc.addNode("body.performer");
        QVERIFY(doc.moveNodes({{performer, QPointF(0, 0)}}));
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const int steps = doc.undoStack()->count();
        c.drag(c.port(performer, PortSide::Output, "body"), c.at({600, 200}));
        NodePalette* p = c.view.palette();
        QVERIFY(p->isVisible());
        for (const QString& t : p->listedTypes()) {
            bool has = false;
            for (const PortSpec& port : registry_.find(t)->inputs)
                has = has || TypeTable::instance().find(port.type)->name == "Body";
            QVERIFY2(has, qPrintable(t));
        }
        QTest::keyClicks(p->searchField(), "tool grip");
        QCOMPARE(p->currentType(), QString("body.tool_grip"));
        QTest::keyClick(p->searchField(), Qt::Key_Return);
        const NodeId grip = doc.findNode("tool_grip1");
        QVERIFY(grip != kInvalidNode);
        QVERIFY(doc.links().contains(Link{performer, "body", grip, "body"}));
        QCOMPARE(doc.undoStack()->count(), steps + 1);   // add, place and connect: one step
        doc.undoStack()->undo();
        QVERIFY(doc.findNode("tool_grip1") == kInvalidNode);
        QVERIFY(doc.links().isEmpty());
    }

    void pickUpAWireFromItsInput()
    {
        GraphDocument doc(registry_);
        const NodeId k = doc.addNode("const.scalar");
        const NodeId m = doc.addNode("math.muladd");
        doc.moveNodes({{k, QPointF(0, 0)}});
        doc.moveNodes({{m, QPointF(300, 0)}});
        QVERIFY(doc.connectPorts({k, "value", m, "a"}).ok());
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        // Drag the wire's input end from a to b: one "move wire" step.
        c.drag(c.port(m, PortSide::Input, "a"), c.port(m, PortSide::Input, "b"));
        QCOMPARE(doc.links(), QList<Link>{Link({k, "value", m, "b"})});
        // Off onto empty canvas: the wire is removed.
        c.drag(c.port(m, PortSide::Input, "b"), c.at({200, 400}));
        QVERIFY(doc.links().isEmpty());
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.links(), QList<Link>{Link({k, "value", m, "a"})});
    }

    void keysDeleteBypassAndMoves()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const NodeId grip = doc.findNode("grip");
        QVERIFY(grip != kInvalidNode);
        const QByteArray original = graphToJson(doc);

        c.scene.selectNodes({grip});
        QTest::keyClick(&c.view, Qt::Key_B);
        QVERIFY(doc.node(grip)->bypassed);
        QVERIFY(c.scene.nodeItem(grip)->bypassed());
        QTest::keyClick(&c.view, Qt::Key_B);
        QVERIFY(!doc.node(grip)->bypassed);

        // Drag the node by its header: one undo step; a second drag of the same
        // selection is a second step (a drag is press to release; they merged once).
        const int steps = doc.undoStack()->count();
        const QPointF start = doc.position(grip);
        const QPoint header = c.at(start + QPointF(40, 10));
        c.drag(header, header + QPoint(120, 60));
        QCOMPARE(doc.position(grip), start + QPointF(120, 60));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        c.drag(header + QPoint(120, 60), header + QPoint(200, 60));
        QCOMPARE(doc.position(grip), start + QPointF(200, 60));
        QCOMPARE(doc.undoStack()->count(), steps + 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.position(grip), start + QPointF(120, 60));
        doc.undoStack()->undo();
        QCOMPARE(doc.position(grip), start);
        QCOMPARE(c.scene.nodeItem(grip)->pos(), start);

        // Delete removes the node and its wires; undo restores both.
        const int links = int(doc.links().size());
        c.scene.selectNodes({grip});
        QTest::keyClick(&c.view, Qt::Key_Delete);
        QVERIFY(!doc.node(grip));
        QVERIFY(int(doc.links().size()) < links);
        QCOMPARE(c.scene.wireCount(), int(doc.links().size()));
        doc.undoStack()->undo();
        QCOMPARE(int(doc.links().size()), links);
        QCOMPARE(c.scene.wireCount(), links);
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        const QByteArray now = graphToJson(doc);
        if (now != original) {
            const QList<QByteArray> a = now.split('\n'), b = original.split('\n');
            for (int i = 0; i < std::min(a.size(), b.size()); ++i)
                if (a[i] != b[i]) {
                    qDebug() << i << a[i] << b[i];
                    break;
                }
        }
        QCOMPARE(now, original);
    }

    void copyPasteAndDuplicate()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const QList<NodeId> picked{doc.findNode("performer"), doc.findNode("shoulder"), doc.findNode("waist")};
        const int nodes = int(doc.nodeIds().size()), links = int(doc.links().size());
        c.scene.selectNodes(picked);
        QTest::keyClick(&c.view, Qt::Key_C, Qt::ControlModifier);
        QCursor::setPos(c.view.viewport()->mapToGlobal(c.at({900, 500})));
        QTest::keyClick(&c.view, Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(int(doc.nodeIds().size()), nodes + 3);
        const QList<NodeId> pasted = c.scene.selectedNodes();
        QCOMPARE(pasted.size(), 3);
        // New ids and names; the two internal links (performer.body -> shoulder/waist)
        // come along, the links to the rest of the graph do not.
        int internal = 0;
        for (const Link& l : doc.links()) {
            const bool from = pasted.contains(l.fromNode), to = pasted.contains(l.toNode);
            QVERIFY(from == to);
            internal += from ? 1 : 0;
        }
        QCOMPARE(internal, 2);
        QCOMPARE(int(doc.links().size()), links + 2);
        for (NodeId id : pasted) {
            QVERIFY(!picked.contains(id));
            QVERIFY(doc.findNode(doc.node(id)->name) == id);
            QCOMPARE(c.scene.nodeItem(id)->pos(), doc.position(id));
        }
        QVERIFY(doc.findNode("performer1") != kInvalidNode);
        // The copied top-left lands at the cursor.
        QPointF topLeft = doc.position(pasted[0]);
        for (NodeId id : pasted)
            topLeft = QPointF(std::min(topLeft.x(), doc.position(id).x()), std::min(topLeft.y(), doc.position(id).y()));
        QCOMPARE(topLeft, c.view.mapToScene(c.at({900, 500})));
        doc.undoStack()->undo();   // one step
        QCOMPARE(int(doc.nodeIds().size()), nodes);
        QCOMPARE(int(doc.links().size()), links);

        // Duplicate: next to the originals, selected.
        c.scene.selectNodes(picked);
        QTest::keyClick(&c.view, Qt::Key_D, Qt::ControlModifier);
        const QList<NodeId> dup = c.scene.selectedNodes();
        QCOMPARE(dup.size(), 3);
        QCOMPARE(doc.position(dup[0]), doc.position(picked[0]) + QPointF(40, 40));
        doc.undoStack()->undo();

        // Cut removes; paste brings them back with their names (now free again).
        c.scene.selectNodes({doc.findNode("grip")});
        QTest::keyClick(&c.view, Qt::Key_X, Qt::ControlModifier);
        QVERIFY(doc.findNode("grip") == kInvalidNode);
        QTest::keyClick(&c.view, Qt::Key_V, Qt::ControlModifier);
        QVERIFY(doc.findNode("grip") != kInvalidNode);

        // A clipboard without nodes says so and changes nothing.
        QApplication::clipboard()->setText("not a graph");
        const int steps = doc.undoStack()->count();
        QTest::keyClick(&c.view, Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(doc.undoStack()->count(), steps);
        QVERIFY(c.scene.lastMessage().contains("no Kinegraph nodes"));
    }

    void replaceKeepsTheItemAndItsWires()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        GraphScene scene(doc);
        const NodeId swivel = doc.findNode("swivel");
        const QPointF pos = scene.nodeItem(swivel)->pos();
        QVERIFY(doc.replacementTypes(swivel).contains("body.pole_swivel"));
        QVERIFY(doc.replaceNode(swivel, "body.pole_swivel"));
        QVERIFY(scene.nodeItem(swivel));
        QCOMPARE(scene.nodeItem(swivel)->pos(), pos);
        QCOMPARE(scene.wireCount(), int(doc.links().size()));
        for (const Link& l : doc.links())
            QVERIFY(scene.wireItem(l));
        doc.undoStack()->undo();
        QCOMPARE(scene.wireCount(), int(doc.links().size()));
        QVERIFY(scene.nodeItem(swivel)->geometry().outputs.size() >= 6);   // the regression's outputs again
    }

    void paletteTypesDropOntoTheCanvas()
    {
        GraphDocument doc(registry_);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        QMimeData mime;
        mime.setData(kNodeTypeMimeType, "body.two_bone_ik");
        const QPoint at = c.at({300, 200});
        QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(c.view.viewport(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(c.view.viewport(), &drop);
        QCOMPARE(int(doc.nodeIds().size()), 1);
        const NodeId id = doc.nodeIds().first();
        QCOMPARE(doc.node(id)->type, QString("body.two_bone_ik"));
        QCOMPARE(doc.position(id), QPointF(300, 200));
        QCOMPARE(doc.undoStack()->count(), 1);
    }

    void rubberBandSelects()
    {
        GraphDocument doc(registry_);
        const NodeId a = doc.addNode("const.scalar");
        const NodeId b = doc.addNode("const.scalar");
        const NodeId far = doc.addNode("const.scalar");
        doc.moveNodes({{a, QPointF(0, 0)}});
        doc.moveNodes({{b, QPointF(0, 120)}});
        doc.moveNodes({{far, QPointF(900, 500)}});
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        c.drag(c.at({-60, -60}), c.at({260, 260}));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{a, b}));
        // Shift+click adds, Ctrl+click toggles, a plain click selects one.
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, Qt::ShiftModifier, c.at({940, 510}));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{a, b, far}));
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, Qt::ControlModifier, c.at({40, 10}));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{b, far}));
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, {}, c.at({40, 10}));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{a}));
    }

    void commentBoxCarriesItsNodes()
    {
        GraphDocument doc(registry_);
        const NodeId a = doc.addNode("const.scalar");
        const NodeId out = doc.addNode("const.scalar");
        doc.moveNodes({{a, QPointF(40, 60)}});
        doc.moveNodes({{out, QPointF(700, 60)}});
        QCOMPARE(doc.addComment(LayoutComment{"inputs", QRectF(0, 0, 400, 300)}), 0);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const int steps = doc.undoStack()->count();
        c.drag(c.at({300, 250}), c.at({350, 290}));
        QCOMPARE(doc.comments()[0].rect, QRectF(50, 40, 400, 300));
        QCOMPARE(doc.position(a), QPointF(90, 100));
        QCOMPARE(doc.position(out), QPointF(700, 60));   // outside: stays
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.position(a), QPointF(40, 60));
        QCOMPARE(doc.comments()[0].rect, QRectF(0, 0, 400, 300));
    }

    void errorsAndUnknownTypesShowOnTheNode()
    {
        GraphDocument doc(registry_);
        const QByteArray json = R"({"format": "kinegraph-graph", "version": 1,
            "nodes": [{"id": 1, "type": "plugin.missing", "name": "ghost"}, {"id": 2, "type": "math.muladd", "name": "m"}],
            "links": [{"from": {"node": 1, "port": "value"}, "to": {"node": 2, "port": "a"}}]})";
        QVERIFY(loadGraphFromJson(json, "ghost.kgraph", doc).ok);
        GraphScene scene(doc);
        NodeItem* ghost = scene.nodeItem(1);
        QVERIFY(ghost);
        QVERIFY(ghost->unknownTypeWarning().contains("plugin.missing"));
        QCOMPARE(ghost->geometry().outputs.size(), 1);   // the port its link names
        QCOMPARE(ghost->geometry().outputs[0].name, QString("value"));
        scene.setCompileErrors({CompileError{2, "a", "m.a: driven by a node of unknown type"}});
        QVERIFY(scene.nodeItem(2)->compileError().contains("m.a"));
        QVERIFY(scene.nodeItem(2)->badgeText().contains("unknown type"));
        scene.setCompileErrors({});
        QVERIFY(scene.nodeItem(2)->compileError().isEmpty());
    }

    // A refusal shown at the canvas's edge stays inside the view, at screen size
    // (the refused-wire message was clipped at the right edge).
    void messagesStayInsideTheView()
    {
        GraphDocument doc(registry_);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const QRect vp = c.view.viewport()->rect();
        const QString text = QStringLiteral("shoulder.segment and swivel.upper_state: a Segment does not go into a State input; "
                                            "connect a Yaw State's state output instead");
        for (double zoom : {0.5, 1.0, 2.0}) {
            c.view.resetTransform();
            c.view.scale(zoom, zoom);
            for (QPoint corner : {vp.bottomRight() - QPoint(3, 3), vp.topRight() + QPoint(-3, 3), vp.bottomLeft() + QPoint(3, -3)}) {
                c.scene.showMessage(text, c.view.mapToScene(corner));
                const QGraphicsItem* m = c.scene.messageItem();
                QVERIFY(m);
                const QRectF onScreen = m->deviceTransform(c.view.viewportTransform()).mapRect(m->boundingRect());
                QVERIFY2(QRectF(vp).contains(onScreen),
                         qPrintable(QStringLiteral("zoom %1: %2,%3 %4x%5 in %6x%7").arg(zoom).arg(onScreen.x()).arg(onScreen.y())
                                        .arg(onScreen.width()).arg(onScreen.height()).arg(vp.width()).arg(vp.height())));
                QVERIFY(onScreen.width() > 200);   // readable: screen-sized at every zoom
            }
        }
    }

    void zoomAndFrame()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        const QPoint anchor(300, 200);
        const QPointF under = c.view.mapToScene(anchor);
        c.view.zoomBy(1.5, anchor);
        QCOMPARE(c.view.zoom(), 1.5);
        QVERIFY((c.view.mapToScene(anchor) - under).manhattanLength() < 2.0);   // zoom to the cursor
        // Middle-mouse drag and Space + drag pan the view by what the mouse moved.
        const QPointF centre = c.view.mapToScene(c.view.viewport()->rect().center());
        c.drag(QPoint(400, 300), QPoint(500, 360), Qt::MiddleButton);
        const QPointF panned = c.view.mapToScene(c.view.viewport()->rect().center());
        QVERIFY(std::abs((centre - panned).x() - 100.0 / c.view.zoom()) < 2.0);
        QVERIFY(std::abs((centre - panned).y() - 60.0 / c.view.zoom()) < 2.0);
        QTest::keyPress(&c.view, Qt::Key_Space);
        c.drag(QPoint(500, 360), QPoint(400, 300));
        QTest::keyRelease(&c.view, Qt::Key_Space);
        QVERIFY((c.view.mapToScene(c.view.viewport()->rect().center()) - centre).manhattanLength() < 3.0);
        QVERIFY(c.scene.selectedNodes().isEmpty());   // a pan is not a rubber band
        // Home frames everything, but never below the readable zoom (port labels about
        // 9 px): a graph too big for the view at it shows from its top left.
        QTest::keyClick(&c.view, Qt::Key_Home);
        QVERIFY(c.view.zoom() >= ui::GraphView::readableZoom() - 1e-9);
        const QRectF visible = c.view.mapToScene(c.view.viewport()->rect()).boundingRect();
        QRectF all;
        NodeId leftmost = kInvalidNode;
        for (NodeId id : doc.nodeIds()) {
            const QRectF r = c.scene.nodeItem(id)->sceneBoundingRect();
            all |= r;
            if (leftmost == kInvalidNode || r.left() < c.scene.nodeItem(leftmost)->sceneBoundingRect().left())
                leftmost = id;
        }
        if (std::abs(c.view.zoom() - ui::GraphView::readableZoom()) > 1e-9) {
            for (NodeId id : doc.nodeIds())
                QVERIFY(visible.contains(c.scene.nodeItem(id)->sceneBoundingRect()));
        } else {
            QVERIFY(visible.left() <= all.left() && visible.top() <= all.top());
            QVERIFY(visible.intersects(c.scene.nodeItem(leftmost)->sceneBoundingRect()));
        }
        c.scene.selectNodes({doc.findNode("grip")});
        QTest::keyClick(&c.view, Qt::Key_F);
        QVERIFY(c.view.zoom() > 1.0);
        QVERIFY(c.view.mapToScene(c.view.viewport()->rect()).boundingRect().contains(c.scene.nodeItem(doc.findNode("grip"))->sceneBoundingRect()));
    }
};

QTEST_MAIN(TestUiCanvas)
#include "tst_ui_canvas.moc"
