// The plugin SDK end to end, as a plugin author meets it: this build's SDK installed
// to a temporary prefix (`cmake --install --component sdk`), examples/plugins
// configured and built out of the tree with find_package(Kinegraph), the plugins
// loaded by kinegraph-cli (--plugins and $KINEGRAPH_PLUGIN_PATH), run in a graph,
// shown in the editor's palette; their nodes' arithmetic checked in this process;
// and each refused kind of plugin giving its one line while the rest goes on.
//
// The build takes most of the time (two small modules); initTestCase does it once.
#include "graph/node_library.h"
#include "graph/node_registry.h"
#include "graph/plugin_loader.h"
#include "runs/node_plugins.h"
#include "tests/support/cli_process.h"
#include "tests/support/journey_editor.h"
#include "tests/support/node_harness.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/node_palette.h"
#include "ui/canvas/palette_panel.h"
#include "ui/shell/problems_panel.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

#include <cmath>
#include <numbers>

using namespace kg;

namespace {

struct ProcessResult {
    int exitCode = -1;
    QString out, err;
};

ProcessResult runProcess(const QString& program, const QStringList& args, int timeoutMs,
                         const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    ProcessResult r;
    if (!p.waitForStarted(10000) || !p.waitForFinished(timeoutMs) || p.exitStatus() != QProcess::NormalExit) {
        p.kill();
        p.waitForFinished(5000);
        r.err = QStringLiteral("%1 did not finish: %2").arg(program, p.errorString());
        return r;
    }
    r.exitCode = p.exitCode();
    r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
}

QString cliPath() { return QStringLiteral(KG_CLI_PATH); }
QString testPlugins() { return QStringLiteral(KG_PLUGIN_DIR "/test"); }
QString refusedPlugins() { return QStringLiteral(KG_PLUGIN_DIR "/refused"); }

// The line of `text` that starts with `typeName` and a space.
QString lineOf(const QString& text, const QString& typeName)
{
    for (const QString& line : text.split(QLatin1Char('\n')))
        if (line.startsWith(typeName + QLatin1Char(' ')))
            return line;
    return {};
}

TrackerSample sampleAt(const Vec3& p, const Quat& q, double t, bool valid = true)
{
    TrackerSample s;
    s.pose.position = p;
    s.pose.rotation = q;
    s.timestamp = t;
    s.quality = 1.0f;
    s.valid = valid;
    return s;
}

double rms(const std::vector<double>& v)
{
    double sum = 0;
    for (double x : v)
        sum += x * x;
    return std::sqrt(sum / double(v.size()));
}

// A deterministic jitter of about +-1 (xorshift), the same on every run.
struct Jitter {
    std::uint32_t state = 2463534242u;
    double next()
    {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return double(state) / 4294967295.0 * 2.0 - 1.0;
    }
};

} // namespace

class TestPluginSdk : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void installsTheSdkAndNothingPrivate();
    void installedHeadersIncludeOnlyInstalledHeaders();
    void pluginsLinkTheEngineAndNotQtGui();
    void cliListsThePluginsWithLibraryAndVersion();
    void pluginPathFromTheEnvironment();
    void predictAheadIsExactAtConstantVelocity();
    void predictAheadPassesThroughUntilItKnowsAVelocity();
    void oneEuroScalarIsTheFirstOrderLowPassAtRest();
    void oneEuroTrackerSmoothsJitterOncePerNewSample();
    void graphWithPluginNodesRuns();
    void refusedPluginsEachGiveOneLineAndTheRestGoesOn();
    void editorPaletteMarksPluginsAndTheLogSaysWhatLoaded();

private:
    QString oneEuroPath() const { return build_ + QStringLiteral("/one_euro/libkinegraph-one-euro.so"); }
    QString latencyPath() const { return build_ + QStringLiteral("/latency/libkinegraph-latency.so"); }
    QStringList pluginArgs() const
    {
        return {"--plugins", QFileInfo(oneEuroPath()).path(), "--plugins", QFileInfo(latencyPath()).path()};
    }
    // A registry with the built-in nodes and both example plugins, loaded here.
    bool loadExamples(NodeRegistry& registry)
    {
        runs::setUpNodeRegistry(registry, {});
        for (const QString& path : {oneEuroPath(), latencyPath()}) {
            const PluginLoadResult r = loadNodePlugin(path, registry);
            if (!r.ok) {
                qWarning("%s", qPrintable(r.error));
                return false;
            }
        }
        return true;
    }

    QTemporaryDir tmp_;
    QString prefix_, build_;
};

void TestPluginSdk::initTestCase()
{
    qputenv("KINEGRAPH_PLUGIN_PATH", QByteArray());
    QVERIFY(tmp_.isValid());
    prefix_ = tmp_.filePath("sdk");
    build_ = tmp_.filePath("build-plugins");
    const QString cmake = QStringLiteral(KG_CMAKE_COMMAND);

    const ProcessResult install =
        runProcess(cmake, {"--install", KG_BINARY_DIR, "--component", "sdk", "--prefix", prefix_}, 120000);
    QVERIFY2(install.exitCode == 0, qPrintable(install.out + install.err));

    QStringList configure{"-S", KG_SOURCE_DIR "/examples/plugins", "-B", build_, "-G", KG_CMAKE_GENERATOR,
                          "-DCMAKE_PREFIX_PATH=" + prefix_, "-DCMAKE_CXX_COMPILER=" KG_CXX_COMPILER,
                          "-DCMAKE_BUILD_TYPE=RelWithDebInfo"};
    if (!QStringLiteral(KG_MAKE_PROGRAM).isEmpty())
        configure << "-DCMAKE_MAKE_PROGRAM=" KG_MAKE_PROGRAM;
    const ProcessResult configured = runProcess(cmake, configure, 180000);
    QVERIFY2(configured.exitCode == 0, qPrintable(configured.out + configured.err));
    const ProcessResult built = runProcess(cmake, {"--build", build_, "-j", "2"}, 400000);
    QVERIFY2(built.exitCode == 0, qPrintable(built.out + built.err));
    QVERIFY2(QFileInfo::exists(oneEuroPath()), qPrintable(oneEuroPath()));
    QVERIFY2(QFileInfo::exists(latencyPath()), qPrintable(latencyPath()));
}

void TestPluginSdk::installsTheSdkAndNothingPrivate()
{
    const QDir p(prefix_);
    for (const char* f : {"include/kinegraph/graph/node.h", "include/kinegraph/graph/node_spec.h",
                          "include/kinegraph/graph/node_library.h", "include/kinegraph/graph/value_types.h",
                          "include/kinegraph/graph/one_euro.h", "lib/cmake/Kinegraph/KinegraphConfig.cmake",
                          "lib/cmake/Kinegraph/KinegraphConfigVersion.cmake", "lib/cmake/Kinegraph/KinegraphTargets.cmake"})
        QVERIFY2(QFileInfo::exists(p.filePath(f)), f);
    // The library by its soname: the node API version.
    QVERIFY(QFileInfo::exists(p.filePath(QStringLiteral("lib/libkinegraph-graph.so.%1").arg(KG_NODE_API_VERSION))));
    QCOMPARE(KG_NODE_API_VERSION, kNodeApiVersion);
    // The document, the compiler, the runtime and everything above the engine stay private.
    for (const char* f : {"include/kinegraph/graph/graph_document.h", "include/kinegraph/graph/compiler.h",
                          "include/kinegraph/graph/graph_runtime.h", "include/kinegraph/nodes", "include/kinegraph/body",
                          "include/kinegraph/ui", "bin"})
        QVERIFY2(!QFileInfo::exists(p.filePath(f)), f);
    QDirIterator libs(p.filePath("lib"), QDir::Files, QDirIterator::Subdirectories);
    while (libs.hasNext()) {
        const QString f = libs.next();
        QVERIFY2(!f.endsWith(".a") && !f.contains("kg_"), qPrintable(f));
    }
}

void TestPluginSdk::installedHeadersIncludeOnlyInstalledHeaders()
{
    const QDir headers(prefix_ + "/include/kinegraph/graph");
    const QRegularExpression quoted(QStringLiteral("^#include \"([^\"]+)\""), QRegularExpression::MultilineOption);
    const QStringList files = headers.entryList({"*.h"}, QDir::Files);
    QVERIFY(files.size() >= 8);
    for (const QString& name : files) {
        QFile f(headers.filePath(name));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        for (auto it = quoted.globalMatch(text); it.hasNext();) {
            const QString inc = it.next().captured(1);
            QVERIFY2(headers.exists(inc), qPrintable(name + " includes " + inc + ", which is not installed"));
        }
    }
}

void TestPluginSdk::pluginsLinkTheEngineAndNotQtGui()
{
    for (const QString& plugin : {oneEuroPath(), latencyPath()}) {
        const ProcessResult r = runProcess("readelf", {"-d", plugin}, 30000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("[libkinegraph-graph.so.%1]").arg(kNodeApiVersion)), qPrintable(r.out));
        QVERIFY2(!r.out.contains("Qt6Gui") && !r.out.contains("Qt6Widgets"), qPrintable(r.out));
    }
}

void TestPluginSdk::cliListsThePluginsWithLibraryAndVersion()
{
    const test::CliResult r = test::runCli(QStringList{"nodes"} + pluginArgs());
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    for (const char* t : {"filter.one_euro_scalar", "filter.one_euro_transform", "filter.one_euro_tracker"})
        QVERIFY2(lineOf(r.out, t).endsWith("[plugin kinegraph-one-euro 1.0.0]"), qPrintable(lineOf(r.out, t)));
    QVERIFY2(lineOf(r.out, "predict.tracker_ahead").endsWith("[plugin kinegraph-latency 1.0.0]"), qPrintable(r.out));
    QVERIFY(!lineOf(r.out, "math.muladd").isEmpty());
    QVERIFY(!lineOf(r.out, "math.muladd").contains("[plugin"));

    const test::CliResult verbose = test::runCli(QStringList{"nodes", "--verbose"} + pluginArgs());
    QCOMPARE(verbose.exitCode, 0);
    QVERIFY2(verbose.out.contains("    lib " + QFileInfo(latencyPath()).absoluteFilePath()), qPrintable(verbose.out));
    QVERIFY(verbose.out.contains("    par lead_ms"));
}

void TestPluginSdk::pluginPathFromTheEnvironment()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("KINEGRAPH_PLUGIN_PATH", QFileInfo(oneEuroPath()).path() + ":" + QFileInfo(latencyPath()).path());
    const ProcessResult r = runProcess(cliPath(), {"nodes"}, 60000, env);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    QVERIFY(lineOf(r.out, "filter.one_euro_tracker").endsWith("[plugin kinegraph-one-euro 1.0.0]"));
    QVERIFY(lineOf(r.out, "predict.tracker_ahead").endsWith("[plugin kinegraph-latency 1.0.0]"));
}

void TestPluginSdk::predictAheadIsExactAtConstantVelocity()
{
    NodeRegistry registry;
    QVERIFY(loadExamples(registry));
    QCOMPARE(registry.libraryInfoOf("predict.tracker_ahead")->version, QStringLiteral("1.0.0"));
    test::Harness h(registry, "predict.tracker_ahead", {{"lead_ms", 50.0}});
    QVERIFY2(h.configured(), qPrintable(h.error()));

    // 1 m/s along x, 0.5 m/s up, pi rad/s about a tilted axis, sampled at 120 Hz.
    const Vec3 v(1.0, 0.5, 0.0);
    const Vec3 axis = Vec3(0.2, 1.0, 0.1).normalized();
    const double w = std::numbers::pi;
    auto poseAt = [&](double t) {
        return sampleAt(Vec3(0.1, 1.2, -0.3) + v * t, Quat(Eigen::AngleAxisd(w * t, axis)) * Quat(0.9, 0.1, 0.3, 0.2).normalized(), t);
    };
    for (int i = 0; i < 30; ++i) {
        const double t = i / 120.0;
        h.in<TrackerSample>(0) = poseAt(t);
        h.run(i, 120.0);
        const TrackerSample& out = h.out<TrackerSample>(0);
        QVERIFY(out.valid);
        QCOMPARE(out.timestamp, t);   // the sample's time, unchanged
        const TrackerSample expected = poseAt(i == 0 ? t : t + 0.050);   // the first sample knows no velocity
        QVERIFY2((out.pose.position - expected.pose.position).norm() < 1e-9, qPrintable(QString::number(i)));
        QVERIFY2(out.pose.rotation.angularDistance(expected.pose.rotation) < 1e-9, qPrintable(QString::number(i)));
    }
}

void TestPluginSdk::predictAheadPassesThroughUntilItKnowsAVelocity()
{
    NodeRegistry registry;
    QVERIFY(loadExamples(registry));
    test::Harness h(registry, "predict.tracker_ahead", {{"lead_ms", 100.0}, {"max_step_ms", 50.0}});
    QVERIFY2(h.configured(), qPrintable(h.error()));
    auto feed = [&](double x, double t, bool valid = true) {
        h.in<TrackerSample>(0) = sampleAt(Vec3(x, 0, 0), Quat::Identity(), t, valid);
        h.run();
        return h.out<TrackerSample>(0).pose.position.x();
    };
    QCOMPARE(feed(0.0, 0.00), 0.0);    // nothing known yet
    QCOMPARE(feed(0.1, 0.01), 1.1);    // 10 m/s, 0.1 s ahead
    QCOMPARE(feed(0.1, 0.01), 1.1);    // the same sample again (a tracker slower than the graph)
    QCOMPARE(feed(0.1, 0.01, false), 0.1);   // invalid: passed through
    QVERIFY(!h.out<TrackerSample>(0).valid);
    QCOMPARE(feed(0.2, 0.02), 0.2);    // after a dropout, one sample knows no velocity again
    QCOMPARE(feed(0.3, 0.12), 0.3);    // 100 ms apart, above max_step_ms: no velocity trusted
    QVERIFY(std::abs(feed(0.31, 0.13) - 0.41) < 1e-12);   // 1 m/s again
}

void TestPluginSdk::oneEuroScalarIsTheFirstOrderLowPassAtRest()
{
    NodeRegistry registry;
    QVERIFY(loadExamples(registry));
    test::Harness h(registry, "filter.one_euro_scalar", {{"min_cutoff", 2.0}, {"beta", 0.0}});
    QVERIFY2(h.configured(), qPrintable(h.error()));
    // A unit step at 60 Hz: y_n = 1 - (1 - a)^n after the first sample (passed through).
    const double dt = 1.0 / 60.0, r = 2.0 * std::numbers::pi * 2.0 * dt, a = r / (r + 1.0);
    h.in<Scalar>(0) = 0.0;
    h.run(0);
    QCOMPARE(h.out<Scalar>(0), 0.0);
    for (int n = 1; n <= 20; ++n) {
        h.in<Scalar>(0) = 1.0;
        h.run(n);
        QVERIFY2(std::abs(h.out<Scalar>(0) - (1.0 - std::pow(1.0 - a, n))) < 1e-12, qPrintable(QString::number(n)));
    }
    // beta > 0 follows a fast ramp with less lag than beta = 0.
    auto lagAfterRamp = [&](double beta) {
        test::Harness f(registry, "filter.one_euro_scalar", {{"min_cutoff", 1.0}, {"beta", beta}});
        for (int i = 0; i < 60; ++i) {
            f.in<Scalar>(0) = 2.0 * i / 60.0;   // 2 units/s
            f.run(i);
        }
        return 2.0 * 59 / 60.0 - f.out<Scalar>(0);
    };
    QVERIFY2(lagAfterRamp(1.0) < 0.5 * lagAfterRamp(0.0), qPrintable(QStringLiteral("%1 vs %2").arg(lagAfterRamp(1.0)).arg(lagAfterRamp(0.0))));
}

void TestPluginSdk::oneEuroTrackerSmoothsJitterOncePerNewSample()
{
    NodeRegistry registry;
    QVERIFY(loadExamples(registry));
    test::Harness h(registry, "filter.one_euro_tracker");
    QVERIFY2(h.configured(), qPrintable(h.error()));
    // A tracker at rest with 2 mm and 0.5 degree of jitter, sampled at 60 Hz, read by
    // a 120 Hz graph (each sample twice).
    Jitter jitter;
    const Vec3 rest(0.2, 1.4, 0.1);
    std::vector<double> inError, outError, inAngle, outAngle;
    Transform previousOut;
    for (int frame = 0; frame < 480; ++frame) {
        const int sample = frame / 2;
        if (frame % 2 == 0) {
            const Vec3 p = rest + 0.002 * Vec3(jitter.next(), jitter.next(), jitter.next());
            const Quat q(Eigen::AngleAxisd(0.5 * std::numbers::pi / 180.0 * jitter.next(), Vec3::UnitY()));
            h.in<TrackerSample>(0) = sampleAt(p, q, sample / 60.0);
        }
        h.run(frame, 120.0);
        const TrackerSample& out = h.out<TrackerSample>(0);
        QVERIFY(out.valid);
        if (frame % 2 == 1)   // the repeated sample: the output holds
            QVERIFY((out.pose.position - previousOut.position).norm() == 0.0);
        previousOut = out.pose;
        if (sample >= 60 && frame % 2 == 0) {   // after a second of settling
            inError.push_back((h.in<TrackerSample>(0).pose.position - rest).norm());
            outError.push_back((out.pose.position - rest).norm());
            inAngle.push_back(h.in<TrackerSample>(0).pose.rotation.angularDistance(Quat::Identity()));
            outAngle.push_back(out.pose.rotation.angularDistance(Quat::Identity()));
        }
    }
    QVERIFY2(rms(outError) < 0.4 * rms(inError), qPrintable(QStringLiteral("%1 vs %2").arg(rms(outError)).arg(rms(inError))));
    QVERIFY2(rms(outAngle) < 0.4 * rms(inAngle), qPrintable(QStringLiteral("%1 vs %2").arg(rms(outAngle)).arg(rms(inAngle))));

    // An invalid sample passes through as it is.
    h.in<TrackerSample>(0) = sampleAt(Vec3(9, 9, 9), Quat::Identity(), 10.0, false);
    h.run(1000, 120.0);
    QVERIFY(!h.out<TrackerSample>(0).valid);
    QCOMPARE(h.out<TrackerSample>(0).pose.position, Vec3(9, 9, 9));
    // and the next valid one starts the filter again from itself.
    h.in<TrackerSample>(0) = sampleAt(Vec3(1, 2, 3), Quat::Identity(), 10.02);
    h.run(1001, 120.0);
    QCOMPARE(h.out<TrackerSample>(0).pose.position, Vec3(1, 2, 3));
}

void TestPluginSdk::graphWithPluginNodesRuns()
{
    // The sword example with the tool tracker going through both plugins' nodes
    // (take.tool -> ahead -> smooth -> the tool segment), saved beside its take.
    QFile in(QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword.kgraph"));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
    QJsonArray nodes = root["nodes"].toArray();
    nodes.append(QJsonObject{{"id", 901}, {"name", "ahead"}, {"type", "predict.tracker_ahead"}, {"params", QJsonObject{{"lead_ms", 50}}}});
    nodes.append(QJsonObject{{"id", 902}, {"name", "smooth"}, {"type", "filter.one_euro_tracker"}});
    root["nodes"] = nodes;
    QJsonArray links;
    int rewired = 0;
    for (const QJsonValue& l : root["links"].toArray()) {
        QJsonObject link = l.toObject();
        if (link["from"].toObject()["node"].toInt() == 1 && link["from"].toObject()["port"].toString() == "tool") {
            link["from"] = QJsonObject{{"node", 902}, {"port", "out"}};
            ++rewired;
        }
        links.append(link);
    }
    QVERIFY(rewired >= 1);
    links.append(QJsonObject{{"from", QJsonObject{{"node", 1}, {"port", "tool"}}}, {"to", QJsonObject{{"node", 901}, {"port", "in"}}}});
    links.append(QJsonObject{{"from", QJsonObject{{"node", 901}, {"port", "out"}}}, {"to", QJsonObject{{"node", 902}, {"port", "in"}}}});
    root["links"] = links;
    const QString graph = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/.tst_plugin_sdk.kgraph");
    {
        QFile out(graph);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(QJsonDocument(root).toJson());
    }
    const QString csv = tmp_.filePath("probes.csv"), bvh = tmp_.filePath("sword.bvh");
    const test::CliResult r = test::runCli(QStringList{"run", graph, "--frames", "240", "--quiet", "--probe", "take.tool",
                                                       "--probe", "ahead.out", "--probe-out", csv, "--bvh-out", bvh}
                                           + pluginArgs());
    QFile::remove(graph);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    QVERIFY(QFileInfo(bvh).size() > 10000);

    // The prediction 50 ms ahead lands nearer where the tool is 50 ms later than the
    // unpredicted pose does (the take is at 60 Hz: 3 frames).
    QFile probes(csv);
    QVERIFY(probes.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList header = QString::fromUtf8(probes.readLine()).trimmed().split(',');
    const int inX = header.indexOf("take.tool.px"), aheadX = header.indexOf("ahead.out.px");
    QVERIFY2(inX >= 0 && aheadX >= 0, qPrintable(header.join(',')));
    std::vector<Vec3> raw, ahead;
    while (!probes.atEnd()) {
        const QStringList cells = QString::fromUtf8(probes.readLine()).trimmed().split(',');
        raw.emplace_back(cells[inX].toDouble(), cells[inX + 1].toDouble(), cells[inX + 2].toDouble());
        ahead.emplace_back(cells[aheadX].toDouble(), cells[aheadX + 1].toDouble(), cells[aheadX + 2].toDouble());
    }
    QCOMPARE(int(raw.size()), 240);
    double heldError = 0, predictedError = 0;
    for (std::size_t i = 10; i + 3 < raw.size(); ++i) {
        heldError += (raw[i + 3] - raw[i]).norm();
        predictedError += (raw[i + 3] - ahead[i]).norm();
    }
    QVERIFY2(predictedError < 0.6 * heldError, qPrintable(QStringLiteral("%1 vs %2").arg(predictedError).arg(heldError)));
}

void TestPluginSdk::refusedPluginsEachGiveOneLineAndTheRestGoesOn()
{
    const test::CliResult r = test::runCli(QStringList{"nodes", "--plugins", testPlugins(), "--plugins", refusedPlugins()}
                                           + pluginArgs());
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.err.trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    auto lineNaming = [&](const QString& file) {
        for (const QString& l : lines)
            if (l.contains(file))
                return l;
        return QString();
    };
    const QString badVersion = lineNaming(testPlugins() + "/libkg_test_plugin_badversion.so");
    QVERIFY2(badVersion.contains("node API version 999") && badVersion.contains(QStringLiteral("provides version %1").arg(kNodeApiVersion)),
             qPrintable(r.err));
    const QString noEntry = lineNaming(refusedPlugins() + "/libkg_test_plugin_noentry.so");
    QVERIFY2(noEntry.contains("no Qt plugin entry point") && noEntry.contains("refused"), qPrintable(r.err));
    const QString clash = lineNaming(refusedPlugins() + "/libkg_test_plugin_clash.so");
    QVERIFY2(clash.contains("registration failed") && clash.contains("math.muladd") && clash.contains("already registered"),
             qPrintable(r.err));
    for (const QString& l : lines)
        QVERIFY2(l.startsWith("kinegraph-cli: warning: "), qPrintable(l));
    // The rest goes on: the good plugins load, the clash's valid type does not stay,
    // and the built-in type it named is the built-in one still.
    QVERIFY(lineOf(r.out, "plugin.double").endsWith("[plugin kinegraph-test-good 1.0.0]"));
    QVERIFY(lineOf(r.out, "filter.one_euro_scalar").endsWith("[plugin kinegraph-one-euro 1.0.0]"));
    QVERIFY(lineOf(r.out, "plugin.clash_ok").isEmpty());
    QVERIFY(!lineOf(r.out, "math.muladd").isEmpty() && !lineOf(r.out, "math.muladd").contains("[plugin"));

    // A folder that is not there is said too, and is no reason to stop.
    const test::CliResult missing = test::runCli({"nodes", "--plugins", tmp_.filePath("no-such-folder")});
    QCOMPARE(missing.exitCode, 0);
    QVERIFY2(missing.err.trimmed().split('\n').size() == 1 && missing.err.contains("no such plugin folder"), qPrintable(missing.err));
}

void TestPluginSdk::editorPaletteMarksPluginsAndTheLogSaysWhatLoaded()
{
    NodeRegistry registry;
    QStringList log;
    for (const PluginLoadResult& r : runs::setUpNodeRegistry(registry, {QFileInfo(oneEuroPath()).path(), refusedPlugins()}))
        log << runs::describe(r);
    test::Editor editor(registry, log);

    auto* palette = editor.w().findChild<ui::PalettePanel*>();
    QVERIFY(palette);
    QList<QTreeWidgetItem*> items = palette->tree()->findItems("One-Euro (Tracker)", Qt::MatchExactly | Qt::MatchRecursive, 0);
    QCOMPARE(items.size(), 1);
    QCOMPARE(items[0]->data(0, ui::PalettePanel::kPluginMarkRole).toString(), QStringLiteral("plugin kinegraph-one-euro 1.0.0"));
    // Drawn on a second line: the plugin's row is taller than a built-in's.
    palette->tree()->expandAll();
    QVERIFY2(items[0]->toolTip(0).contains(QFileInfo(oneEuroPath()).absoluteFilePath()), qPrintable(items[0]->toolTip(0)));
    QList<QTreeWidgetItem*> builtin = palette->tree()->findItems(registry.find("math.muladd")->displayName, Qt::MatchExactly | Qt::MatchRecursive, 0);
    QVERIFY(!builtin.isEmpty());
    QVERIFY(builtin[0]->data(0, ui::PalettePanel::kPluginMarkRole).toString().isEmpty());
    QVERIFY2(palette->tree()->visualItemRect(items[0]).height() > palette->tree()->visualItemRect(builtin[0]).height(),
             "the plugin mark has its own line");
    // Searching "plugin" finds the plugins' types only.
    palette->searchField()->setText("plugin");
    int listed = 0;
    for (int g = 0; g < palette->tree()->topLevelItemCount(); ++g)
        for (int i = 0; i < palette->tree()->topLevelItem(g)->childCount(); ++i, ++listed)
            QVERIFY(!palette->tree()->topLevelItem(g)->child(i)->data(0, ui::PalettePanel::kPluginMarkRole).toString().isEmpty());
    QCOMPARE(listed, 3);

    const QString logText = editor.w().problems()->logText();
    QVERIFY2(logText.contains("loaded plugin kinegraph-one-euro 1.0.0"), qPrintable(logText));
    QVERIFY2(logText.contains("libkg_test_plugin_clash.so") && logText.contains("registration failed"), qPrintable(logText));

    // The Tab popup marks it too, and adds it.
    ui::GraphView* view = editor.w().view();
    view->setFocus();
    QCursor::setPos(view->viewport()->mapToGlobal(view->viewport()->rect().center()));
    QTest::keyClick(view, Qt::Key_Tab);
    ui::NodePalette* popup = view->palette();
    QVERIFY(popup->isVisible());
    QTest::keyClicks(popup->searchField(), "one euro tracker");
    QCOMPARE(popup->currentType(), QStringLiteral("filter.one_euro_tracker"));
    const QListWidgetItem* current = popup->findChild<QListWidget*>()->currentItem();
    QVERIFY(current);
    QVERIFY2(current->text().endsWith("(plugin kinegraph-one-euro 1.0.0)"), qPrintable(current->text()));
    QTest::keyClick(popup->searchField(), Qt::Key_Return);
    QCOMPARE(editor.w().document().nodeIds().size(), 1);
    QCOMPARE(editor.w().document().typeOf(editor.w().document().nodeIds().first())->typeName, QStringLiteral("filter.one_euro_tracker"));
}

QTEST_MAIN(TestPluginSdk)
#include "tst_plugin_sdk.moc"
