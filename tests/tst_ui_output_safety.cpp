// The editor never writes a file because a graph was opened (issue 24,
// nodes/io/output_files.h): a graph's writers wait for the user's Play or Record,
// even when the program plays the graph at once (as `kinegraph FILE` does); a writer
// aimed at a file Kinegraph did not write asks before it is replaced (the question
// names the node, the graph and the file), and "no" leaves the file byte-identical.
// Walked with real clicks on the transport's Play button.
#include "tests/support/example_copy.h"
#include "tests/support/journey_editor.h"

#include "graph/graph_file.h"
#include "graph/graph_fragment.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "nodes/io/output_files.h"
#include "ui/canvas/graph_view.h"
#include "ui/shell/problems_panel.h"
#include "ui/shell/transport.h"

#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;
using namespace kg::test;

namespace {

const QByteArray kNotes = "my notes: do not lose these\n";

QByteArray readAll(const QString& path) { return readFileBytes(path); }

// The golf example in `dir`, its BVH writer enabled on `bvhFile` beside it: a graph as
// it might come from someone else.
QString sharedGolfGraph(const QTemporaryDir& dir, const QString& bvhFile)
{
    return copyExampleGraph(dir, "golf.kgraph", "shared.kgraph", [&](const QString& type, QJsonObject& params) {
        if (type == "body.bvh_writer") {
            params["enabled"] = true;
            params["file"] = bvhFile;
        }
    });
}

// Clicks Play, plays for `ms`, then stops.
void clickPlayFor(Editor& e, int ms)
{
    QTest::mouseClick(e.w().findChild<TransportBar*>()->playButton(), Qt::LeftButton);
    QTest::qWait(ms);
    e.w().transport()->stop();
    QTest::qWait(200);
}

// Closing the window releases the plan: whatever a writer holds is completed then too.
void closeTheEditor(Editor& e)
{
    e.window.reset();
}

} // namespace

class TestUiOutputSafety : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }
    void init() { nodes::clearOverwriteConsent(); }
    void openingAndPlayingAtOnceWritesNothing();
    void playAsksBeforeReplacingAFileKinegraphDidNotWrite();
    void sayingYesReplacesIt();
    void aPastedWriterWaitsForPlay();

private:
    NodeRegistry registry_;
};

void TestUiOutputSafety::openingAndPlayingAtOnceWritesNothing()
{
    QTemporaryDir dir;
    const QString out = dir.filePath("swing.bvh");
    Editor e(registry_);
    QVERIFY(e.w().openFile(sharedGolfGraph(dir, out)));
    e.w().transport()->play();   // as `kinegraph FILE` plays a graph at once
    QTest::qWait(800);
    QVERIFY(e.w().transport()->playing());
    // The writer says why it waits.
    QTRY_VERIFY2(e.w().problems()->lines().join('\n').contains("not writing yet: press Play or Record"),
                 qPrintable(e.w().problems()->lines().join('\n')));
    e.w().transport()->stop();
    QTest::qWait(200);
    QVERIFY2(!QFile::exists(out), "opening a graph wrote its output");

    QVERIFY(!QFile::exists(out + ".part"));

    // The user's Play: the file is written from this run, and whole on Stop (FILE.part
    // renamed to FILE), with the window still open.
    clickPlayFor(e, 800);
    QVERIFY(e.overwriteQuestions.isEmpty());   // nothing to replace
    QVERIFY(e.w().problems()->logText().contains("outputs on"));
    // The run's write is said with the file's full path, before its first frame.
    QVERIFY2(e.w().problems()->logText().contains("bvh writes " + QFileInfo(out).absoluteFilePath()),
             qPrintable(e.w().problems()->logText()));
    QVERIFY2(readAll(out).startsWith("HIERARCHY\nROOT waist"), "Stop did not complete the user's recording");
    QVERIFY(!QFile::exists(out + ".part"));
    const QByteArray first = readAll(out);
    QVERIFY2(first.contains("MOTION\nFrames:"), first.left(200).constData());

    // Play again from the start: the same node writes the take again, whole on Stop.
    QVERIFY(QFile::remove(out));
    clickPlayFor(e, 500);
    QVERIFY2(readAll(out).startsWith("HIERARCHY\nROOT waist"), "a second run after Stop wrote nothing");
    QVERIFY(!QFile::exists(out + ".part"));
    QVERIFY2(!e.w().problems()->logText().contains("output not written"), qPrintable(e.w().problems()->logText()));
}

void TestUiOutputSafety::playAsksBeforeReplacingAFileKinegraphDidNotWrite()
{
    QTemporaryDir dir;
    const QString notes = dir.filePath("notes.txt");
    QVERIFY(writeFileBytes(notes, kNotes));
    Editor e(registry_);
    QVERIFY(e.w().openFile(sharedGolfGraph(dir, notes)));
    e.overwriteAnswer = false;
    clickPlayFor(e, 600);
    QCOMPARE(e.overwriteQuestions.size(), 1);
    const QString q = e.overwriteQuestions.first();
    QVERIFY2(q.contains("'bvh'") && q.contains("shared.kgraph") && q.contains(notes), qPrintable(q));
    QCOMPARE(readAll(notes), kNotes);
    // The refusal is on the node, naming the file; the document is kept.
    QTRY_VERIFY(!e.w().runtime()->lastErrors().isEmpty());
    QVERIFY2(e.w().runtime()->lastErrors().first().message.contains("is not a BVH file Kinegraph wrote"),
             qPrintable(e.w().runtime()->lastErrors().first().message));
    QVERIFY(e.w().document().findNode("bvh") != kInvalidNode);
}

void TestUiOutputSafety::sayingYesReplacesIt()
{
    QTemporaryDir dir;
    const QString notes = dir.filePath("notes.txt");
    QVERIFY(writeFileBytes(notes, kNotes));
    Editor e(registry_);
    QVERIFY(e.w().openFile(sharedGolfGraph(dir, notes)));
    e.overwriteAnswer = true;
    clickPlayFor(e, 800);
    QCOMPARE(e.overwriteQuestions.size(), 1);
    // Playing again asks nothing: the user said yes for this file.
    clickPlayFor(e, 300);
    QCOMPARE(e.overwriteQuestions.size(), 1);
    closeTheEditor(e);
    QTRY_VERIFY2(readAll(notes).startsWith("HIERARCHY"), "the file the user allowed was not written");
}

// A writer pasted from the clipboard (text from a colleague or a web page) is a graph
// from elsewhere: with the outputs already on, it still waits for the user's next
// Play, and the log says so.
void TestUiOutputSafety::aPastedWriterWaitsForPlay()
{
    QTemporaryDir dir;
    const QString out = dir.filePath("pasted.bvh");
    GraphDocument shared(registry_);
    QVERIFY(loadGraph(sharedGolfGraph(dir, out), shared).ok);
    const QByteArray fragment =
        QJsonDocument(graphFragmentToJson(shared, {shared.findNode("pose"), shared.findNode("bvh")})).toJson();

    Editor e(registry_);
    QVERIFY(e.w().openFile(QStringLiteral(KG_SOURCE_DIR "/examples/graphs/golf.kgraph")));
    clickPlayFor(e, 300);   // the user's Play: outputs on
    QVERIFY(nodes::graphOutputsArmed());
    QApplication::clipboard()->setText(QString::fromUtf8(fragment));
    GraphView* view = e.w().view();
    view->setFocus();
    QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
    QTRY_VERIFY(e.w().document().nodeIds().size() == shared.nodeIds().size() + 2);
    QVERIFY2(e.w().problems()->logText().contains("not writing until you press Play or Record"),
             qPrintable(e.w().problems()->logText()));
    e.w().transport()->play();   // a run the user did not start from the transport
    QTest::qWait(500);
    e.w().transport()->stop();
    QTest::qWait(200);
    QVERIFY2(!QFile::exists(out) && !QFile::exists(out + ".part"), "a pasted writer wrote before the user's Play");

    clickPlayFor(e, 600);
    closeTheEditor(e);
    QTRY_VERIFY2(readAll(out).startsWith("HIERARCHY\nROOT waist"), "the user's Play did not start the pasted writer");
}

QTEST_MAIN(TestUiOutputSafety)
#include "tst_ui_output_safety.moc"
