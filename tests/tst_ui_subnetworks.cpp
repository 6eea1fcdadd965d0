// Subnetworks on the canvas, driven as a user does: click and Ctrl+click (or a
// rubber band) to select, Ctrl+G or the context menu's action to collapse, a
// double-click or I to enter, U or the breadcrumb to leave, Ctrl+Z to undo, Delete
// on a member. What is visible is read back from the scene's items. Offscreen.
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "graph/subnetwork_commands.h"
#include "nodes/builtin_library.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/subnet_breadcrumb.h"
#include "ui/canvas/subnet_item.h"
#include "ui/canvas/wire_item.h"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QGraphicsSimpleTextItem>
#include <QMenu>
#include <QTest>
#include <QTimer>
#include <QToolButton>

using namespace kg;
using namespace kg::ui;

namespace {

struct Canvas {
    GraphDocument& doc;
    GraphScene scene;
    GraphView view;
    explicit Canvas(GraphDocument& d) : doc(d), scene(d), view(&scene)
    {
        view.resize(1600, 1000);
        // Undo and redo as the main window gives them.
        QAction* undo = doc.undoStack()->createUndoAction(&view);
        undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
        undo->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        QAction* redo = doc.undoStack()->createRedoAction(&view);
        redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
        redo->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        view.addActions({undo, redo});
        view.show();
        view.resetTransform();
        view.scale(0.6, 0.6);
        view.centerOn(QPointF(700, 250));
        view.setFocus();
    }
    QPoint at(const QPointF& scenePos) const { return view.mapFromScene(scenePos); }
    QPoint header(NodeId id) const { return at(scene.nodeItem(id)->pos() + QPointF(30, 8)); }
    QPoint header(SubnetItem* s) const { return at(s->pos() + QPointF(30, 8)); }
    bool shown(NodeId id) const { return scene.nodeItem(id) && scene.nodeItem(id)->isVisible(); }
    QPointF wireEnd(const Link& l) const
    {
        const QPainterPath p = scene.wireItem(l)->path();
        return p.elementAt(p.elementCount() - 1);
    }
    QPointF wireStart(const Link& l) const { return scene.wireItem(l)->path().elementAt(0); }
};

QString examplePath(const QString& name) { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/") + name; }

} // namespace

class TestUiSubnetworks : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void collapseEnterLeaveUndo()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);   // flat
        QVERIFY(doc.subnetworks().isEmpty());
        const QByteArray original = graphToJson(doc);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        QCOMPARE(c.view.breadcrumb()->text(), QStringLiteral("Root"));
        const NodeId left = doc.findNode("ik_left_arm"), right = doc.findNode("ik_right_arm");
        const NodeId pose = doc.findNode("pose"), grip = doc.findNode("grip");

        // Click one arm, Ctrl+click the other, Ctrl+G.
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, {}, c.header(left));
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, Qt::ControlModifier, c.header(right));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{left, right}));
        const int steps = doc.undoStack()->count();
        QTest::keyClick(&c.view, Qt::Key_G, Qt::ControlModifier);
        QCOMPARE(doc.subnetworks().size(), 1);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const int id = doc.subnetworks().first().id;
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{left, right}));
        SubnetItem* item = c.scene.subnetItem(id);
        QVERIFY(item && item->isVisible() && item->isSelected());
        QVERIFY(!c.shown(left) && !c.shown(right));
        QVERIFY(c.shown(pose) && c.shown(grip));
        // Its ports are the crossing sources; the wires end on them.
        const Link in{grip, "left_hand", left, "target"};
        const Link out{left, "mid", pose, "left_elbow"};
        QVERIFY(c.scene.wireItem(in)->isVisible());
        QCOMPARE(c.wireEnd(in), item->inputScenePos({grip, "left_hand"}));
        QCOMPARE(c.wireStart(out), item->outputScenePos({left, "mid"}));
        QVERIFY(item->ports().outputs.contains(ProbeRef{right, "reached"}));
        QCOMPARE(c.wireStart(out), item->outputScenePos({left, "mid"}));

        // Double-click enters: members only, the boundary as labelled stubs.
        QTest::mouseDClick(c.view.viewport(), Qt::LeftButton, {}, c.header(item));
        QCOMPARE(c.scene.currentSubnetwork(), id);
        QCOMPARE(c.view.breadcrumb()->text(), QStringLiteral("Root ▸ Subnetwork %1").arg(id));
        QVERIFY(c.shown(left) && c.shown(right));
        QVERIFY(!c.shown(pose) && !c.shown(grip) && !c.shown(doc.findNode("take")));
        QVERIFY(!c.scene.subnetItem(id)->isVisible());
        QVERIFY(c.scene.wireItem(in)->isVisible());
        QCOMPARE(c.wireEnd(in), c.scene.nodeItem(left)->portScenePos(PortSide::Input, "target"));
        bool labelled = false;
        for (QGraphicsItem* child : c.scene.wireItem(in)->childItems())
            if (auto* t = qgraphicsitem_cast<QGraphicsSimpleTextItem*>(child))
                labelled = t->text() == QStringLiteral("grip.left_hand");
        QVERIFY(labelled);
        QVERIFY(!c.scene.wireItem({doc.findNode("take"), "shoulder", doc.findNode("shoulder"), "tracker"})->isVisible());

        // U leaves; the subnetwork is selected again, so I re-enters; the breadcrumb's
        // Root leaves too.
        QTest::keyClick(&c.view, Qt::Key_U);
        QCOMPARE(c.scene.currentSubnetwork(), 0);
        QCOMPARE(c.view.breadcrumb()->text(), QStringLiteral("Root"));
        QVERIFY(c.scene.subnetItem(id)->isVisible() && !c.shown(left));
        QTest::keyClick(&c.view, Qt::Key_I);
        QCOMPARE(c.scene.currentSubnetwork(), id);
        QTest::mouseClick(c.view.breadcrumb()->rootButton(), Qt::LeftButton);
        QCOMPARE(c.scene.currentSubnetwork(), 0);

        // Dragging the collapsed node is one undo step that moves it.
        item = c.scene.subnetItem(id);
        const QPointF before = doc.subnetwork(id)->position;
        QWidget* vp = c.view.viewport();
        const QPoint from = c.header(item);
        QTest::mousePress(vp, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(vp, from + QPoint(0, 20 * i));
        QTest::mouseRelease(vp, Qt::LeftButton, {}, from + QPoint(0, 100));
        QVERIFY(doc.subnetwork(id)->position.y() > before.y());
        QCOMPARE(doc.undoStack()->count(), steps + 2);
        QCOMPARE(c.wireEnd(in), c.scene.subnetItem(id)->inputScenePos({grip, "left_hand"}));

        // Ctrl+Z twice: back to the flat graph, everything shown, wires on their nodes.
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(doc.subnetworks().isEmpty());
        QVERIFY(!c.scene.subnetItem(id));
        for (NodeId n : doc.nodeIds())
            QVERIFY(c.shown(n));
        QCOMPARE(c.wireEnd(in), c.scene.nodeItem(left)->portScenePos(PortSide::Input, "target"));
        QCOMPARE(graphToJson(doc), original);
        // Redo brings it back, collapsed.
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(doc.subnetworks().size(), 1);
        QVERIFY(!c.shown(left));
    }

    void rubberBandAndContextMenuCollapse()
    {
        GraphDocument doc(registry_);
        const NodeId a = doc.addNode("const.scalar");
        const NodeId b = doc.addNode("math.muladd");
        const NodeId far = doc.addNode("math.muladd");
        QVERIFY(doc.connectPorts({a, "value", b, "a"}).ok());
        QVERIFY(doc.connectPorts({b, "out", far, "a"}).ok());
        doc.moveNodes({{a, QPointF(0, 0)}});
        doc.moveNodes({{b, QPointF(0, 160)}});
        doc.moveNodes({{far, QPointF(700, 400)}});
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        QWidget* vp = c.view.viewport();
        const QPoint p0 = c.at({-60, -60}), p1 = c.at({260, 320});
        QTest::mousePress(vp, Qt::LeftButton, {}, p0);
        for (int i = 1; i <= 6; ++i)
            QTest::mouseMove(vp, p0 + (p1 - p0) * i / 6);
        QTest::mouseRelease(vp, Qt::LeftButton, {}, p1);
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{a, b}));
        // Right-click a selected node: its menu has the collapse action.
        QAction* chosen = nullptr;
        QTimer::singleShot(0, this, [&] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu)
                return;
            for (QAction* act : menu->actions())
                if (act == c.view.collapseAction())
                    chosen = act;
            menu->close();
        });
        QContextMenuEvent menuEvent(QContextMenuEvent::Mouse, c.header(b), vp->mapToGlobal(c.header(b)));
        QApplication::sendEvent(vp, &menuEvent);
        QVERIFY(chosen);
        QVERIFY(chosen->isEnabled());
        chosen->trigger();
        // The popup took the window's activation; give it back for the shortcuts below.
        c.view.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&c.view));
        c.view.setFocus();
        QCOMPARE(doc.subnetworks().size(), 1);
        const int id = doc.subnetworks().first().id;
        QVERIFY(!c.shown(a) && !c.shown(b) && c.shown(far));
        QVERIFY(!c.scene.wireItem({a, "value", b, "a"})->isVisible());   // inside: hidden at the root
        QCOMPARE(c.wireStart({b, "out", far, "a"}), c.scene.subnetItem(id)->outputScenePos({b, "out"}));
        // Nesting is refused with a message: enter, select a member, Ctrl+G.
        QTest::keyClick(&c.view, Qt::Key_I);
        QCOMPARE(c.scene.currentSubnetwork(), id);
        QTest::mouseClick(vp, Qt::LeftButton, {}, c.header(a));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{a}));
        QTest::keyClick(&c.view, Qt::Key_G, Qt::ControlModifier);
        QCOMPARE(doc.subnetworks().size(), 1);
        // Ctrl+Shift+G explodes the selected subnetwork at the root: one undo step.
        QTest::keyClick(&c.view, Qt::Key_U);
        QVERIFY(c.scene.subnetItem(id)->isSelected());
        const int steps = doc.undoStack()->count();
        QTest::keyClick(&c.view, Qt::Key_G, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(doc.subnetworks().isEmpty());
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QVERIFY(c.shown(a) && c.shown(b));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{a, b}));
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.subnetworks().size(), 1);
        QVERIFY(!c.shown(a));
    }

    void nodesMadeInsideJoinIt()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        const NodeId left = doc.findNode("ik_left_arm"), right = doc.findNode("ik_right_arm");
        const int id = collapseIntoSubnetwork(doc, {left, right}, "Arms", QPointF(900, 100));
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        c.scene.selectNodes({});
        QTest::mouseDClick(c.view.viewport(), Qt::LeftButton, {}, c.header(c.scene.subnetItem(id)));
        QCOMPARE(c.scene.currentSubnetwork(), id);
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, {}, c.header(right));
        const int steps = doc.undoStack()->count();
        QTest::keyClick(&c.view, Qt::Key_D, Qt::ControlModifier);
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.subnetwork(id)->members.size(), 3);
        const NodeId copy = doc.subnetwork(id)->members.last();
        QVERIFY(copy != left && copy != right);
        QVERIFY(c.shown(copy));
        QCOMPARE(c.scene.selectedNodes(), (QList<NodeId>{copy}));
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(!doc.node(copy));
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{left, right}));
    }

    void deleteAMemberInsideAndUndo()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(examplePath("sword-fitted.kgraph"), doc).ok);
        const NodeId left = doc.findNode("ik_left_arm"), right = doc.findNode("ik_right_arm");
        const int id = collapseIntoSubnetwork(doc, {left, right}, "Arms", QPointF(900, 100));
        QVERIFY(id);
        const QByteArray collapsed = graphToJson(doc);
        Canvas c(doc);
        QVERIFY(QTest::qWaitForWindowExposed(&c.view));
        QVERIFY(c.scene.enterSubnetwork(id));
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, {}, c.header(left));
        QTest::keyClick(&c.view, Qt::Key_Delete);
        QVERIFY(!doc.node(left));
        QCOMPARE(doc.subnetwork(id)->members, (QList<NodeId>{right}));
        QCOMPARE(c.scene.currentSubnetwork(), id);
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, {}, c.header(right));
        QTest::keyClick(&c.view, Qt::Key_Delete);
        // The last member gone, the subnetwork goes and the view is back at the root.
        QVERIFY(doc.subnetworks().isEmpty());
        QCOMPARE(c.scene.currentSubnetwork(), 0);
        QCOMPARE(c.view.breadcrumb()->text(), QStringLiteral("Root"));
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(graphToJson(doc), collapsed);
        QVERIFY(!c.shown(left) && !c.shown(right));
        QVERIFY(c.scene.subnetItem(id)->isVisible());
        // Delete on the collapsed node removes it with its members; undo restores all.
        c.scene.clearSelection();
        QTest::mouseClick(c.view.viewport(), Qt::LeftButton, {}, c.header(c.scene.subnetItem(id)));
        QTest::keyClick(&c.view, Qt::Key_Delete);
        QVERIFY(!doc.node(left) && !doc.node(right) && doc.subnetworks().isEmpty());
        QTest::keyClick(&c.view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(graphToJson(doc), collapsed);
    }
};

QTEST_MAIN(TestUiSubnetworks)
#include "tst_ui_subnetworks.moc"
