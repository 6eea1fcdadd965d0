// The editor as a user meets it: journeys through the whole window with real input
// events (QTest mouse and key events on the widgets), each ending with a screenshot
// in the test's output folder (KG_BINARY_DIR/journeys). Unit tests of each widget
// passed while a first session found loop not looping, the viewport ignoring the
// camera, the previous graph's state left behind, a rate change stopping playback,
// and undo doing nothing with focus in the inspector: these walk those paths.
// The viewport journey needs GL (an X display: the suite runs under xvfb-run in CI;
// it skips that one function without a display).
#include "body/skeleton.h"
#include "graph/graph_document.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "graph/params.h"
#include "ui/canvas/node_geometry.h"
#include "ui/canvas/node_item.h"
#include "ui/canvas/node_palette.h"
#include "ui/canvas/subnet_item.h"
#include "ui/inspector/inspector.h"
#include "ui/inspector/param_editors.h"
#include "ui/scopes/scope_panel.h"
#include "ui/scopes/scope_widget.h"
#include "ui/shell/main_window.h"
#include "support/journey_editor.h"
#include "ui/shell/problems_panel.h"
#include "ui/shell/transport.h"
#include "ui/viewport/channel_reader.h"
#include "ui/viewport/skeleton_renderer.h"
#include "ui/viewport/viewport_panel.h"
#include "ui/viewport/viewport_window.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QContextMenuEvent>
#include <QFontInfo>
#include <QMenu>
#include <QMenuBar>
#include <QTimer>
#include <QSlider>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

using namespace kg;
using namespace kg::ui;

using namespace kg::test;


class TestUiJourneys : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    // `kinegraph` with no file opens the example the README names, and with loop on
    // plays on past the take's end: the body keeps moving (the first session saw it
    // freeze at the end while the clock counted on).
    void startWithNoFileAndPlayPastTheEndWithLoopOn()
    {
        QFile readme(QStringLiteral(KG_SOURCE_DIR "/README.md"));
        QVERIFY(readme.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(readme.readAll());
        QVERIFY2(text.contains(QStringLiteral("With no file it opens `examples/graphs/%1`").arg(QLatin1String(kDefaultExample))),
                 "README's editor section names another default example than the editor opens");
        Editor e(registry_);
        QVERIFY(e.w().openFile(e.w().defaultExample()));
        QVERIFY(QFileInfo(e.w().currentFile()).fileName() == QLatin1String(kDefaultExample));
        TransportBar* bar = e.w().findChild<TransportBar*>();
        QVERIFY(bar);
        if (!bar->loopButton()->isChecked())
            QTest::mouseClick(bar->loopButton(), Qt::LeftButton);
        QVERIFY(e.w().transport()->loop());
        QTest::mouseClick(bar->playButton(), Qt::LeftButton);
        QTRY_VERIFY(e.w().transport()->playing());
        QTRY_VERIFY(e.w().transport()->duration() > 1.0);
        const double duration = e.w().transport()->duration();
        // Scrub to about a second before the end: drag the slider's handle there.
        QSlider* slider = bar->timeSlider();
        QStyleOptionSlider opt;
        opt.initFrom(slider);
        opt.orientation = Qt::Horizontal;
        opt.minimum = slider->minimum();
        opt.maximum = slider->maximum();
        opt.sliderPosition = slider->value();
        opt.sliderValue = slider->value();
        const QRect handle = slider->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, slider);
        const QPoint grab = handle.center();
        const QPoint end(int(slider->width() * (duration - 1.0) / duration), grab.y());
        QTest::mousePress(slider, Qt::LeftButton, {}, grab);
        for (int i = 1; i <= 8; ++i) {
            QMouseEvent move(QEvent::MouseMove, grab + (end - grab) * i / 8, slider->mapToGlobal(grab + (end - grab) * i / 8),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(slider, &move);   // QTest::mouseMove carries no button state
        }
        QTest::mouseRelease(slider, Qt::LeftButton, {}, end);
        QTRY_VERIFY_WITH_TIMEOUT(e.w().transport()->time() > duration - 1.5, 3000);
        // Past the end: time wraps, and the pose goes on changing.
        QTRY_VERIFY_WITH_TIMEOUT(e.w().transport()->time() < 1.0, 5000);
        QVERIFY(e.w().transport()->playing());
        const std::vector<Vec3> a = mainPose();
        QTest::qWait(300);
        const std::vector<Vec3> b = mainPose();
        QVERIFY(!a.empty() && a.size() == b.size());
        double moved = 0;
        for (size_t j = 0; j < a.size(); ++j)
            moved = std::max(moved, (a[j] - b[j]).norm());
        QVERIFY2(moved > 0.005, qPrintable(QString::number(moved)));
        e.screenshot("loop");
        e.w().transport()->stop();
    }

    // Open one graph, then another: nothing of the first is left (its node problems,
    // its take's length, its pose), before and after the second compiles, without Play.
    void openOneGraphThenAnother()
    {
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("live-fastrak.kgraph")));   // no device here: problems
        e.w().transport()->play();
        QTRY_VERIFY_WITH_TIMEOUT(e.nodeProblems() > 0, 5000);
        e.w().transport()->stop();
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        QCOMPARE(e.nodeProblems(), 0);   // at once: not the previous graph's
        if (e.w().viewports().first()->viewport())
            QVERIFY(mainPose().empty());   // the viewport's reader (the one "main" reader) forgot the pose
        QTRY_VERIFY(e.w().transport()->duration() > 1.0);   // the sword take's, once compiled
        QTest::qWait(300);
        const auto status = e.w().runtime()->status();
        QStringList problems;
        for (const NodeStatus& s : status->nodes)
            if (!s.problem.isEmpty())
                problems << s.problem;
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
        for (const QString& line : e.w().problems()->lines())
            QVERIFY2(!line.contains("device"), qPrintable(line));
        e.screenshot("open-a-then-b");
    }

    // Run > Graph Rate while playing: it plays on at the new rate, the probes and the
    // scope's history are kept, and the rate is the graph's (saved with it).
    void changeTheRateWhilePlaying()
    {
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        const NodeId swivel = e.w().document().findNode("swivel");
        QVERIFY(swivel != kInvalidNode);
        QVERIFY(e.w().scopes()->showInScope(swivel, "left_arm"));
        GraphRuntime* runtime = e.w().runtime();
        QTest::mouseClick(e.w().findChild<TransportBar*>()->playButton(), Qt::LeftButton);
        QTRY_VERIFY(runtime->history(swivel, "left_arm") && runtime->history(swivel, "left_arm")->size() > 20);
        QAction* hz120 = menuAction(e.w().menuBar(), "Run", "120 Hz");
        QVERIFY(hz120);
        hz120->trigger();
        QCOMPARE(e.w().runtime(), runtime);
        QCOMPARE(runtime->rate(), 120.0);
        QVERIFY(e.w().document().hasRate());
        QVERIFY(e.w().isWindowModified());   // a change of the graph, saved with it
        const std::size_t kept = runtime->history(swivel, "left_arm")->size();
        QVERIFY(kept > 20);
        QVERIFY(e.w().transport()->playing());
        const double t = e.w().transport()->time();
        QTRY_VERIFY(e.w().transport()->time() > t + 0.2);
        QVERIFY(runtime->history(swivel, "left_arm")->size() > kept);
        e.screenshot("rate");
        e.w().transport()->stop();
    }

    // Front / Side / Top in the live viewport move the skeleton, not only the grid:
    // the head is drawn where the new camera puts it.
    void viewportPresetsMoveTheSkeleton()
    {
        if (!haveDisplay())
            QSKIP("the live viewport needs GL: run under xvfb-run");
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        ViewportPanel* panel = e.w().viewports().first();
        ViewportWindow* vp = panel->viewport();
        if (!vp)
            QSKIP("no GL context here");
        QTRY_VERIFY_WITH_TIMEOUT(vp->isReady() || !vp->initError().isEmpty(), 10000);
        if (!vp->isReady())
            QSKIP(qPrintable(vp->initError()));
        QVERIFY(e.w().runtime()->sync());
        e.w().transport()->step();   // one frame: a pose that holds still
        QTRY_VERIFY_WITH_TIMEOUT(vp->scene().hasPose(), 10000);
        for (const char* preset : {"Top", "Side", "Front", "Top"}) {
            QToolButton* b = buttonText(panel, QLatin1String(preset));
            QVERIFY(b);
            QTest::mouseClick(b, Qt::LeftButton);
            const std::uint64_t drawn = vp->framesDrawn();
            QTRY_VERIFY(vp->framesDrawn() > drawn);
            const QImage img = vp->grabFrame();
            QVERIFY(!img.isNull());
            const QVector3D head = vp->scene().joint(body::idx(body::Joint::Head));
            const QPointF at = vp->camera().project(head, img.size());
            const QColor bg = SkeletonRenderer::background();
            int near = 0;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) {
                    const QPoint p = at.toPoint() + QPoint(dx, dy);
                    if (img.rect().contains(p) && std::abs(qRed(img.pixel(p)) - bg.red()) + std::abs(qGreen(img.pixel(p)) - bg.green())
                                                         + std::abs(qBlue(img.pixel(p)) - bg.blue()) > 30)
                        ++near;
                }
            if (near <= 5)
                img.save(QStringLiteral(KG_BINARY_DIR "/journeys-viewport-%1.png").arg(preset));
            QVERIFY2(near > 5, qPrintable(QStringLiteral("%1: nothing drawn where the head projects (%2, %3) in %4x%5")
                                              .arg(preset).arg(at.x()).arg(at.y()).arg(img.width()).arg(img.height())));
        }
        e.screenshot("viewport-top");
        e.w().transport()->stop();
    }

    // Add a node by Tab, wire it, edit a parameter in the inspector; then, with focus
    // still in the inspector's field, Ctrl+Z undoes each step and Ctrl+Shift+Z redoes.
    void addWireEditThenUndoWithFocusInTheInspector()
    {
        Editor e(registry_);
        GraphDocument& doc = e.w().document();
        GraphView* view = e.w().view();
        view->setFocus();
        const QPointF where = view->mapToScene(view->viewport()->rect().center());
        QCursor::setPos(view->viewport()->mapToGlobal(view->mapFromScene(where)));
        QTest::keyClick(view, Qt::Key_Tab);
        NodePalette* palette = view->palette();
        QVERIFY(palette->isVisible());
        QTest::keyClicks(palette->searchField(), "clock");
        QCOMPARE(palette->currentType(), QString("time.clock"));
        QTest::keyClick(palette->searchField(), Qt::Key_Return);
        QCOMPARE(doc.nodeIds().size(), 1);
        QCOMPARE(doc.undoStack()->count(), 1);   // add at a position: one step
        const NodeId clock = doc.nodeIds().first();
        QTest::keyClick(view, Qt::Key_Tab);
        QTest::keyClicks(palette->searchField(), "muladd");
        QTest::keyClick(palette->searchField(), Qt::Key_Return);
        QCOMPARE(doc.nodeIds().size(), 2);
        QTRY_VERIFY(!palette->isVisible());   // a choice closes the palette
        // The popup was the active window: the main window is again (a window
        // manager does this; the offscreen platform does not).
        e.w().activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&e.w()));
        const NodeId muladd = doc.nodeIds().last();
        QVERIFY(doc.moveNodes({{muladd, doc.position(clock) + QPointF(320, 0)}}));
        QApplication::processEvents();
        const int beforeWire = doc.undoStack()->count();
        // Wire clock.time -> muladd.a by dragging between the ports.
        NodeItem* from = e.w().scene()->nodeItem(clock);
        NodeItem* to = e.w().scene()->nodeItem(muladd);
        const QPoint p0 = view->mapFromScene(from->portScenePos(PortSide::Output, "time"));
        const QPoint p1 = view->mapFromScene(to->portScenePos(PortSide::Input, "a"));
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, p0);
        for (int i = 1; i <= 6; ++i)
            QTest::mouseMove(view->viewport(), p0 + (p1 - p0) * i / 6);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, p1);
        QCOMPARE(doc.links().size(), 1);
        QCOMPARE(doc.undoStack()->count(), beforeWire + 1);
        // Select muladd (a click on its title) and type b = 2.5 in the inspector.
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(to->pos() + QPointF(30, 10)));
        QTRY_COMPARE(e.w().inspector()->node(), muladd);
        ParamEditor* b = e.w().inspector()->editor("b");
        QVERIFY(b);
        auto* field = b->findChild<QAbstractSpinBox*>();
        QVERIFY(field);
        field->setFocus();
        field->selectAll();
        QTest::keyClicks(field, "2.5");
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(doc.paramValue(muladd, "b").toDouble(), 2.5);
        if (!field->hasFocus())
            QTest::mouseClick(field, Qt::LeftButton);   // back into the field, as a user would
        QTRY_VERIFY(field->hasFocus());
        const int steps = doc.undoStack()->count();
        QCOMPARE(doc.undoStack()->index(), steps);
        // Ctrl+Z with the focus in the field: the document's undo, step by step.
        QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.undoStack()->index(), steps - 1);
        QVERIFY(doc.paramValue(muladd, "b").toDouble() != 2.5);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.links().size(), 0);
        while (doc.undoStack()->index() > 0)
            QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.nodeIds().size(), 0);
        for (int i = 0; i < steps; ++i)
            QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : view, Qt::Key_Z,
                            Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(doc.nodeIds().size(), 2);
        QCOMPARE(doc.links().size(), 1);
        QCOMPARE(doc.paramValue(muladd, "b").toDouble(), 2.5);
        e.screenshot("undo");
    }

    // Replace With from the node's context menu (right click, keys through the menu):
    // a learned swivel gets the shipped model, stays selected, the log names the
    // swap, it runs without a problem, and one Ctrl+Z puts the old node back.
    void replaceTheSwivelByItsContextMenu()
    {
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword-paper.kgraph")));
        GraphDocument& doc = e.w().document();
        const NodeId swivel = doc.findNode("swivel");
        QVERIFY(swivel != kInvalidNode);
        QCOMPARE(doc.node(swivel)->type, QString("body.regression_swivel"));
        const int steps = doc.undoStack()->count();
        QVERIFY(replaceByContextMenu(e, swivel, QStringLiteral("body.learned_swivel")));
        QCOMPARE(doc.node(swivel)->type, QString("body.learned_swivel"));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        const QString model = doc.paramValue(swivel, "model").toString();
        QVERIFY2(model.endsWith("models/three-trackers.json"), qPrintable(model));
        QVERIFY(QFileInfo::exists(resolveFilePath(model, doc.baseDirectory())));
        QCOMPARE(e.w().scene()->selectedNodes(), QList<NodeId>{swivel});
        QVERIFY2(e.w().problems()->logText().contains("replaced swivel"), qPrintable(e.w().problems()->logText()));
        e.w().transport()->play();
        QTRY_VERIFY(e.w().transport()->time() > 0.5);
        QTest::qWait(200);
        const NodeStatus* s = e.w().runtime()->status()->find(swivel);
        QVERIFY(s);
        QVERIFY2(s->problem.isEmpty(), qPrintable(s->problem));
        e.screenshot("replace-with");
        e.w().transport()->stop();
        e.w().view()->setFocus();
        QTest::keyClick(e.w().view(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc.node(swivel)->type, QString("body.regression_swivel"));
    }

    // Collapse two nodes into a subnetwork in the window while the graph plays: the
    // run goes on with the plan it had (a subnetwork is layout: nothing recompiles),
    // double-click enters, U leaves, Ctrl+Z takes the subnetwork away again.
    void collapseEnterLeaveUndoWhilePlaying()
    {
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        GraphDocument& doc = e.w().document();
        GraphView* view = e.w().view();
        auto* bar = e.w().findChild<TransportBar*>();
        QTest::mouseClick(bar->playButton(), Qt::LeftButton);
        QTRY_VERIFY(e.w().transport()->time() > 0.3);
        const NodeId upper = doc.findNode("upper_state"), lower = doc.findNode("lower_state");
        auto header = [view](QGraphicsItem* item) { return view->mapFromScene(item->scenePos() + QPointF(30, 10)); };
        view->centerOn(e.w().scene()->nodeItem(upper));
        QApplication::processEvents();
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, header(e.w().scene()->nodeItem(upper)));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier, header(e.w().scene()->nodeItem(lower)));
        QCOMPARE(e.w().scene()->selectedNodes(), (QList<NodeId>{upper, lower}));
        const int before = int(doc.subnetworks().size());
        const int compiles = e.w().runtime()->compiles();
        QTest::keyClick(view, Qt::Key_G, Qt::ControlModifier);
        QCOMPARE(int(doc.subnetworks().size()), before + 1);
        const int id = doc.subnetworks().last().id;
        QTest::qWait(300);   // a compile would have been queued and run by now
        QCOMPARE(e.w().runtime()->compiles(), compiles);
        QVERIFY(e.w().transport()->playing());
        QCOMPARE(e.nodeProblems(), 0);

        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, header(e.w().scene()->subnetItem(id)));
        QCOMPARE(e.w().scene()->currentSubnetwork(), id);
        QVERIFY(e.w().scene()->nodeItem(upper)->isVisible());
        e.screenshot("subnetwork-entered");
        QTest::keyClick(view, Qt::Key_U);
        QCOMPARE(e.w().scene()->currentSubnetwork(), 0);
        QVERIFY(!e.w().scene()->nodeItem(upper)->isVisible());
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(int(doc.subnetworks().size()), before);
        QVERIFY(e.w().scene()->nodeItem(upper)->isVisible());
        QVERIFY(e.w().transport()->playing());
        e.w().transport()->stop();
    }

    // The opening view is readable: port labels at least ~9 px on screen, the
    // window's first run maximised.
    void theOpeningCanvasIsReadable()
    {
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        QApplication::processEvents();
        QTest::keyClick(e.w().view(), Qt::Key_Home);
        const double labelPx = e.w().view()->zoom() * QFontInfo(NodeGeometry::labelFont()).pixelSize();
        QVERIFY2(labelPx >= 8.5, qPrintable(QString::number(labelPx)));
        e.screenshot("opening-canvas");
    }

    // Two drags of the same selection are two undo steps (a drag is press to
    // release), not one merged step.
    void twoDragsAreTwoUndoSteps()
    {
        Editor e(registry_);
        GraphDocument& doc = e.w().document();
        const NodeId n = doc.addNode("time.clock");
        QVERIFY(doc.moveNodes({{n, QPointF(0, 0)}}));
        doc.undoStack()->clear();
        GraphView* view = e.w().view();
        view->centerOn(QPointF(100, 50));
        QApplication::processEvents();
        NodeItem* item = e.w().scene()->nodeItem(n);
        auto drag = [&](QPointF by) {
            const QPoint p0 = view->mapFromScene(item->pos() + QPointF(30, 10));
            const QPoint p1 = p0 + view->mapFromScene(by) - view->mapFromScene(QPointF(0, 0));
            QTest::mousePress(view->viewport(), Qt::LeftButton, {}, p0);
            for (int i = 1; i <= 6; ++i)
                QTest::mouseMove(view->viewport(), p0 + (p1 - p0) * i / 6);
            QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, p1);
        };
        drag(QPointF(100, 0));
        const QPointF first = doc.position(n);
        QVERIFY(first.x() > 50);
        drag(QPointF(0, 100));
        QVERIFY(doc.position(n).y() > first.y() + 50);
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.position(n), first);
    }
};

QTEST_MAIN(TestUiJourneys)
#include "tst_ui_journeys.moc"
