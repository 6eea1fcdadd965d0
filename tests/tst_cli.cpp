// kinegraph-cli, run as a separate process: help texts, probe CSV output of `run`
// (layout, timing, determinism, overrides), `format` and the one-line errors of
// every misuse.
#include "support/cli_process.h"

#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"

#include <QDir>
#include <QFile>
#include <QJsonObject>
#include <QJsonDocument>
#include <QJsonArray>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace kg {
namespace {

using CliResult = test::CliProcessResult;

CliResult runCli(const QStringList& args) { return test::runCliProcess(args); }

QString example(const char* name) { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/%1").arg(QLatin1String(name)); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// One probe CSV: header columns and the rows as numbers.
struct Csv {
    QStringList header;
    QList<QList<double>> rows;
};

// Parses `text`; false if any line has a different column count from the header or
// a cell that is not a number.
bool parseCsv(const QByteArray& text, Csv* csv)
{
    QList<QByteArray> lines = text.split('\n');
    if (lines.isEmpty() || !text.endsWith('\n'))
        return false;
    lines.removeLast();   // after the final newline
    csv->header = QString::fromUtf8(lines.takeFirst()).split(',');
    for (const QByteArray& line : lines) {
        const QList<QByteArray> cells = line.split(',');
        if (cells.size() != csv->header.size())
            return false;
        QList<double> row;
        for (const QByteArray& c : cells) {
            bool ok = false;
            row << c.toDouble(&ok);
            if (!ok)
                return false;
        }
        csv->rows << row;
    }
    return true;
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();

    void helpTexts_data();
    void helpTexts();
    void noArgumentsIsAUsageError();
    void nodesListsTypes();
    void runWritesProbeCsv();
    void runIsDeterministic();
    void rateChangesTimes();
    void setOverridesParameter();
    void savedProbesAreTappedAndAMissingOneIsSkipped();
    void formatWritesWhatTheEditorSaves();
    void formatWritesNothingWhenAFileDoesNotLoad();
    void errors_data();
    void errors();

private:
    // Runs turning-tracker for `frames` with channels.ry and front_point.point probed,
    // plus `extra` arguments; returns the CSV text (empty on failure, test failed).
    QByteArray trackerCsv(int frames, const QStringList& extra = {});

    QTemporaryDir tmp_;
    QString tracker_;
    QString badJson_;
    QString badParam_;
};

void TestCli::initTestCase()
{
    QVERIFY(QFile::exists(QStringLiteral(KG_CLI_PATH)));
    QVERIFY(tmp_.isValid());
    tracker_ = example("turning-tracker.kgraph");
    QVERIFY(QFile::exists(tracker_));

    badJson_ = tmp_.filePath("corrupt.kgraph");
    QFile bad(badJson_);
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\n  \"format\": \"kinegraph-graph\",\n  \"version\": 1,\n  \"nodes\": [,]\n}\n");
    bad.close();

    badParam_ = tmp_.filePath("bad-phase.kgraph");
    QFile phase(badParam_);
    QVERIFY(phase.open(QIODevice::WriteOnly));
    phase.write(R"({"format": "kinegraph-graph", "version": 1,
                    "nodes": [{"id": 1, "type": "time.oscillator", "name": "o", "params": {"phase": 999}}]})");
    phase.close();
}

QByteArray TestCli::trackerCsv(int frames, const QStringList& extra)
{
    static int counter = 0;
    const QString csv = tmp_.filePath(QStringLiteral("probe%1.csv").arg(++counter));
    const CliResult r = runCli(QStringList{"run", tracker_, "--quiet", "--frames", QString::number(frames), "--probe",
                                           "channels.ry", "--probe", "front_point.point", "--probe-out", csv}
                               + extra);
    if (r.exitCode != 0) {
        qWarning("kinegraph-cli failed (%d): %s", r.exitCode, r.err.constData());
        return {};
    }
    return readAll(csv);
}

void TestCli::helpTexts_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QStringList>("mentions");
    QTest::newRow("program --help") << QStringList{"--help"} << QStringList{"Usage", "run GRAPH", "nodes", "--help"};
    QTest::newRow("program -h") << QStringList{"-h"} << QStringList{"Usage", "run GRAPH"};
    QTest::newRow("run --help") << QStringList{"run", "--help"}
                                << QStringList{"--frames", "--rate", "--set", "NODE.PARAM=VALUE", "--probe",
                                               "--probe-out", "--plugins", "--dump-plan", "--quiet", "graph"};
    QTest::newRow("nodes --help") << QStringList{"nodes", "--help"} << QStringList{"--plugins", "--verbose"};
    QTest::newRow("format --help") << QStringList{"format", "--help"} << QStringList{"--check", "--plugins", "FILE.kgraph"};
}

void TestCli::helpTexts()
{
    QFETCH(QStringList, args);
    QFETCH(QStringList, mentions);
    const CliResult r = runCli(args);
    QCOMPARE(r.exitCode, 0);
    const QString out = QString::fromUtf8(r.out);
    for (const QString& m : mentions)
        QVERIFY2(out.contains(m), qPrintable(QStringLiteral("'%1' not in:\n%2").arg(m, out)));
    QVERIFY(r.err.isEmpty());
}

void TestCli::noArgumentsIsAUsageError()
{
    const CliResult r = runCli({});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("Usage"), r.err.constData());   // a usage error goes to stderr
    QVERIFY(r.out.isEmpty());
}

void TestCli::nodesListsTypes()
{
    const CliResult r = runCli({"nodes", "--verbose"});
    QCOMPARE(r.exitCode, 0);
    const QString out = QString::fromUtf8(r.out);
    QVERIFY(out.contains(QRegularExpression("^time\\.oscillator\\s", QRegularExpression::MultilineOption)));
    QVERIFY(out.contains(QRegularExpression("^math\\.muladd\\s", QRegularExpression::MultilineOption)));
    QVERIFY2(out.contains(QRegularExpression("par phase\\s+scalar = 0 deg")), qPrintable(out));
    // Vec3 defaults are listed in the x,y,z form --set takes.
    QVERIFY2(out.contains(QRegularExpression("par p\\s+vec3 = 0,0,0 m")), qPrintable(out));
}

void TestCli::runWritesProbeCsv()
{
    const QString csvPath = tmp_.filePath("run.csv");
    const CliResult r = runCli({"run", tracker_, "--frames", "120", "--probe", "channels.ry", "--probe",
                                "front_point.point", "--probe-out", csvPath});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("frames: 120 at 60 Hz"), r.out.constData());
    QVERIFY(r.out.contains(csvPath.toUtf8()));

    const QByteArray text = readAll(csvPath);
    QVERIFY(text.startsWith("frame,time,channels.ry,front_point.point.x,front_point.point.y,front_point.point.z\n"));
    Csv csv;
    QVERIFY(parseCsv(text, &csv));
    QCOMPARE(csv.header.join(','),
             QStringLiteral("frame,time,channels.ry,front_point.point.x,front_point.point.y,front_point.point.z"));
    QCOMPARE(csv.rows.size(), 120);
    for (qsizetype i = 0; i < csv.rows.size(); ++i) {
        QCOMPARE(csv.rows[i][0], double(i));
        QCOMPARE(csv.rows[i][1], double(i) / 60.0);   // the writer prints round-trip exact numbers
        for (double v : csv.rows[i])
            QVERIFY(std::isfinite(v));
    }
    // The turn oscillator (amplitude 60, triangle) drives the yaw; the point bobs.
    double maxRy = 0;
    for (const QList<double>& row : csv.rows)
        maxRy = std::max(maxRy, std::abs(row[2]));
    QVERIFY(maxRy <= 60.0 + 1e-9);
    QVERIFY(maxRy > 55.0);
}

void TestCli::runIsDeterministic()
{
    const QByteArray a = trackerCsv(120);
    const QByteArray b = trackerCsv(120);
    QVERIFY(!a.isEmpty());
    QCOMPARE(a.count('\n'), 121);
    QCOMPARE(b, a);
}

void TestCli::rateChangesTimes()
{
    const QByteArray at60 = trackerCsv(120);
    const QByteArray at120 = trackerCsv(120, {"--rate", "120"});
    Csv csv;
    QVERIFY(parseCsv(at120, &csv));
    QCOMPARE(csv.rows.size(), 120);
    for (qsizetype i = 0; i < csv.rows.size(); ++i) {
        QCOMPARE(csv.rows[i][0], double(i));
        QCOMPARE(csv.rows[i][1], double(i) / 120.0);
    }
    QVERIFY(at120 != at60);
}

void TestCli::setOverridesParameter()
{
    Csv base, set;
    QVERIFY(parseCsv(trackerCsv(120), &base));
    QVERIFY(parseCsv(trackerCsv(120, {"--set", "turn.amplitude=10"}), &set));
    QCOMPARE(set.rows.size(), 120);
    double maxBase = 0, maxSet = 0;
    for (const QList<double>& row : base.rows)
        maxBase = std::max(maxBase, std::abs(row[2]));
    for (const QList<double>& row : set.rows)
        maxSet = std::max(maxSet, std::abs(row[2]));
    QVERIFY2(maxSet <= 10.0 + 1e-9, qPrintable(QString::number(maxSet)));
    QVERIFY(maxSet > 9.0);   // the triangle starts at -amplitude
    QVERIFY(maxBase > 10.0);
}

// The graph's saved probes are what --probe-out writes; one on an output the node
// does not have is skipped with a warning, and the run goes on.
void TestCli::savedProbesAreTappedAndAMissingOneIsSkipped()
{
    QFile src(tracker_);
    QVERIFY(src.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(src.readAll()).object();
    QJsonObject layout = root.value("layout").toObject();
    layout["probes"] = QJsonArray{QJsonObject{{"node", 4}, {"port", "ry"}}, QJsonObject{{"node", 2}, {"port", "nope"}}};
    root["layout"] = layout;
    const QString path = tmp_.filePath("saved-probes.kgraph"), csv = tmp_.filePath("saved.csv");
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(root).toJson());
    out.close();
    const CliResult r = runCli({"run", path, "--frames", "10", "--quiet", "--probe", "turn.value", "--probe-out", csv});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("saved probe turn.nope not tapped"), r.err.constData());
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readLine().trimmed(), QByteArray("frame,time,channels.ry,turn.value"));
}

// format rewrites a file that is not in the canonical form with the bytes the
// editor saves for it (graphToJson of the loaded graph), leaves a canonical one
// alone, and lists what it rewrote; --check lists the same, writes nothing and
// exits 1, then 0 once all are canonical.
void TestCli::formatWritesWhatTheEditorSaves()
{
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    GraphDocument doc(registry);
    QVERIFY(loadGraph(tracker_, doc).ok);
    const QByteArray canonical = graphToJson(doc);
    // The same graph written compactly (another form of the same JSON), and canonically.
    const QString loose = tmp_.filePath("loose.kgraph"), tidy = tmp_.filePath("tidy.kgraph");
    const QByteArray compact = QJsonDocument::fromJson(readAll(tracker_)).toJson(QJsonDocument::Compact);
    QVERIFY(compact != canonical);
    for (const auto& [path, bytes] : {std::pair{loose, compact}, std::pair{tidy, canonical}}) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }

    CliResult r = runCli({"format", "--check", loose, tidy});
    QCOMPARE(r.exitCode, 1);
    QCOMPARE(r.out, (loose + "\n").toUtf8());
    QVERIFY2(r.err.isEmpty(), r.err.constData());
    QCOMPARE(readAll(loose), compact);   // --check writes nothing
    QCOMPARE(readAll(tidy), canonical);

    r = runCli({"format", loose, tidy});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.out, (loose + "\n").toUtf8());
    QCOMPARE(readAll(loose), canonical);
    QCOMPARE(readAll(tidy), canonical);

    r = runCli({"format", "--check", loose, tidy});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.isEmpty());
    // And the editor's open-and-save of the formatted file changes no byte.
    GraphDocument again(registry);
    QVERIFY(loadGraph(loose, again).ok);
    QCOMPARE(graphToJson(again), readAll(loose));
}

// A file that does not load stops format before anything is written, with the
// loader's message on one line.
void TestCli::formatWritesNothingWhenAFileDoesNotLoad()
{
    const QString loose = tmp_.filePath("loose-too.kgraph");
    const QByteArray compact = QJsonDocument::fromJson(readAll(tracker_)).toJson(QJsonDocument::Compact);
    {
        QFile f(loose);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(compact);
    }
    for (const QStringList& order : {QStringList{loose, badParam_}, QStringList{badParam_, loose}}) {
        const CliResult r = runCli(QStringList{"format"} + order);
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.count('\n') == 1, r.err.constData());
        QVERIFY2(r.err.contains(badParam_.toUtf8()) && r.err.contains("$.nodes[0].params.phase")
                     && r.err.contains("nothing written"),
                 r.err.constData());
        QCOMPARE(readAll(loose), compact);
    }
}

void TestCli::errors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("exitCode");           // 1: a failed run, 2: a usage error
    QTest::addColumn<QStringList>("mentions");   // each must appear in the message

    const QString missing = tmp_.filePath("no-such.kgraph");
    QTest::newRow("missing graph file") << QStringList{"run", missing} << 1 << QStringList{missing, "cannot open"};
    QTest::newRow("corrupt graph") << QStringList{"run", badJson_} << 1
                                   << QStringList{badJson_, "$", "line 4", "not valid JSON"};
    QTest::newRow("invalid parameter in graph") << QStringList{"run", badParam_} << 1
                                                << QStringList{badParam_, "$.nodes[0].params.phase", "999"};
    QTest::newRow("--set unknown node") << QStringList{"run", tracker_, "--set", "nobody.amplitude=1"} << 1
                                        << QStringList{"--set", "nobody"};
    QTest::newRow("--set unknown param") << QStringList{"run", tracker_, "--set", "turn.loudness=1"} << 1
                                         << QStringList{"turn", "loudness"};
    QTest::newRow("--set bad value") << QStringList{"run", tracker_, "--set", "turn.amplitude=big"} << 1
                                     << QStringList{"turn.amplitude", "big", "expected a number"};
    QTest::newRow("--set out of range") << QStringList{"run", tracker_, "--set", "turn.phase=999"} << 1
                                        << QStringList{"turn.phase", "999", "range"};
    QTest::newRow("--set without value") << QStringList{"run", tracker_, "--set", "turn.amplitude"} << 1
                                         << QStringList{"turn.amplitude", "NODE.PARAM=VALUE"};
    QTest::newRow("--probe unknown port") << QStringList{"run", tracker_, "--probe", "channels.yaw"} << 1
                                          << QStringList{"channels", "yaw", "outputs: tx, ty, tz, rx, ry, rz"};
    QTest::newRow("--probe unknown node") << QStringList{"run", tracker_, "--probe", "ghost.value"} << 1
                                          << QStringList{"ghost"};
    QTest::newRow("--probe not dotted") << QStringList{"run", tracker_, "--probe", "turn"} << 1
                                        << QStringList{"turn", "NODE.PORT"};
    QTest::newRow("--probe-out without --probe") << QStringList{"run", tracker_, "--probe-out", tmp_.filePath("x.csv")}
                                                 << 2 << QStringList{"--probe-out", "--probe"};
    QTest::newRow("--probe-out unwritable")
        << QStringList{"run", tracker_, "--probe", "turn.value", "--probe-out", tmp_.filePath("no/dir/x.csv")} << 1
        << QStringList{tmp_.filePath("no/dir/x.csv")};
    QTest::newRow("--frames -3") << QStringList{"run", tracker_, "--frames", "-3"} << 2 << QStringList{"--frames", "-3"};
    QTest::newRow("--frames text") << QStringList{"run", tracker_, "--frames", "many"} << 2
                                   << QStringList{"--frames", "many"};
    QTest::newRow("--rate 0") << QStringList{"run", tracker_, "--rate", "0"} << 2 << QStringList{"--rate", "'0'"};
    QTest::newRow("--rate -5") << QStringList{"run", tracker_, "--rate", "-5"} << 2 << QStringList{"--rate", "-5"};
    QTest::newRow("unknown option") << QStringList{"run", tracker_, "--bogus"} << 2 << QStringList{"bogus"};
    QTest::newRow("run without graph") << QStringList{"run"} << 2 << QStringList{"GRAPH"};
    QTest::newRow("format without files") << QStringList{"format"} << 2 << QStringList{"format", "FILE.kgraph"};
    QTest::newRow("format missing file") << QStringList{"format", missing} << 1 << QStringList{missing, "cannot open"};
    QTest::newRow("format --check corrupt graph") << QStringList{"format", "--check", badJson_} << 1
                                                  << QStringList{badJson_, "line 4", "not valid JSON", "nothing written"};
    QTest::newRow("unknown command") << QStringList{"frobnicate"} << 2 << QStringList{"frobnicate", "--help"};
}

void TestCli::errors()
{
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QStringList, mentions);

    const CliResult r = runCli(args);
    QVERIFY2(r.exitCode > 0, qPrintable(QString::number(r.exitCode)));
    QCOMPARE(r.exitCode, exitCode);
    QVERIFY2(r.err.endsWith('\n') && r.err.count('\n') == 1, r.err.constData());   // exactly one line
    const QString msg = QString::fromUtf8(r.err).trimmed();
    QVERIFY2(msg.startsWith("kinegraph-cli: "), qPrintable(msg));
    for (const QString& m : mentions)
        QVERIFY2(msg.contains(m), qPrintable(QStringLiteral("'%1' not in: %2").arg(m, msg)));
    QVERIFY2(r.out.isEmpty(), r.out.constData());   // nothing half-done on stdout
}

} // namespace kg

QTEST_GUILESS_MAIN(kg::TestCli)
#include "tst_cli.moc"
