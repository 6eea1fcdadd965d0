// A graph file never destroys a user's file (issue 24; nodes/io/output_files.h):
// body.bvh_writer and io.take_recorder refuse to replace an existing file that is not
// their format's Kinegraph file, unless the user chose the path this session
// (--bvh-out, --record-take, --set NODE.file=, the editor's file picker) or allowed
// it (run --overwrite). A previous output of the same writer is replaced without a
// question. Each refusal leaves the file byte-identical, in one line naming the node
// and the file.
#include "nodes/io/output_files.h"
#include "support/cli_process.h"
#include "support/example_copy.h"
#include "support/mocap_data.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

namespace {

const QByteArray kNotes = "my notes: do not lose these\nline 2\n";

QByteArray readAll(const QString& path) { return test::readFileBytes(path); }

void writeFile(const QString& path, const QByteArray& bytes) { QVERIFY(test::writeFileBytes(path, bytes)); }

// The golf example saved into `dir` with its BVH writer enabled on `bvhFile`
// (relative to the graph's folder) and, when `takeFile` is given, an
// io.take_recorder on the source's trackers writing it.
QString golfGraph(const QTemporaryDir& dir, const QString& bvhFile, const QString& takeFile = {})
{
    return test::copyExampleGraph(
        dir, "golf.kgraph", "shared.kgraph",
        [&](const QString& type, QJsonObject& params) {
            if (type == "body.bvh_writer") {
                params["enabled"] = true;
                params["file"] = bvhFile;
            }
        },
        [&](QJsonArray& nodes, QJsonArray& links) {
            if (takeFile.isEmpty())
                return;
            nodes.append(QJsonObject{{"id", 900}, {"name", "recorder"}, {"type", "io.take_recorder"},
                                     {"params", QJsonObject{{"file", takeFile}}}});
            for (const char* port : {"shoulder", "waist", "tool"})
                links.append(QJsonObject{{"from", QJsonObject{{"node", 1}, {"port", port}}},
                                         {"to", QJsonObject{{"node", 900}, {"port", port}}}});
        });
}

} // namespace

class TestOutputFiles : public QObject {
    Q_OBJECT

private slots:
    void graphCannotReplaceAFileKinegraphDidNotWrite();
    void overwriteLetsItReplaceTheFile();
    void aPreviousOutputIsReplacedWithoutAQuestion();
    void aPathTheUserGaveIsTheirChoice();
    void aForeignBvhIsNotOurs();
    void takeRecorderFollowsTheSameRule();
    void consentIsPerPathOrAll();
};

void TestOutputFiles::graphCannotReplaceAFileKinegraphDidNotWrite()
{
    QTemporaryDir dir;
    const QString victim = dir.filePath("notes.txt");
    writeFile(victim, kNotes);
    const QString graph = golfGraph(dir, "notes.txt");
    QVERIFY(!graph.isEmpty());
    const test::CliResult r = test::runCli({"run", graph, "--frames", "30", "--quiet"});
    QVERIFY2(test::oneLineError(r, victim), qPrintable(r.err));
    QVERIFY2(r.err.contains("bvh") && r.err.contains("is not a BVH file Kinegraph wrote") && r.err.contains("--overwrite"),
             qPrintable(r.err));
    QCOMPARE(readAll(victim), kNotes);
    QVERIFY(!QFile::exists(victim + ".part"));
}

void TestOutputFiles::overwriteLetsItReplaceTheFile()
{
    QTemporaryDir dir;
    const QString victim = dir.filePath("notes.txt");
    writeFile(victim, kNotes);
    const test::CliResult r = test::runCli({"run", golfGraph(dir, "notes.txt"), "--frames", "30", "--quiet", "--overwrite"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(readAll(victim).startsWith("HIERARCHY\nROOT waist"));
}

void TestOutputFiles::aPreviousOutputIsReplacedWithoutAQuestion()
{
    QTemporaryDir dir;
    const QString graph = golfGraph(dir, "swing.bvh");
    const test::CliResult first = test::runCli({"run", graph, "--frames", "30", "--quiet"});
    QVERIFY2(first.exitCode == 0, qPrintable(first.err));
    const QByteArray thirty = readAll(dir.filePath("swing.bvh"));
    QVERIFY(thirty.contains("Frames: 30"));
    QVERIFY(nodes::isKinegraphFile(dir.filePath("swing.bvh"), nodes::OutputFormat::Bvh));
    const test::CliResult second = test::runCli({"run", graph, "--frames", "40", "--quiet"});
    QVERIFY2(second.exitCode == 0, qPrintable(second.err));
    QVERIFY(readAll(dir.filePath("swing.bvh")).contains("Frames: 40"));
    // An empty file has nothing to lose.
    writeFile(dir.filePath("empty.bvh"), {});
    const test::CliResult empty = test::runCli({"run", golfGraph(dir, "empty.bvh"), "--frames", "10", "--quiet"});
    QVERIFY2(empty.exitCode == 0, qPrintable(empty.err));
}

void TestOutputFiles::aPathTheUserGaveIsTheirChoice()
{
    QTemporaryDir dir;
    const QString graph = golfGraph(dir, "swing.bvh");
    // --set NODE.file=...: the user named the file.
    const QString setVictim = dir.filePath("set.txt");
    writeFile(setVictim, kNotes);
    const test::CliResult viaSet = test::runCli({"run", graph, "--frames", "20", "--quiet", "--set", "bvh.file=set.txt"});
    QVERIFY2(viaSet.exitCode == 0, qPrintable(viaSet.err));
    QVERIFY(readAll(setVictim).startsWith("HIERARCHY"));
    // --bvh-out: the same.
    const QString outVictim = dir.filePath("out.txt");
    writeFile(outVictim, kNotes);
    const test::CliResult viaOut =
        test::runCli({"run", graph, "--frames", "20", "--quiet", "--set", "bvh.enabled=false", "--bvh-out", outVictim});
    QVERIFY2(viaOut.exitCode == 0, qPrintable(viaOut.err));
    QVERIFY(readAll(outVictim).startsWith("HIERARCHY"));
}

void TestOutputFiles::aForeignBvhIsNotOurs()
{
    REQUIRE_MOCAP_DATA(mocap);
    QTemporaryDir dir;
    // A CMU BVH is a BVH, but not one Kinegraph wrote: a graph may not replace it.
    const QString cmu = dir.filePath("walk.bvh");
    QVERIFY(QFile::copy(mocap + "/02_08_iclone.bvh", cmu));
    QFile::setPermissions(cmu, QFile::ReadOwner | QFile::WriteOwner);
    const QByteArray before = readAll(cmu);
    QVERIFY(!before.isEmpty());
    QVERIFY(!nodes::isKinegraphFile(cmu, nodes::OutputFormat::Bvh));
    const test::CliResult r = test::runCli({"run", golfGraph(dir, "walk.bvh"), "--frames", "10", "--quiet"});
    QVERIFY2(test::oneLineError(r, cmu), qPrintable(r.err));
    QCOMPARE(readAll(cmu), before);
}

void TestOutputFiles::takeRecorderFollowsTheSameRule()
{
    QTemporaryDir dir;
    const QString victim = dir.filePath("take.csv");
    writeFile(victim, "time,x\n0,1\n");
    const QString graph = golfGraph(dir, "swing.bvh", "take.csv");
    const test::CliResult refused = test::runCli({"run", graph, "--frames", "20", "--quiet"});
    QVERIFY2(test::oneLineError(refused, victim), qPrintable(refused.err));
    QVERIFY2(refused.err.contains("recorder") && refused.err.contains("is not a take file Kinegraph wrote"), qPrintable(refused.err));
    QCOMPARE(readAll(victim), QByteArray("time,x\n0,1\n"));
    // A take Kinegraph wrote is the recorder's own.
    QFile::remove(victim);
    QVERIFY(QFile::copy(QStringLiteral(KG_SOURCE_DIR "/examples/takes/golf-swing.csv"), victim));
    QFile::setPermissions(victim, QFile::ReadOwner | QFile::WriteOwner);
    const test::CliResult replaced = test::runCli({"run", graph, "--frames", "20", "--quiet"});
    QVERIFY2(replaced.exitCode == 0, qPrintable(replaced.err));
    QVERIFY(readAll(victim).startsWith("# kinegraph-take "));
    QVERIFY(readAll(victim).size() < QFileInfo(QStringLiteral(KG_SOURCE_DIR "/examples/takes/golf-swing.csv")).size());
}

void TestOutputFiles::consentIsPerPathOrAll()
{
    QTemporaryDir dir;
    const QString a = dir.filePath("a.txt"), b = dir.filePath("b.txt");
    writeFile(a, kNotes);
    writeFile(b, kNotes);
    nodes::clearOverwriteConsent();
    QString why;
    QVERIFY(!nodes::checkOutputFile(a, nodes::OutputFormat::Bvh, &why));
    QVERIFY2(why.startsWith("file: ") && why.contains(a), qPrintable(why));
    nodes::allowOverwriting(QDir(dir.path()).relativeFilePath(a).prepend(dir.path() + "/sub/../"));
    QVERIFY(nodes::checkOutputFile(a, nodes::OutputFormat::Bvh, &why));   // the same file, however it is spelled
    QVERIFY(!nodes::checkOutputFile(b, nodes::OutputFormat::Bvh, &why));
    nodes::allowOverwritingAll(true);
    QVERIFY(nodes::checkOutputFile(b, nodes::OutputFormat::Take, &why));
    nodes::clearOverwriteConsent();
    QVERIFY(!nodes::checkOutputFile(a, nodes::OutputFormat::Bvh, &why));
    // A missing file, and a folder that is not there, as before.
    QVERIFY(nodes::checkOutputFile(dir.filePath("new.bvh"), nodes::OutputFormat::Bvh, &why));
    QVERIFY(!nodes::checkOutputFile(dir.filePath("no/such/new.bvh"), nodes::OutputFormat::Bvh, &why));
    QVERIFY2(why.contains("does not exist"), qPrintable(why));
}

QTEST_GUILESS_MAIN(TestOutputFiles)
#include "tst_output_files.moc"
