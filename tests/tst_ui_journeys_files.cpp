// The editor's journeys with files, through the whole window with real input
// events: Save As of a bundled example through the file dialog (typed, as a user
// does) into a folder of the user's, then open it again through the dialog and run
// it with no problem (issue 22, defect 2: the saved file pointed nowhere); and Replace
// With each swivel estimator from the canvas's context menu, each run with no
// problem and saved, then scored by `kinegraph-cli eval` on a take none of them was
// tuned on, within that estimator's documented held-out error (docs/accuracy.md).
// Each journey ends with a screenshot in KG_BINARY_DIR/journeys.
#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/shell/main_window.h"
#include "ui/shell/problems_panel.h"
#include "ui/shell/transport.h"
#include "support/cli_process.h"
#include "support/example_copy.h"
#include "support/journey_editor.h"
#include "support/mocap_data.h"

#include <QFileDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>

#include <array>
#include <functional>

using namespace kg;
using namespace kg::test;

namespace {

// Answers the next file dialog the window opens: waits for it (up to 5 s), notes
// the folder it opened in, types `path` into its file name field and presses Return.
// *answered is set once typed.
void answerFileDialog(QObject* context, const QString& path, QString* openedIn, bool* answered)
{
    auto* poll = new QTimer(context);
    auto tries = std::make_shared<int>(0);
    QObject::connect(poll, &QTimer::timeout, context, [=] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog) {
            if (++*tries > 100)
                poll->deleteLater();
            return;
        }
        poll->stop();
        poll->deleteLater();
        *openedIn = dialog->directory().absolutePath();
        auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
        if (!name) {
            dialog->reject();
            return;
        }
        name->setFocus();
        QTest::keyClick(name, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(name, path);
        *answered = true;
        QTest::keyClick(name, Qt::Key_Return);
    });
    poll->start(50);
}

// Sets an environment variable for one scope.
struct ScopedEnv {
    QByteArray name, old;
    bool had;
    ScopedEnv(const char* n, const QByteArray& value) : name(n), old(qgetenv(n)), had(qEnvironmentVariableIsSet(n))
    {
        qputenv(n, value);
    }
    ~ScopedEnv() { had ? qputenv(name.constData(), old) : qunsetenv(name.constData()); }
};

} // namespace

class TestUiJourneysFiles : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }
    void aSetForAnotherSportShowsOnItsNode();

    void saveAsThroughTheDialogThenReopenAndRun()
    {
        QTemporaryDir home;
        const ScopedEnv h("HOME", home.path().toUtf8());
        const ScopedEnv c("XDG_CONFIG_HOME", home.filePath(".config").toUtf8());   // no user-dirs.dirs: ~/Documents
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        QTRY_VERIFY(e.w().runtime()->compiles() > 0);

        // File > Save As (Ctrl+Shift+S): the dialog opens in a folder of the user's,
        // not the install's examples; the user types another folder's file.
        const QString target = home.filePath("shows/2027/sword-mine.kgraph");
        QVERIFY(QDir().mkpath(QFileInfo(target).absolutePath()));
        QString openedIn;
        bool answered = false;
        answerFileDialog(this, target, &openedIn, &answered);
        QTest::keyClick(&e.w(), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY(answered);
        QCOMPARE(openedIn, home.filePath("Documents/Kinegraph"));
        QTRY_COMPARE(e.w().currentFile(), target);
        QVERIFY(QFileInfo::exists(target));
        QVERIFY2(e.errors.isEmpty(), qPrintable(e.errors.join('\n')));
        QVERIFY2(e.w().problems()->logText().contains("rebased"), qPrintable(e.w().problems()->logText()));

        // New (Ctrl+N), then File > Open (Ctrl+O) of the saved file, typed in the dialog.
        // (Offscreen, a closed dialog does not hand activation back as a window manager
        // does: the test gives it back.)
        e.w().activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&e.w()));
        QTest::keyClick(&e.w(), Qt::Key_N, Qt::ControlModifier);
        QTRY_VERIFY(e.w().currentFile().isEmpty());
        answered = false;
        answerFileDialog(this, target, &openedIn, &answered);
        QTest::keyClick(&e.w(), Qt::Key_O, Qt::ControlModifier);
        QTRY_VERIFY(answered);
        QTRY_COMPARE(e.w().currentFile(), target);
        QVERIFY2(e.errors.isEmpty(), qPrintable(e.errors.join('\n')));
        e.w().activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&e.w()));

        // Play (the button): it runs, with no problem on any node, and the body moves.
        auto* bar = e.w().findChild<TransportBar*>();
        QVERIFY(bar);
        QTest::mouseClick(bar->playButton(), Qt::LeftButton);
        QTRY_VERIFY(e.w().transport()->time() > 0.5);
        QTest::qWait(200);
        QVERIFY(e.w().runtime()->lastErrors().isEmpty());
        QCOMPARE(e.nodeProblems(), 0);
        QVERIFY(!mainPose().empty());
        e.screenshot("save-as-reopened");
        QTest::mouseClick(bar->findChild<QToolButton*>(QStringLiteral("stopButton")), Qt::LeftButton);
        QVERIFY(!e.w().transport()->running());
    }

    void replaceEachEstimatorAndScoreIt()
    {
        REQUIRE_MOCAP_DATA(dir);
        QTemporaryDir out;
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("sword.kgraph")));
        GraphDocument& doc = e.w().document();
        const NodeId swivel = doc.findNode("swivel");
        QVERIFY(swivel != kInvalidNode);
        auto* bar = e.w().findChild<TransportBar*>();
        QVERIFY(bar);
        // The held-out error of each estimator on CMU 02_08 (no estimator was fitted or
        // tuned on it), pipeline effectors, two-handed frames, mean cm: L elbow, R elbow,
        // L knee, R knee. docs/accuracy.md: "Held-out accuracy" (the pole swivel is the
        // `heuristic` row, the paper's preset the Table 3 row), and for the learned
        // model the leave-one-take-out row of 02_08 for the elbows and the constant
        // row for the knees (the learned legs must beat holding the calibration).
        struct Estimator {
            const char* type;
            std::array<double, 4> heldOut;
        };
        const Estimator estimators[] = {
            {"body.pole_swivel", {5.7, 6.1, 1.6, 11.5}},
            {"body.regression_swivel", {9.9, 7.5, 12.4, 16.7}},
            {"body.learned_swivel", {6.47, 6.62, 2.2, 12.0}},
        };
        const char* joints[] = {"left_elbow", "right_elbow", "left_knee", "right_knee"};
        for (const Estimator& est : estimators) {
            const QString type = QLatin1String(est.type);
            if (doc.node(swivel)->type != type)
                QVERIFY2(replaceByContextMenu(e, swivel, type), est.type);
            QCOMPARE(doc.node(swivel)->type, type);
            QTest::mouseClick(bar->playButton(), Qt::LeftButton);
            QTRY_VERIFY(e.w().transport()->time() > 0.4);
            QTest::qWait(200);
            const NodeStatus* s = e.w().runtime()->status()->find(swivel);
            QVERIFY(s);
            QVERIFY2(s->problem.isEmpty(), qPrintable(type + ": " + s->problem));
            QCOMPARE(e.nodeProblems(), 0);
            e.screenshot(qPrintable(QStringLiteral("replace-") + type.section('.', 1)));
            QTest::mouseClick(bar->findChild<QToolButton*>(QStringLiteral("stopButton")), Qt::LeftButton);

            const QString graph = out.filePath(type.section('.', 1) + QStringLiteral(".kgraph"));
            QVERIFY(e.w().saveAs(graph));
            const QString json = out.filePath(type.section('.', 1) + QStringLiteral(".json"));
            const CliProcessResult r = runCliProcess(
                {"eval", graph, "--mocap", dir + "/02_08_iclone.bvh", "--effectors", "pipeline", "--json", json, "--quiet"});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QFile f(json);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QJsonObject metrics = QJsonDocument::fromJson(f.readAll()).object().value("joints").toObject();
            QString row = type + ":";
            for (int j = 0; j < 4; ++j) {
                const double mean = metrics.value(joints[j]).toObject().value("mean_cm").toDouble(-1);
                row += QStringLiteral(" %1 %2 cm (held out %3)").arg(joints[j]).arg(mean, 0, 'f', 2).arg(est.heldOut[size_t(j)]);
                // The documented numbers are rounded to 0.1 or 0.01 cm.
                QVERIFY2(mean >= 0 && mean <= est.heldOut[size_t(j)] + 0.06, qPrintable(row));
            }
            qInfo("%s", qPrintable(row));
        }
    }
};

// A set from another sport, as a user tries one (issue 24): the graph runs, and the
// problems list names each state the set lacks, one row each. Declaring the graph's
// sport (Run > Graph Sport > golf) adds the sport's row; Ctrl+Z takes it back; the
// sport is saved with the graph and read again.
void TestUiJourneysFiles::aSetForAnotherSportShowsOnItsNode()
{
    QTemporaryDir dir;
    const QString path = copyExampleGraph(dir, "golf.kgraph", "mine.kgraph", [](const QString& type, QJsonObject& params) {
        if (type == "body.regression_swivel")
            params["file"] = QStringLiteral(KG_SOURCE_DIR "/examples/regressions/sword.json");
    });
    QJsonObject root = QJsonDocument::fromJson(readFileBytes(path)).object();
    root.remove("sport");
    QVERIFY(writeFileBytes(path, QJsonDocument(root).toJson()));

    Editor e(registry_);
    QVERIFY(e.w().openFile(path));
    const auto rows = [&](const char* text) {
        int n = 0;
        for (const QString& l : e.w().problems()->lines())
            n += l.contains(QLatin1String(text)) ? 1 : 0;
        return n;
    };
    QTRY_COMPARE(rows("swivel: set sword.json has no formula for the"), 2);   // arms, legs
    QCOMPARE(rows("is for sword and this graph is for golf"), 0);             // no sport declared

    QAction* golf = menuAction(e.w().menuBar(), "Run", "golf");
    QVERIFY(golf);
    golf->trigger();
    QTRY_COMPARE(rows("swivel: set sword.json is for sword and this graph is for golf"), 1);
    QCOMPARE(rows("swivel: set sword.json has no formula for the"), 2);
    QVERIFY(e.w().isWindowModified());
    e.w().view()->setFocus();
    QTest::keyClick(e.w().view(), Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(rows("is for sword and this graph is for golf"), 0);
    QCOMPARE(e.w().document().sport(), QString());

    golf->trigger();
    QVERIFY(e.w().save());
    QCOMPARE(QJsonDocument::fromJson(readFileBytes(path)).object().value("sport").toString(), QStringLiteral("golf"));
    Editor again(registry_);
    QVERIFY(again.w().openFile(path));
    QCOMPARE(again.w().document().sport(), QStringLiteral("golf"));
    QTRY_VERIFY(!again.w().problems()->lines().filter("is for sword and this graph is for golf").isEmpty());
}

QTEST_MAIN(TestUiJourneysFiles)
#include "tst_ui_journeys_files.moc"
