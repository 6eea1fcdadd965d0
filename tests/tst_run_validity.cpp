// A result that rests on too little is not given with exit 0 (issue 24): `run` counts
// how often each tracker the graph uses was valid (runs/tracker_validity.h), prints the
// fractions in its summary, and exits 1 naming a tracker that was never valid, unless
// --keep-going. A tracker that is only sometimes invalid (a dropout) is a legitimate
// take and runs as before.
#include "runs/tracker_validity.h"
#include "support/cli_process.h"
#include "support/example_copy.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

namespace {

// The bundled take `name` with `tracker`'s valid flag cleared on the frames `invalid`
// picks (by frame index), written into `dir`.
QString takeWithout(const QTemporaryDir& dir, const QString& name, const QByteArray& tracker,
                    const std::function<bool(int)>& invalid)
{
    QFile in(QStringLiteral(KG_SOURCE_DIR "/examples/takes/") + name);
    if (!in.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    QByteArray out;
    int validColumn = -1, frame = 0;
    while (!in.atEnd()) {
        QByteArray line = in.readLine();
        if (line.startsWith('#')) {
            out += line;
            continue;
        }
        QList<QByteArray> cells = line.trimmed().split(',');
        if (validColumn < 0) {
            validColumn = int(cells.indexOf(tracker + ".valid"));
            out += line;
            continue;
        }
        if (invalid(frame++))
            cells[validColumn] = "0";
        out += cells.join(',') + '\n';
    }
    const QString path = dir.filePath(name);
    QFile f(path);
    if (validColumn < 0 || !f.open(QIODevice::WriteOnly))
        return {};
    f.write(out);
    return path;
}

// The golf example in `dir` playing `take`.
QString golfGraph(const QTemporaryDir& dir, const QString& take)
{
    return test::copyExampleGraph(dir, "golf.kgraph", "golf.kgraph", [&](const QString& type, QJsonObject& params) {
        if (type == "source.take")
            params["file"] = take;
    });
}

} // namespace

class TestRunValidity : public QObject {
    Q_OBJECT

private slots:
    void aTrackerNeverValidFailsTheRun();
    void keepGoingAcceptsIt();
    void aDropoutIsALegitimateTake();
    void fitRefusesATrunkTrackerNeverValid();
};

void TestRunValidity::aTrackerNeverValidFailsTheRun()
{
    QTemporaryDir dir;
    const QString graph = golfGraph(dir, takeWithout(dir, "golf-swing.csv", "tool", [](int) { return true; }));
    QVERIFY(!graph.isEmpty());
    const test::CliResult r = test::runCli({"run", graph, "--frames", "240"});
    QVERIFY2(test::oneLineError(r, "take.tool was never valid (0 of 240 frames)"), qPrintable(r.err));
    QVERIFY2(r.out.contains("trackers valid: take.shoulder 100%, take.waist 100%, take.tool 0%"), qPrintable(r.out));
}

void TestRunValidity::keepGoingAcceptsIt()
{
    QTemporaryDir dir;
    const QString graph = golfGraph(dir, takeWithout(dir, "golf-swing.csv", "tool", [](int) { return true; }));
    const test::CliResult r = test::runCli({"run", graph, "--frames", "240", "--keep-going"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("take.tool 0%"));
}

void TestRunValidity::aDropoutIsALegitimateTake()
{
    QTemporaryDir dir;
    // The tool lost for a quarter second (30 of 240 frames at 120 Hz).
    const QString graph = golfGraph(dir, takeWithout(dir, "golf-swing.csv", "tool", [](int f) { return f >= 100 && f < 130; }));
    const test::CliResult r = test::runCli({"run", graph, "--frames", "240", "--rate", "120"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("take.tool 87.5%"), qPrintable(r.out));
    QVERIFY(r.out.contains("take.shoulder 100%"));
}

void TestRunValidity::fitRefusesATrunkTrackerNeverValid()
{
    QTemporaryDir dir;
    const QString take = takeWithout(dir, "sword-02_07.csv", "shoulder", [](int) { return true; });
    QVERIFY(!take.isEmpty());
    const QString out = dir.filePath("set.json");
    const test::CliResult r = test::runCli({"fit", "--take", take, "--body", KG_SOURCE_DIR "/examples/takes/sword-02_07.body.json",
                                            "--sport", "sword", "--out", out});
    QVERIFY2(test::oneLineError(r, "the shoulder tracker was never valid"), qPrintable(r.err));
    QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestRunValidity)
#include "tst_run_validity.moc"
