// The editor's main window (ui/shell): files (open, save, revert, recent, examples;
// unsaved changes asked about; a file that does not load keeps the user's work),
// autosave recovery after the editor is killed, the transport (step, seek, play,
// pause, stop) on the real-time scheduler, node drags while the sword graph runs at
// 240 Hz without a dropped frame, and Replace-with while a take plays. Offscreen.
//
// The recovery test runs this executable again as a child editor
// (--autosave-child DIR) and kills it with SIGKILL once it has autosaved.
#include "graph/file_paths.h"
#include "graph/graph_file.h"
#include "graph/params.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/inspector/inspector.h"
#include "ui/shell/main_window.h"
#include "runs/calibration_run.h"
#include "body/body_file.h"
#include "ui/shell/problems_panel.h"
#include "ui/shell/transport.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMenuBar>
#include <QProcess>
#include <QDockWidget>
#include <QTemporaryDir>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <cstdio>

using namespace kg;
using namespace kg::ui;

namespace {

QString examplesDir() { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs"); }
QString example(const QString& name) { return examplesDir() + QLatin1Char('/') + name; }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// "line N: <saved> vs <example>" for the first line that differs.
QString firstDifference(const QByteArray& a, const QByteArray& b)
{
    const QList<QByteArray> la = a.split('\n'), lb = b.split('\n');
    for (qsizetype i = 0; i < std::max(la.size(), lb.size()); ++i)
        if (la.value(i) != lb.value(i))
            return QStringLiteral("line %1: %2 vs %3").arg(i + 1).arg(QString::fromUtf8(la.value(i)), QString::fromUtf8(lb.value(i)));
    return {};
}

// What a test answers to the window's questions, and what it was asked.
struct Answers {
    QMessageBox::StandardButton save = QMessageBox::Discard;
    bool restore = true;
    QStringList questions, errors;
};

EditorOptions optionsIn(const QString& dir, Answers& answers, double rate = 0)
{
    EditorOptions o;
    o.settingsFile = dir + QStringLiteral("/settings.ini");
    o.recoveryDir = dir + QStringLiteral("/recovery");
    o.examplesDir = examplesDir();
    o.rateOverride = rate;
    o.statusIntervalMs = 50;
    o.askSaveChanges = [&answers](const QString& q) {
        answers.questions << q;
        return answers.save;
    };
    o.askRestore = [&answers](const Recovery& r) {
        answers.questions << r.source;
        return answers.restore;
    };
    o.showError = [&answers](const QString&, const QString& m) { answers.errors << m; };
    return o;
}

} // namespace

class TestUiShell : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void titleShowsFileAndUnsavedMarker()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        QVERIFY(w.windowTitle().contains("sword-fitted.kgraph"));
        QVERIFY(!w.isWindowModified());
        QVERIFY(w.document().renameNode(w.document().findNode("grip"), "hands"));
        QVERIFY(w.isWindowModified());
        w.document().undoStack()->undo();
        QVERIFY(!w.isWindowModified());
        // Selecting one node shows it in the inspector.
        w.scene()->selectNodes({w.document().findNode("swivel")});
        QCOMPARE(w.inspector()->node(), w.document().findNode("swivel"));
        w.scene()->clearSelection();
        QCOMPARE(w.inspector()->node(), kInvalidNode);
    }

    // Calibrate Performer on the take source of the sword example: the still half
    // second at the take's end (tst_calibration), the performer's body file as the
    // base; the body is written, the performer node points at it (one undo step), and
    // the report is in the log.
    void calibratePerformerFromTheCanvas()
    {
        QTemporaryDir dir;
        Answers answers;
        EditorOptions o = optionsIn(dir.path(), answers);
        const QString out = dir.filePath("calibrated.json");
        bool askedForHeight = true;
        o.askCalibration = [&](CalibrationSettings* s, bool hasBody) {
            askedForHeight = !hasBody;
            s->seconds = 0.5;
            s->start = 18.25;
            s->outPath = out;
            return true;
        };
        MainWindow w(registry_, o);
        w.setCalibrationRunner(runs::runEditorCalibration);
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        const NodeId take = w.document().findNode("take"), performer = w.document().findNode("performer");
        const QString before = w.document().paramValue(performer, "file").toString();
        QSignalSpy done(w.calibration(), &PerformerCalibration::finished);
        QStringList log;
        QObject::connect(w.calibration(), &PerformerCalibration::message, [&log](const QString& l) { log << l; });
        emit w.view()->calibrateRequested(take);   // what the context menu's action does
        QVERIFY(done.wait(30000));
        QVERIFY2(done.first().first().toBool(), qPrintable(log.join('\n')));
        QVERIFY(log.join('\n').contains("calibration swivel:"));
        QVERIFY(!askedForHeight);   // the performer has a body file: it is the base
        body::BodyDimensions cal;
        QString why;
        QVERIFY2(body::loadBodyFile(out, &cal, &why), qPrintable(why));
        const QString after = w.document().paramValue(performer, "file").toString();
        QCOMPARE(QFileInfo(QDir(w.document().baseDirectory()).filePath(after)).canonicalFilePath(), QFileInfo(out).canonicalFilePath());
        QVERIFY(w.isWindowModified());
        w.document().undoStack()->undo();
        QCOMPARE(w.document().paramValue(performer, "file").toString(), before);
        // A graph without a tracker source: said so, nothing started.
        w.newGraph();
        const NodeId lone = w.document().addNode("body.performer", "lonely");
        QVERIFY(!w.calibratePerformer(lone));
        QVERIFY(!w.calibration()->running());
    }

    void saveAsElsewhereKeepsEveryExampleAndItsFiles()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers));
        const QStringList examples = QDir(examplesDir()).entryList({"*.kgraph"}, QDir::Files);
        QVERIFY(examples.size() >= 9);
        for (const QString& name : examples) {
            QVERIFY2(w.openFile(example(name)), qPrintable(name));
            const QString a = dir.filePath("a-" + name), b = dir.filePath("b-" + name);
            QVERIFY(w.saveAs(a));
            QVERIFY(!w.isWindowModified());
            QVERIFY(w.openFile(a));
            QVERIFY(w.saveAs(b));
            QVERIFY2(readAll(a) == readAll(b), qPrintable(name));
            // What the file says is the example's, its file paths rebased onto the new
            // folder (Save As elsewhere): the same files, from there.
            GraphDocument original(registry_);
            QVERIFY(loadGraph(example(name), original).ok);
            moveToDirectory(original, dir.path());
            QVERIFY2(readAll(a) == graphToJson(original), qPrintable(name + ": the saved file differs from the example at " + firstDifference(readAll(a), graphToJson(original))));
            GraphDocument saved(registry_);
            QVERIFY(loadGraph(a, saved).ok);
            GraphDocument again(registry_);
            QVERIFY(loadGraph(example(name), again).ok);
            for (NodeId id : again.nodeIds())
                for (const ParamSpec& spec : again.typeOf(id) ? again.typeOf(id)->params : std::vector<ParamSpec>{})
                    if (spec.isFilePath)
                        QCOMPARE(QFileInfo(resolveFilePath(saved.paramValue(id, spec.name).toString(), saved.baseDirectory())).absoluteFilePath(),
                                 QFileInfo(resolveFilePath(again.paramValue(id, spec.name).toString(), again.baseDirectory())).absoluteFilePath());
        }
        QVERIFY(answers.questions.isEmpty());   // nothing was ever unsaved
    }

    void unsavedChangesAreAskedAbout()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        QVERIFY(w.document().renameNode(w.document().findNode("grip"), "hands"));
        answers.save = QMessageBox::Cancel;
        QVERIFY(!w.openFile(example("golf.kgraph")));
        QCOMPARE(answers.questions.size(), 1);
        QVERIFY(w.document().findNode("hands") != kInvalidNode);   // kept
        QVERIFY(w.currentFile().endsWith("sword-fitted.kgraph"));
        answers.save = QMessageBox::Discard;
        QVERIFY(w.revert());
        QVERIFY(w.document().findNode("grip") != kInvalidNode);
        QVERIFY(!w.isWindowModified());
        // Save As writes the edit; the title follows the new file.
        QVERIFY(w.document().renameNode(w.document().findNode("grip"), "hands"));
        QVERIFY(w.saveAs(dir.filePath("mine.kgraph")));
        QVERIFY(w.windowTitle().contains("mine.kgraph"));
        GraphDocument reread(registry_);
        QVERIFY(loadGraph(dir.filePath("mine.kgraph"), reread).ok);
        QVERIFY(reread.findNode("hands") != kInvalidNode);
        w.newGraph();
        QVERIFY(w.document().nodeIds().isEmpty());
        QVERIFY(w.windowTitle().contains("untitled"));
    }

    void aFileThatDoesNotLoadKeepsTheWork()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        QVERIFY(w.document().renameNode(w.document().findNode("grip"), "hands"));
        const QByteArray before = graphToJson(w.document());
        QFile bad(dir.filePath("broken.kgraph"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(R"({"format": "kinegraph-graph", "version": 1, "nodes": [{"id": 1, "type": 5}]})");
        bad.close();
        answers.save = QMessageBox::Discard;
        QVERIFY(!w.openFile(bad.fileName()));
        QCOMPARE(answers.errors.size(), 1);
        QVERIFY2(answers.errors[0].contains("broken.kgraph") && answers.errors[0].contains("$.nodes[0]"), qPrintable(answers.errors[0]));
        QCOMPARE(graphToJson(w.document()), before);
        QVERIFY(w.isWindowModified());
        QVERIFY(w.currentFile().endsWith("sword-fitted.kgraph"));
    }

    // An edit that does not compile: the last good plan keeps running, and the error
    // shows on the node (and in the problems panel) until the edit is undone.
    void aGraphThatDoesNotCompileKeepsRunning()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers, 120.0));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        QVERIFY(w.runtime()->sync());
        w.transport()->play();
        QTRY_VERIFY(w.transport()->time() > 0.2);
        const NodeId take = w.document().findNode("take");
        QVERIFY(w.document().setParam(take, "file", "no-such-take.csv"));
        QTRY_VERIFY(!w.scene()->nodeItem(take)->compileError().isEmpty());
        QVERIFY2(w.scene()->nodeItem(take)->compileError().contains("no-such-take.csv"), qPrintable(w.scene()->nodeItem(take)->compileError()));
        QVERIFY(w.problems()->lines().join('\n').contains("no-such-take.csv"));
        const double before = w.transport()->time();
        QTRY_VERIFY(w.transport()->time() > before + 0.2);   // still running
        w.document().undoStack()->undo();
        QTRY_VERIFY(w.scene()->nodeItem(take)->compileError().isEmpty());
        w.transport()->stop();
    }

    void recentFilesAndExamplesMenu()
    {
        QTemporaryDir dir;
        Answers answers;
        {
            MainWindow w(registry_, optionsIn(dir.path(), answers));
            QVERIFY(w.openFile(example("golf.kgraph")));
            QVERIFY(w.openFile(example("sword-paper.kgraph")));
            w.close();
        }
        MainWindow again(registry_, optionsIn(dir.path(), answers));
        const QStringList recent = again.recentFiles();
        QVERIFY(recent.size() >= 2);
        QVERIFY(recent[0].endsWith("/sword-paper.kgraph"));
        QVERIFY(recent[1].endsWith("/golf.kgraph"));
        QMenu* examples = nullptr;
        for (QMenu* m : again.menuBar()->findChildren<QMenu*>())
            if (m->title() == "&Examples")
                examples = m;
        QVERIFY(examples);
        QCOMPARE(int(examples->actions().size()), int(QDir(examplesDir()).entryList({"*.kgraph"}, QDir::Files).size()));
        // Each says what it is (its first comment box), not only its file name.
        QAction* sword = examples->findChild<QAction*>("sword");
        QVERIFY(sword);
        QCOMPARE(sword->text(), QString("sword — Recommended sword pipeline"));
        QVERIFY(sword->toolTip().contains("body.learned_swivel"));
        int described = 0;
        for (QAction* a : examples->actions())
            described += a->text().contains(QStringLiteral(" — ")) ? 1 : 0;
        QVERIFY(described >= int(examples->actions().size()) - 1);   // muladd-chain has no comment
    }

    void autosaveRecoveryAfterTheEditorIsKilled()
    {
        QTemporaryDir dir;
        const QString recovery = dir.filePath("recovery");
        for (bool restore : {true, false}) {
            QProcess child;
            child.setProgram(QCoreApplication::applicationFilePath());
            child.setArguments({"--autosave-child", dir.path()});
            child.start();
            QVERIFY(child.waitForStarted());
            child.setReadChannel(QProcess::StandardOutput);
            QVERIFY2(child.waitForReadyRead(60000), "the child editor never autosaved");
            QVERIFY(child.readAllStandardOutput().contains("READY"));
            child.kill();   // SIGKILL: no destructor, no clean exit
            QVERIFY(child.waitForFinished(10000));
            const QList<Recovery> pending = Autosave::pending(recovery);
            QCOMPARE(pending.size(), 1);
            QVERIFY(pending[0].source.endsWith("sword-fitted.kgraph"));

            Answers answers;
            answers.restore = restore;
            MainWindow w(registry_, optionsIn(dir.path(), answers));
            QCOMPARE(w.offerRecovery(), restore);
            QCOMPARE(answers.questions.size(), 1);
            if (restore) {
                QVERIFY(w.document().findNode("hands") != kInvalidNode);   // the child's unsaved edit
                QVERIFY(w.isWindowModified());
                QVERIFY(w.currentFile().endsWith("sword-fitted.kgraph"));
                // Relative take and body paths resolve against the original's folder.
                QVERIFY(w.runtime()->sync());
                // Saving ends the recovery.
                QVERIFY(w.saveAs(dir.filePath("recovered.kgraph")));
                QVERIFY(Autosave::pending(recovery).isEmpty());
            } else {
                QVERIFY(w.document().nodeIds().isEmpty());
                QVERIFY(Autosave::pending(recovery).isEmpty());   // declining removes it
                QVERIFY(QDir(recovery).entryList(QDir::Files).isEmpty());
            }
        }
    }

    void transportStepsSeeksPlaysAndStops()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers, 240.0));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        Transport* t = w.transport();
        t->step();
        QVERIFY(t->running());
        QVERIFY(!t->playing());
        QTRY_COMPARE(t->time(), 1.0 / 240.0);   // the first frame at 0, the step one frame on
        t->step();
        QTRY_COMPARE(t->time(), 2.0 / 240.0);
        t->seek(2.0);
        QTRY_COMPARE(t->time(), 2.0);
        QTRY_VERIFY(t->duration() > 5.0);   // the take's length, from the running plan
        t->play();
        QTRY_VERIFY(t->time() > 2.2);
        t->pause();
        QTest::qWait(50);
        const double paused = t->time();
        QTest::qWait(150);
        QCOMPARE(t->time(), paused);
        t->stop();
        QVERIFY(!t->running());
        QVERIFY(w.statusText().contains("240 Hz"));
    }

    // While the sword graph runs in real time at 240 Hz, drag nodes on the canvas
    // continuously for 5 s: no frame is dropped (the probed take frames follow each
    // other with none missing or repeated, graph time keeps pace with the clock), no
    // frame's cook slows down, and the drags add no late frames beyond those of 5 s
    // without them, measured first in the same run. (On this VM the real-time thread
    // stalls 6-18 ms about once in 3-5 s even idle (also tried at SCHED_FIFO): host-level, so
    // late frames are compared with that baseline, not with zero.)
    void draggingNodesWhileRunningDropsNoFrame()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers, 240.0));
        w.resize(1400, 900);
        // What this measures is the canvas's cost to the real-time thread. The 3D
        // viewport would add Mesa's software rasteriser (llvmpipe: every core, under
        // Xvfb) to both windows of the comparison; on a desktop a GPU draws it. Its dock
        // is closed, so it is not exposed and draws nothing.
        w.findChild<QDockWidget*>(QStringLiteral("viewportDock"))->close();
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        GraphDocument& doc = w.document();
        const NodeId take = doc.findNode("take");
        QVERIFY(doc.addProbe(take, "take_frame"));
        QVERIFY(w.runtime()->sync());
        w.transport()->play();
        QTRY_VERIFY(w.transport()->time() > 0.2);
        GraphView* view = w.view();
        const NodeId grip = doc.findNode("grip");

        auto window = [&](bool drag, int* drags) {
            const std::uint64_t late0 = w.transport()->lateFrames();
            const double t0 = w.transport()->time();
            QElapsedTimer timer;
            timer.start();
            while (timer.elapsed() < 5000) {
                if (!drag) {
                    QTest::qWait(20);
                    continue;
                }
                const QPoint header = view->mapFromScene(doc.position(grip) + QPointF(30, 10));
                QTest::mousePress(view->viewport(), Qt::LeftButton, {}, header);
                // A mouse reports about every 8 ms (125 Hz); move every 4 ms and let the
                // event loop repaint between moves, as it does for a user.
                for (int i = 1; i <= 20; ++i) {
                    QTest::mouseMove(view->viewport(), header + QPoint(i * 3, (i % 5) * 2));
                    QTest::qWait(4);
                }
                QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, header + QPoint(60, 8));
                ++*drags;
            }
            return std::make_pair(w.transport()->lateFrames() - late0, (w.transport()->time() - t0) / (timer.elapsed() / 1000.0));
        };
        int drags = 0;
        const auto [idleLate, idlePace] = window(false, &drags);
        const auto [dragLate, dragPace] = window(true, &drags);   // read before stop: a stopped run reads 0
        const std::uint32_t maxCookNs = w.runtime()->status()->maxFrameNs;
        w.transport()->stop();
        w.runtime()->drainProbes();
        qInfo("%d drags in 5 s; late frames: idle %d, dragging %d; graph time per second: idle %.3f, dragging %.3f; "
              "longest frame %.3f ms",
              drags, int(idleLate), int(dragLate), idlePace, dragPace, maxCookNs / 1e6);
        QVERIFY(drags > 10);
        const ProbeHistory* h = w.runtime()->history(take, "take_frame");
        QVERIFY(h && h->size() > 2000);
        for (std::size_t i = 1; i < h->size(); ++i)
            QCOMPARE(h->frame(i), h->frame(i - 1) + 1);   // none dropped, none repeated
        QVERIFY2(dragPace > 0.97, qPrintable(QString("graph time advanced %1 s per second while dragging").arg(dragPace)));
        QVERIFY2(maxCookNs < 1000000000u / 240u, qPrintable(QString("a frame took %1 ms to cook, longer than its period").arg(maxCookNs / 1e6)));
        QVERIFY2(dragLate <= idleLate + 3, qPrintable(QString("dragging: %1 late frames, idle: %2").arg(dragLate).arg(idleLate)));
    }

    // Replace the regression swivel with the pole swivel and back while the take
    // plays in real time: no probed frame lost or repeated, and the swivel changes
    // at the switches no faster than the blend allows.
    void replaceWithWhileATakePlays()
    {
        QTemporaryDir dir;
        Answers answers;
        MainWindow w(registry_, optionsIn(dir.path(), answers, 240.0));
        QVERIFY(w.openFile(example("sword-fitted.kgraph")));
        GraphDocument& doc = w.document();
        const NodeId swivel = doc.findNode("swivel");
        QVERIFY(doc.replacementTypes(swivel).contains("body.pole_swivel"));
        QVERIFY(doc.addProbe(swivel, "left_arm"));
        QVERIFY(w.runtime()->sync());
        w.transport()->play();
        QTRY_VERIFY(w.transport()->time() > 1.0);
        QVERIFY(doc.replaceNode(swivel, "body.pole_swivel"));
        QCOMPARE(doc.node(swivel)->type, QString("body.pole_swivel"));
        QTRY_VERIFY(w.transport()->time() > 2.0);
        doc.undoStack()->undo();   // back to the regression
        QCOMPARE(doc.node(swivel)->type, QString("body.regression_swivel"));
        QTRY_VERIFY(w.transport()->time() > 3.0);
        w.transport()->pause();
        QTest::qWait(50);
        w.runtime()->drainProbes();
        const ProbeHistory* h = w.runtime()->history(swivel, "left_arm");
        QVERIFY(h);
        QVERIFY(h->size() > 600);
        double maxStep = 0;
        for (std::size_t i = 1; i < h->size(); ++i) {
            QCOMPARE(h->frame(i), h->frame(i - 1) + 1);   // none lost, none repeated
            maxStep = std::max(maxStep, std::abs(h->values(i)[0] - h->values(i - 1)[0]));
        }
        // The same two estimators offline, unblended: their largest per-frame change
        // and their largest disagreement bound what the blend lets through.
        double natural = 0, disagreement = 0;
        {
            GraphDocument a(registry_), b(registry_);
            QVERIFY(loadGraph(example("sword-fitted.kgraph"), a).ok);
            QVERIFY(loadGraph(example("sword-fitted.kgraph"), b).ok);
            QVERIFY(b.replaceNode(b.findNode("swivel"), "body.pole_swivel"));
            GraphRuntime ra(a, 240.0), rb(b, 240.0);
            auto pa = ra.addProbe(a.findNode("swivel"), "left_arm", 1 << 12);
            auto pb = rb.addProbe(b.findNode("swivel"), "left_arm", 1 << 12);
            QVERIFY(ra.sync() && rb.sync());
            ra.scheduler().runOffline(960, 240.0, [&](std::int64_t) { ra.drainProbes(); });
            rb.scheduler().runOffline(960, 240.0, [&](std::int64_t) { rb.drainProbes(); });
            const ProbeHistory* ha = ra.history(a.findNode("swivel"), "left_arm");
            const ProbeHistory* hb = rb.history(b.findNode("swivel"), "left_arm");
            QCOMPARE(ha->size(), hb->size());
            for (std::size_t i = 1; i < ha->size(); ++i) {
                natural = std::max({natural, std::abs(ha->values(i)[0] - ha->values(i - 1)[0]),
                                    std::abs(hb->values(i)[0] - hb->values(i - 1)[0])});
                disagreement = std::max(disagreement, std::abs(ha->values(i)[0] - hb->values(i)[0]));
            }
        }
        const double blendFrames = 5.0;
        qInfo("largest step %.3f deg; unblended: natural %.3f, disagreement %.3f", maxStep, natural, disagreement);
        QVERIFY2(maxStep <= natural + disagreement / blendFrames + 1e-6,
                 qPrintable(QString("a step of %1 deg at a swap").arg(maxStep)));
    }
};

// The child editor of autosaveRecoveryAfterTheEditorIsKilled: opens the sword
// example, makes an unsaved edit, autosaves, says READY and waits to be killed.
static int autosaveChild(const QString& dir)
{
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    EditorOptions o;
    o.settingsFile = dir + QStringLiteral("/child-settings.ini");
    o.recoveryDir = dir + QStringLiteral("/recovery");
    o.examplesDir = examplesDir();
    o.autosaveMs = 100;
    o.askSaveChanges = [](const QString&) { return QMessageBox::Discard; };
    MainWindow w(registry, o);
    if (!w.openFile(example("sword-fitted.kgraph")) || !w.document().renameNode(w.document().findNode("grip"), "hands"))
        return 3;
    QObject::connect(w.autosave(), &Autosave::autosaved, &w, [] {
        std::printf("READY\n");
        std::fflush(stdout);
    });
    return QApplication::exec();
}

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc == 3 && QByteArray(argv[1]) == "--autosave-child")
        return autosaveChild(QString::fromLocal8Bit(argv[2]));
    TestUiShell test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_ui_shell.moc"
