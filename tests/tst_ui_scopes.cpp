// Probe scopes (ui/scopes): the model holds every sample a probe records at 240 Hz
// for 10 s, or counts what it lost (history cap, full ring); the channels of each
// value type (transforms as Tx..Rz in degrees); the state timeline against the raw
// state samples of kinegraph-cli; the scope's CSV export against `kinegraph-cli run
// --probe-out` of the same run (byte-equal); the cursor; pause while data keeps
// arriving; wheel zoom and drag scroll; the pixels of a trace and a state band; the
// panel following the document's probe list; the canvas's probe mark and "Show in
// Scope" in the main window. Offscreen.
#include "support/cli_process.h"

#include "body/euler.h"
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "graph/probe_csv.h"
#include "nodes/builtin_library.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/wire_item.h"
#include "ui/scopes/port_unit.h"
#include "ui/scopes/scope_model.h"
#include "ui/scopes/scope_palette.h"
#include "ui/scopes/scope_panel.h"
#include "ui/scopes/scope_widget.h"
#include "ui/scopes/take_timeline.h"
#include "ui/shell/main_window.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QDockWidget>
#include <QListWidget>
#include <QPushButton>
#include <QSet>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace kg;
using namespace kg::ui;

namespace {

constexpr double kRate = 240.0;
constexpr int kFrames = 2400;   // 10 s at 240 Hz

QString example(const QString& name) { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/") + name; }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

double wave(std::int64_t frame) { return std::sin(double(frame) / kRate * 2.0 * std::numbers::pi); }

// Pushes frames [from, to) of a 1 Hz sine into the ring, draining it into the
// history every 24 frames (the editor's 100 ms at 240 Hz), as the runtime would.
void feed(ProbeRing& ring, ProbeHistory& history, std::int64_t from, std::int64_t to)
{
    for (std::int64_t f = from; f < to; ++f) {
        const double v = wave(f);
        ring.push(f, double(f) / kRate, &v);
        if ((f + 1) % 24 == 0)
            history.drainFrom(ring);
    }
    history.drainFrom(ring);
}

// Shows w (900 x 400) with one Scalar probe "osc.value" reading `history`.
void showScalar(ScopeWidget& w, const ProbeHistory& history)
{
    w.resize(900, 400);
    w.show();
    w.model().addProbe({1, "value"}, "osc.value", typeId<Scalar>());
    w.probesChanged();
    w.model().setSource({1, "value"}, &history);
    w.refresh();
}

// A 1 Hz sine recorded for 10 s at 240 Hz, shown in a scope.
struct FedScope {
    ProbeRing ring{typeId<Scalar>(), 4096};
    ProbeHistory history{typeId<Scalar>(), 1 << 16};
    ScopeWidget scope;
    FedScope()
    {
        feed(ring, history, 0, kFrames);
        showScalar(scope, history);
    }
};

// A type without columns, to check that a scope refuses it with a message.
struct Opaque {
    int x = 0;
};

} // namespace

template <>
struct kg::ValueTraits<Opaque> {
    static constexpr const char* name = "TestOpaque";
    static QStringList columns() { return {}; }
    static void toColumns(const Opaque&, double*) {}
    static bool fromJson(const QJsonValue&, Opaque&, QString*) { return true; }
    static QJsonValue toJson(const Opaque&) { return {}; }
};

class TestUiScopes : public QObject {
    Q_OBJECT

    NodeRegistry registry_;
    QTemporaryDir tmp_;

    // Loads an example into doc, probes `ports` ("node.port", in this order), runs
    // it through a GraphRuntime's scheduler offline for kFrames at kRate, draining
    // the rings into the histories every 24 frames.
    void runExample(GraphDocument& doc, GraphRuntime& runtime, const QString& file, const QStringList& ports)
    {
        const GraphLoadResult r = loadGraph(example(file), doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        for (const QString& p : ports) {
            const QStringList parts = p.split('.');
            QString why;
            QVERIFY2(doc.addProbe(doc.findNode(parts[0]), parts[1], &why), qPrintable(why));
        }
        QVERIFY(runtime.sync());
        runtime.scheduler().runOffline(kFrames, kRate, [&](std::int64_t f) {
            if ((f + 1) % 24 == 0)
                runtime.drainProbes();
        });
        runtime.drainProbes();
    }

private slots:
    void initTestCase()
    {
        nodes::registerBuiltinNodes(registry_);
        QVERIFY(tmp_.isValid());
    }

    // ---- the model ----------------------------------------------------------------------

    void modelHoldsEverySample()
    {
        ProbeRing ring(typeId<Scalar>(), 4096);
        ProbeHistory history(typeId<Scalar>(), 1 << 16);
        feed(ring, history, 0, kFrames);
        ScopeModel m;
        const ProbeRef ref{1, "value"};
        QVERIFY(m.addProbe(ref, "osc.value", typeId<Scalar>()));
        m.setSource(ref, &history, ring.dropped());
        QCOMPARE(history.size(), std::size_t(kFrames));
        for (std::size_t i = 0; i < history.size(); ++i)
            QCOMPARE(history.frame(i), std::int64_t(i));   // contiguous, none lost
        QCOMPARE(m.extent()->begin, 0);
        QCOMPARE(m.extent()->end, kFrames);
        QCOMPARE(m.traces().size(), std::size_t(1));
        for (std::int64_t f = 0; f < kFrames; f += 7)
            QCOMPARE(*m.valueAt(0, f), wave(f));
        QVERIFY(!m.valueAt(0, kFrames));
        QVERIFY(m.overruns().isEmpty());
        // Following, the default window is the last 10 s at 240 Hz: all of it.
        QCOMPARE(m.window().begin, 0);
        QCOMPARE(m.window().end, kFrames);
        const auto [lo, hi] = m.yRange();
        QVERIFY(lo < -1.0 && lo > -1.2);
        QVERIFY(hi > 1.0 && hi < 1.2);
        // A window longer than the data starts at its first frame (no frames before
        // the take on the axis) and fills to the right; a shorter one ends at the newest.
        m.setWindowFrames(4 * kFrames);
        QCOMPARE(m.window().begin, 0);
        QCOMPARE(m.window().end, 4 * kFrames);
        m.setWindowFrames(kFrames / 2);
        QCOMPARE(m.window().begin, kFrames - kFrames / 2);
        QCOMPARE(m.window().end, kFrames);
    }

    void modelCountsOverruns()
    {
        // A history cap smaller than the take: the oldest go, counted.
        ProbeRing ring(typeId<Scalar>(), 4096);
        ProbeHistory history(typeId<Scalar>(), 1000);
        feed(ring, history, 0, kFrames);
        QCOMPARE(history.size(), std::size_t(1000));
        QCOMPARE(history.discarded(), std::uint64_t(kFrames - 1000));
        QCOMPARE(history.frame(0), std::int64_t(kFrames - 1000));
        // A ring nobody drains in time: the newest are dropped, counted.
        ProbeRing small(typeId<Scalar>(), 256);
        const double v = 0;
        for (int f = 0; f < 300; ++f)
            small.push(f, 0, &v);
        QCOMPARE(small.dropped(), std::uint64_t(44));

        ScopeModel m;
        QVERIFY(m.addProbe({1, "a"}, "a.value", typeId<Scalar>()));
        QVERIFY(m.addProbe({2, "b"}, "b.value", typeId<Scalar>()));
        m.setSource({1, "a"}, &history, 0);
        m.setSource({2, "b"}, nullptr, small.dropped());
        const QStringList lost = m.overruns();
        QCOMPARE(lost.size(), 2);
        QVERIFY2(lost[0].contains("1400 oldest samples discarded (history cap 1000)"), qPrintable(lost[0]));
        QVERIFY2(lost[1].contains("ring dropped 44"), qPrintable(lost[1]));
        QCOMPARE(m.extent()->begin, kFrames - 1000);

        ScopeWidget w;
        w.model().addProbe({1, "a"}, "a.value", typeId<Scalar>());
        w.probesChanged();
        w.model().setSource({1, "a"}, &history, 3);
        w.refresh();
        QCOMPARE(w.plottedSamples(0), 1000);
        QVERIFY(w.overrunText().contains("1400 oldest samples discarded"));
        QVERIFY(w.overrunText().contains("ring dropped 3"));
    }

    void channelsPerType_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<QStringList>("names");
        QTest::addColumn<QStringList>("units");
        QTest::addColumn<bool>("isState");
        const QStringList pose{"Tx", "Ty", "Tz", "Rx", "Ry", "Rz"};
        const QStringList poseUnits{"m", "m", "m", "deg", "deg", "deg"};
        QTest::newRow("Scalar") << int(typeId<Scalar>()) << QStringList{""} << QStringList{""} << false;
        QTest::newRow("Vec3") << int(typeId<Vec3>()) << QStringList{"x", "y", "z"} << QStringList{"", "", ""} << false;
        QTest::newRow("Transform") << int(typeId<Transform>()) << pose << poseUnits << false;
        QTest::newRow("TrackerSample") << int(typeId<TrackerSample>()) << pose << poseUnits << false;
        QTest::newRow("Quat") << int(typeId<Quat>()) << QStringList{"Rx", "Ry", "Rz"} << QStringList{"deg", "deg", "deg"}
                              << false;
        QTest::newRow("State") << int(typeId<State>()) << QStringList{} << QStringList{} << true;
        QTest::newRow("Pose") << int(typeId<Pose>()) << QStringList{"joints"} << QStringList{"joints"} << false;
    }
    void channelsPerType()
    {
        QFETCH(int, type);
        QFETCH(QStringList, names);
        QFETCH(QStringList, units);
        QFETCH(bool, isState);
        ScopeChannelSet set;
        QString why;
        QVERIFY2(channelsFor(TypeId(type), &set, &why), qPrintable(why));
        QCOMPARE(set.isState, isState);
        QStringList gotNames, gotUnits;
        for (const ScopeChannel& c : set.channels) {
            gotNames << c.name;
            gotUnits << c.unit;
        }
        QCOMPARE(gotNames, names);
        QCOMPARE(gotUnits, units);
    }

    // The unit of a port without one in its type, from its description (port_unit.h);
    // an undescribed port takes its described sibling's above it.
    void unitsFromPortDescriptions_data()
    {
        QTest::addColumn<QString>("description");
        QTest::addColumn<QString>("unit");
        QTest::newRow("deg") << "Absolute swivel phi, degrees." << "deg";
        QTest::newRow("deg/s") << "Degrees per second, low-passed (50 ms)." << "deg/s";
        QTest::newRow("Hz") << "Records per second per station, measured over the last second (Hz)." << "Hz";
        QTest::newRow("s") << "Seconds since the shoulder's newest record (-1 before the first)." << "s";
        QTest::newRow("m") << "World, metres." << "m";
        QTest::newRow("m/s") << "m/s along forward_axis, tool frame, filtered." << "m/s";
        QTest::newRow("m/s2") << "m/s^2 along forward_axis, tool frame, filtered." << QString::fromUtf8("m/s\u00b2");
        QTest::newRow("on/off") << "1 when this frame's sample was used, 0 when held." << "on/off";
        QTest::newRow("on/off 2") << "1 or 0." << "on/off";
        QTest::newRow("joints") << "Joint count of the published pose." << "joints";
        QTest::newRow("frames") << "Frames handed to the writer in this take." << "frames";
        QTest::newRow("none") << "Blend progress of the arms, 0..1 (1: settled)." << "";
        QTest::newRow("empty") << "" << "";
    }
    void unitsFromPortDescriptions()
    {
        QFETCH(QString, description);
        QFETCH(QString, unit);
        QCOMPARE(unitFromDescription(description), unit);
    }
    void unitOfAnUndescribedSibling()
    {
        const NodeTypeInfo* swivel = registry_.find("body.regression_swivel");
        QVERIFY(swivel);
        QCOMPARE(outputUnit(*swivel, swivel->outputIndex("left_arm")), QString("deg"));
        QCOMPARE(outputUnit(*swivel, swivel->outputIndex("right_leg")), QString("deg"));
        const NodeTypeInfo* split = registry_.find("vec3.decompose");
        QVERIFY(split);
        QCOMPARE(outputUnit(*split, 0), QString());   // no description at all: no unit
        QCOMPARE(outputUnit(*swivel, 99), QString());
    }

    void typeWithoutColumnsIsRefused()
    {
        const TypeId opaque = registerValueType<Opaque>();
        ScopeModel m;
        QString why;
        QVERIFY(!m.addProbe({1, "out"}, "thing.out", opaque, &why));
        QCOMPARE(why, QString("thing.out: type 'TestOpaque' has no columns to plot"));
        QVERIFY(!m.addProbe({1, "out"}, "thing.out", TypeId(9999), &why));
        QVERIFY(why.contains("not registered"));
        QVERIFY(m.probes().empty());
        QVERIFY(m.addProbe({1, "v"}, "thing.v", typeId<Scalar>()));
        QVERIFY(!m.addProbe({1, "v"}, "thing.v", typeId<Scalar>(), &why));
        QVERIFY(why.contains("already"));
    }

    // Rx, Ry, Rz are the Euler YXZ angles in degrees (body/euler.h), as the paper's
    // regressions and transform.decompose read them; Tx..Tz the position in metres.
    void transformChannelsInDegrees()
    {
        ProbeRing ring(typeId<Transform>(), 64);
        ProbeHistory history(typeId<Transform>(), 64);
        const double deg = std::numbers::pi / 180.0;
        for (int f = 0; f < 10; ++f) {
            Transform t;
            t.position = Vec3(0.1 * f, 1.5, -0.25);
            t.rotation = body::quatFromEulerYXZ({(10.0 + f) * deg, (20.0 - 2 * f) * deg, (30.0 + 3 * f) * deg});
            ring.push(f, f / kRate, &t);
        }
        history.drainFrom(ring);
        ScopeModel m;
        QVERIFY(m.addProbe({1, "out"}, "hand.out", typeId<Transform>()));
        m.setSource({1, "out"}, &history);
        QCOMPARE(m.traces().size(), std::size_t(6));
        QCOMPARE(m.traces()[3].name, QString("hand.out Rx"));
        QCOMPARE(m.traces()[3].unit, QString("deg"));
        for (int f = 0; f < 10; ++f) {
            QVERIFY(std::abs(*m.valueAt(0, f) - 0.1 * f) < 1e-12);
            QCOMPARE(*m.valueAt(1, f), 1.5);
            QVERIFY(std::abs(*m.valueAt(3, f) - (10.0 + f)) < 1e-9);
            QVERIFY(std::abs(*m.valueAt(4, f) - (20.0 - 2 * f)) < 1e-9);
            QVERIFY(std::abs(*m.valueAt(5, f) - (30.0 + 3 * f)) < 1e-9);
        }
    }

    void stateSegmentsAndLabels()
    {
        ProbeRing ring(typeId<State>(), 64);
        ProbeHistory history(typeId<State>(), 64);
        const char* labels[] = {"front", "left", "right"};
        const int values[] = {0, 0, 0, 1, 1, 0, 2, 2, 2, 2};
        for (int f = 0; f < 10; ++f) {
            State s;
            s.value = values[f];
            s.setLabel(labels[values[f]]);
            ring.push(100 + f, 0, &s);
        }
        history.drainFrom(ring);
        QCOMPARE(history.stateLabel(2), QString("right"));
        QCOMPARE(history.stateLabel(7), QString());
        ScopeModel m;
        QVERIFY(m.addProbe({1, "state"}, "upper.state", typeId<State>()));
        m.setSource({1, "state"}, &history);
        QVERIFY(m.traces().empty());
        QCOMPARE(m.stateProbes(), std::vector<int>{0});
        const std::vector<StateSegment> all = m.stateSegments(0, 0, 1000);
        const std::vector<StateSegment> expected{
            {100, 103, 0, "front"}, {103, 105, 1, "left"}, {105, 106, 0, "front"}, {106, 110, 2, "right"}};
        QCOMPARE(all, expected);
        // Clipped to the range asked for, the run that covers its start included.
        const std::vector<StateSegment> part = m.stateSegments(0, 104, 107);
        const std::vector<StateSegment> clipped{{104, 105, 1, "left"}, {105, 106, 0, "front"}, {106, 107, 2, "right"}};
        QCOMPARE(part, clipped);
        QCOMPARE(m.stateAt(0, 108)->label, QString("right"));
        QVERIFY(!m.stateAt(0, 99));
        QVERIFY(m.cursorText(104).contains("upper.state left"));
    }

    // ---- a real run -----------------------------------------------------------------------

    // The sword take through the runtime at 240 Hz for 10 s: every frame is in the
    // scope, and each change of the yaw states is where kinegraph-cli's raw samples
    // of the same run put it.
    void stateTimelineMatchesRawSamples()
    {
        const QString csv = tmp_.filePath("states.csv");
        const test::CliProcessResult cli =
            test::runCliProcess({"run", example("sword-fitted.kgraph"), "--rate", "240", "--frames", QString::number(kFrames),
                                 "--probe", "upper_state.state", "--probe", "lower_state.state", "--probe-out", csv, "--quiet"});
        QVERIFY2(cli.exitCode == 0, cli.err.constData());
        QList<QByteArray> rows = readAll(csv).split('\n');
        QCOMPARE(rows.takeFirst(), QByteArray("frame,time,upper_state.state,lower_state.state"));
        rows.removeAll(QByteArray());
        QCOMPARE(rows.size(), kFrames);

        GraphDocument doc(registry_);
        GraphRuntime runtime(doc, kRate);
        runExample(doc, runtime, "sword-fitted.kgraph", {"upper_state.state", "lower_state.state"});
        ScopePanel panel(doc);
        panel.setRuntime(&runtime);
        const ScopeModel& m = panel.scope(0)->model();
        QCOMPARE(m.stateProbes().size(), std::size_t(2));
        int changes = 0;
        for (int lane = 0; lane < 2; ++lane) {
            const ProbeHistory* h = m.probes()[size_t(lane)].history;
            QVERIFY(h);
            QCOMPARE(h->size(), std::size_t(kFrames));
            // Where the raw samples change value.
            std::vector<std::int64_t> starts;
            std::vector<int> values;
            for (int r = 0; r < rows.size(); ++r) {
                const QList<QByteArray> cells = rows[r].split(',');
                const int v = cells[2 + lane].toInt();
                if (values.empty() || values.back() != v) {
                    starts.push_back(cells[0].toLongLong());
                    values.push_back(v);
                }
            }
            const std::vector<StateSegment> segs = m.stateSegments(lane, 0, kFrames);
            QCOMPARE(segs.size(), starts.size());
            for (std::size_t s = 0; s < segs.size(); ++s) {
                QCOMPARE(segs[s].startFrame, starts[s]);
                QCOMPARE(segs[s].endFrame, s + 1 < starts.size() ? starts[s + 1] : std::int64_t(kFrames));
                QCOMPARE(segs[s].value, values[s]);
                const char* names[] = {"front", "left", "right"};
                QCOMPARE(segs[s].label, QString(names[values[s]]));
            }
            changes += int(segs.size()) - 1;
        }
        QVERIFY2(changes >= 2, "the sword take should turn the performer in its first 10 s");
    }

    // The scope's export of a run is the CSV kinegraph-cli writes for the same graph,
    // rate, frames and probes: the same bytes (scalars, states and a transform).
    void csvExportEqualsCli()
    {
        const QStringList ports{"swivel.left_arm", "swivel.right_arm", "upper_state.state", "shoulder.segment"};
        const QString cliCsv = tmp_.filePath("cli.csv");
        QStringList args{"run", example("sword-fitted.kgraph"), "--rate", "240", "--frames", QString::number(kFrames),
                         "--probe-out", cliCsv, "--quiet"};
        for (const QString& p : ports)
            args << "--probe" << p;
        const test::CliProcessResult cli = test::runCliProcess(args);
        QVERIFY2(cli.exitCode == 0, cli.err.constData());

        GraphDocument doc(registry_);
        GraphRuntime runtime(doc, kRate);
        runExample(doc, runtime, "sword-fitted.kgraph", ports);
        ScopePanel panel(doc);
        panel.setRuntime(&runtime);
        QCOMPARE(panel.probesOf(0).size(), ports.size());
        const QString scopeCsv = tmp_.filePath("scope.csv");
        QString why;
        QVERIFY2(panel.exportCsv(0, scopeCsv, &why), qPrintable(why));
        const QByteArray a = readAll(cliCsv), b = readAll(scopeCsv);
        QVERIFY(a.count('\n') == kFrames + 1);
        QVERIFY2(a == b, qPrintable(QStringLiteral("first lines: %1 | %2").arg(QString(a.left(200)), QString(b.left(200)))));
        // Nothing to export without a runtime; a bad path says which.
        QVERIFY(!panel.exportCsv(0, tmp_.filePath("no/such/dir/x.csv"), &why));
        QVERIFY(why.contains("cannot write"));
    }

    // Histories that started at different frames share only some: only those rows.
    void exportAlignsFrames()
    {
        ProbeRing r1(typeId<Scalar>(), 64), r2(typeId<Scalar>(), 64);
        ProbeHistory h1(typeId<Scalar>(), 64), h2(typeId<Scalar>(), 64);
        for (int f = 0; f < 10; ++f) {
            const double v = f;
            r1.push(f, f * 0.5, &v);
            if (f >= 4)
                r2.push(f, f * 0.5, &v);
        }
        h1.drainFrom(r1);
        h2.drainFrom(r2);
        const QString path = tmp_.filePath("aligned.csv");
        std::size_t rows = 0;
        QString why;
        QVERIFY2(writeProbeHistoriesCsv(path, {{"a.v", &h1}, {"b.v", &h2}}, &why, &rows), qPrintable(why));
        QCOMPARE(rows, std::size_t(6));
        QCOMPARE(readAll(path).split('\n')[1], QByteArray("4,2,4,4"));
        QVERIFY(!writeProbeHistoriesCsv(path, {{"a.v", nullptr}}, &why));
        QVERIFY(why.contains("a.v"));
    }

    // ---- the widget -----------------------------------------------------------------------

    void cursorShowsValuesAtItsFrame()
    {
        FedScope fed;
        ScopeWidget& w = fed.scope;
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.plottedSamples(0), kFrames);

        w.setCursorFrame(60);
        QVERIFY2(w.cursorText().startsWith("frame 60 (0.250 s)"), qPrintable(w.cursorText()));
        QVERIFY2(w.cursorText().endsWith("osc.value 1"), qPrintable(w.cursorText()));   // sin(2 pi * 60 / 240) = 1
        // A click in the plot puts the cursor at the frame under the mouse.
        QCustomPlot* plot = w.plot();
        const int x = int(std::lround(plot->xAxis->coordToPixel(1500.0)));
        const int y = plot->axisRect()->rect().center().y();
        QTest::mouseClick(plot, Qt::LeftButton, {}, QPoint(x, y));
        QVERIFY(w.cursorFrame());
        QVERIFY2(std::abs(*w.cursorFrame() - 1500) <= 2, qPrintable(QString::number(*w.cursorFrame())));
        const double expected = *w.model().valueAt(0, *w.cursorFrame());
        QVERIFY2(w.cursorText().contains(QString::number(expected, 'g', 5)), qPrintable(w.cursorText()));
        // Where no probe has a sample.
        w.setCursorFrame(kFrames + 50);
        QVERIFY(w.cursorText().contains("no samples"));
    }

    void pauseFreezesTheWindowWhileDataArrives()
    {
        ProbeRing ring(typeId<Scalar>(), 4096);
        ProbeHistory history(typeId<Scalar>(), 1 << 16);
        ScopeWidget w;
        w.model().addProbe({1, "value"}, "osc.value", typeId<Scalar>());
        w.probesChanged();
        w.model().setSource({1, "value"}, &history);
        w.model().setWindowFrames(1200);
        feed(ring, history, 0, 1200);
        w.refresh();
        QCOMPARE(w.model().window().end, 1200);
        w.findChild<QToolButton*>("pauseButton")->click();
        QVERIFY(w.paused());
        const FrameRange frozen = w.model().window();
        feed(ring, history, 1200, kFrames);
        w.refresh();
        QCOMPARE(w.model().window().begin, frozen.begin);
        QCOMPARE(w.model().window().end, frozen.end);
        QCOMPARE(w.plot()->xAxis->range().upper, double(frozen.end));
        QCOMPARE(w.plottedSamples(0), kFrames);   // the data kept coming
        w.setPaused(false);
        QCOMPARE(w.model().window().end, kFrames);
        QCOMPARE(w.plot()->xAxis->range().upper, double(kFrames));
    }

    void wheelZoomsAndDragScrolls()
    {
        FedScope fed;
        ScopeWidget& w = fed.scope;
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCustomPlot* plot = w.plot();
        const QPoint mid = plot->axisRect()->rect().center();
        const double anchor = plot->xAxis->pixelToCoord(mid.x());
        QWheelEvent in(QPointF(mid), plot->mapToGlobal(QPointF(mid)), QPoint(), QPoint(0, 120), Qt::NoButton,
                       Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot, &in);
        QVERIFY(w.paused());   // zooming leaves the live edge
        QCOMPARE(w.model().windowFrames(), std::int64_t(std::llround(kFrames * 0.8)));
        QVERIFY(std::abs(plot->xAxis->pixelToCoord(mid.x()) - anchor) < 2.0);   // about the mouse
        // A right-button drag to the right shows earlier frames.
        const FrameRange before = w.model().window();
        QTest::mousePress(plot, Qt::RightButton, {}, mid);
        QMouseEvent move(QEvent::MouseMove, QPointF(mid + QPoint(200, 0)), plot->mapToGlobal(QPointF(mid + QPoint(200, 0))),
                         Qt::NoButton, Qt::RightButton, Qt::NoModifier);
        QApplication::sendEvent(plot, &move);
        QTest::mouseRelease(plot, Qt::RightButton, {}, mid + QPoint(200, 0));
        const double framesPerPixel = double(before.length()) / plot->axisRect()->width();
        QVERIFY(w.model().window().begin < before.begin);
        QVERIFY(std::abs(double(before.begin - w.model().window().begin) - 200 * framesPerPixel) < 2.0);
        QCOMPARE(w.model().window().length(), before.length());
    }

    void fixedRange()
    {
        // Auto Y off: fixed at the range shown last, then at the spin boxes.
        FedScope fed;
        ScopeWidget& w = fed.scope;
        const auto shown = w.model().yRange();
        w.findChild<QCheckBox*>("autoY")->setChecked(false);
        QVERIFY(!w.model().autoRange());
        QVERIFY(std::abs(w.model().yRange().first - shown.first) < 1e-3);
        QVERIFY(std::abs(w.model().yRange().second - shown.second) < 1e-3);
        w.findChild<QDoubleSpinBox*>("yMax")->setValue(5.0);
        QCOMPARE(w.model().yRange().second, 5.0);
        QCOMPARE(w.plot()->yAxis->range().upper, 5.0);

        ScopeModel m;
        m.setFixedRange(2.0, -3.0);
        QVERIFY(!m.autoRange());
        QCOMPARE(m.yRange(), std::make_pair(-3.0, 2.0));
        m.setAutoRange(true);
        QCOMPARE(m.yRange(), std::make_pair(-1.0, 1.0));   // nothing to show
    }

    // The pixels where a trace and a state band must be are theirs; elsewhere the
    // plot's background.
    void paintsTracesAndStates()
    {
        ProbeRing ring(typeId<Scalar>(), 4096), states(typeId<State>(), 4096);
        ProbeHistory history(typeId<Scalar>(), 4096), stateHistory(typeId<State>(), 4096);
        for (int f = 0; f < kFrames; ++f) {
            const double v = 0.5;
            ring.push(f, f / kRate, &v);
            State s;
            s.value = f < 1200 ? 0 : 1;
            s.setLabel(f < 1200 ? "backswing" : "downswing");
            states.push(f, f / kRate, &s);
        }
        history.drainFrom(ring);
        stateHistory.drainFrom(states);
        ScopeWidget w;
        w.resize(900, 420);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.model().addProbe({1, "value"}, "level.value", typeId<Scalar>());
        w.model().addProbe({2, "state"}, "phase.state", typeId<State>());
        w.probesChanged();
        w.model().setSource({1, "value"}, &history);
        w.model().setSource({2, "state"}, &stateHistory);
        w.model().setFixedRange(-1.0, 1.0);
        w.refresh();
        QVERIFY(!w.laneArea().isEmpty());
        QVERIFY(w.laneArea().bottom() <= w.traceArea().top());
        const QImage image = w.grab().toImage();
        QCustomPlot* plot = w.plot();
        auto at = [&](double frame, double value) {
            return QPoint(int(std::lround(plot->xAxis->coordToPixel(frame))), int(std::lround(plot->yAxis->coordToPixel(value))))
                + plot->pos();
        };
        auto near = [](QColor a, QColor b) {
            return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) < 90;
        };
        const QColor trace = scope_palette::trace(0);
        int onTrace = 0;
        for (double f = 300; f < 2100; f += 150) {   // away from the legend (top right)
            const QPoint p = at(f, 0.5);
            bool hit = false;
            for (int dy = -1; dy <= 1; ++dy)
                hit = hit || near(image.pixelColor(p + QPoint(0, dy)), trace);
            onTrace += hit;
            const QColor below = image.pixelColor(at(f, -0.37));   // the background, or a grid line
            QVERIFY2(below == scope_palette::plotArea() || below == scope_palette::grid(), qPrintable(below.name()));
        }
        QCOMPARE(onTrace, 12);
        // The bands, aligned with the traces' time axis: backswing before frame 1200.
        const int bandY = w.laneArea().top() + 4;
        const int xEarly = at(300, 0).x(), xLate = at(2100, 0).x();
        QVERIFY(near(image.pixelColor(xEarly, bandY), scope_palette::state(0)));
        QVERIFY(near(image.pixelColor(xLate, bandY), scope_palette::state(1)));
        QVERIFY(scope_palette::state(0) != scope_palette::state(1));
    }

    // A scope of the sword graph's probes in degrees, degrees per second, Hz, on/off
    // flags and a Pose's joint count: one value axis per unit, named by the unit;
    // the traces of one unit share it.
    void valueAxesPerUnit()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(example("sword-fitted.kgraph"), doc).ok);
        QString why;
        const NodeId tracker = doc.addNode("source.tracker", "rig", &why);
        QVERIFY2(tracker != 0, qPrintable(why));
        ScopePanel panel(doc);
        const QList<QPair<QString, QString>> probes{
            {"swivel.left_arm", "deg"},  {"swivel.right_arm", "deg"},   {"upper_state.yaw_rate", "deg/s"},
            {"rig.rate", "Hz"},          {"ik_left_arm.reached", "on/off"}, {"take.finished", "on/off"},
            {"pose.pose", "joints"},     {"render.joints", "joints"},    {"grip.tip", "m"}};
        for (const auto& [port, unit] : probes) {
            const QStringList parts = port.split('.');
            QVERIFY2(panel.showInScope(doc.findNode(parts[0]), parts[1], &why), qPrintable(port + ": " + why));
        }
        panel.resize(1200, 800);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        ScopeWidget& w = *panel.scope(0);
        w.plot()->replot();
        QMap<QString, QCPAxis*> axisOf;   // unit -> its axis
        for (int g = 0; g < w.plot()->graphCount(); ++g) {
            QCPGraph* graph = w.plot()->graph(g);
            QString unit;
            for (const auto& [port, u] : probes)
                if (graph->name().startsWith(port))
                    unit = u;
            QVERIFY2(!unit.isEmpty(), qPrintable(graph->name()));
            QCOMPARE(graph->valueAxis()->label(), unit);
            QVERIFY2(axisOf.value(unit, graph->valueAxis()) == graph->valueAxis(), qPrintable(graph->name()));
            axisOf[unit] = graph->valueAxis();
        }
        QCOMPARE(axisOf.size(), 6);   // deg, deg/s, Hz, on/off, joints, m
        QSet<QCPAxis*> distinct(axisOf.begin(), axisOf.end());
        QCOMPARE(distinct.size(), 6);
        // The lanes do not overlap; the on/off lane shows 0 and 1.
        for (QCPAxis* a : axisOf)
            for (QCPAxis* b : axisOf)
                QVERIFY(a == b || !a->axisRect()->rect().intersects(b->axisRect()->rect()));
        QVERIFY(axisOf["on/off"]->range().contains(0.0) && axisOf["on/off"]->range().contains(1.0));
    }

    // The legend sits outside every plotted area, and names every trace; the newest
    // samples (the top right of the plot) are the trace's pixels.
    void legendLeavesThePlotAreaFree()
    {
        ProbeRing ring(typeId<Scalar>(), 4096);
        ProbeHistory history(typeId<Scalar>(), 4096), second(typeId<Scalar>(), 4096);
        for (int f = 0; f < kFrames; ++f) {
            const double v = f < kFrames - 240 ? -1.0 : 1.0;   // high for the newest second
            ring.push(f, f / kRate, &v);
        }
        history.drainFrom(ring);
        ScopeWidget w;
        w.resize(900, 400);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.model().addProbe({1, "value"}, "a_rather_long_node_name.value", typeId<Scalar>());
        w.model().addProbe({2, "value"}, "b.value", typeId<Scalar>());
        w.probesChanged();
        w.model().setSource({1, "value"}, &history);
        w.model().setFixedRange(-1.2, 1.2);
        w.refresh();
        QCustomPlot* plot = w.plot();
        int shown = 0;
        for (QCPLegend* legend : plot->findChildren<QCPLegend*>()) {
            if (!legend->visible() || legend->itemCount() == 0)
                continue;
            ++shown;
            for (QCPAxisRect* r : plot->axisRects())
                QVERIFY2(!legend->outerRect().intersects(r->rect()), "a legend covers a plot area");
        }
        QVERIFY(shown >= 1);
        for (int g = 0; g < plot->graphCount(); ++g) {
            bool listed = false;
            for (QCPLegend* legend : plot->findChildren<QCPLegend*>())
                listed = listed || (legend->visible() && legend->hasItemWithPlottable(plot->graph(g)));
            QVERIFY2(listed, qPrintable(plot->graph(g)->name()));
        }
        const QImage image = w.grab().toImage();
        QCPGraph* trace = plot->graph(0);
        int onTrace = 0;
        for (int f = kFrames - 200; f < kFrames; f += 20) {
            const QPoint p = QPoint(int(std::lround(trace->keyAxis()->coordToPixel(f))),
                                    int(std::lround(trace->valueAxis()->coordToPixel(1.0)))) + plot->pos();
            bool hit = false;
            for (int dy = -1; dy <= 1; ++dy) {
                const QColor c = image.pixelColor(p + QPoint(0, dy)), want = scope_palette::trace(0);
                hit = hit || std::abs(c.red() - want.red()) + std::abs(c.green() - want.green()) + std::abs(c.blue() - want.blue()) < 60;
            }
            onTrace += hit;
        }
        QCOMPARE(onTrace, 10);
    }

    // The time axis reads seconds of the run (frame / rate), labelled "s": 10 s at
    // 240 Hz is 0..10, not frames 0..2400; at 120 Hz the same frames are 0..20 s.
    void timeAxisInSeconds()
    {
        FedScope fed;
        ScopeWidget& w = fed.scope;
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setFrameRate(kRate);
        auto ticksOf = [&w] {
            w.plot()->replot();
            QCPAxis* time = nullptr;   // the axis that writes the time: the lowest lane's
            for (QCPAxisRect* r : w.plot()->axisRects())
                if (r->axis(QCPAxis::atBottom) && r->axis(QCPAxis::atBottom)->tickLabels())
                    time = r->axis(QCPAxis::atBottom);
            return time;
        };
        QCPAxis* time = ticksOf();
        QVERIFY(time);
        QVERIFY2(time->label().contains("(s)"), qPrintable(time->label()));
        auto maxLabel = [](QCPAxis* axis) {
            double most = -1;
            for (const QString& text : axis->tickVectorLabels()) {
                bool ok = false;
                const double v = text.toDouble(&ok);
                if (!ok)
                    return std::nan("");
                most = std::max(most, v);
            }
            return most;
        };
        QVERIFY(time->tickVectorLabels().size() >= 3);
        double most = maxLabel(time);
        QVERIFY2(most >= 8.0 && most <= 10.0, qPrintable(time->tickVectorLabels().join(' ')));
        // Ticks on round seconds: each label is its tick's frame / rate.
        for (qsizetype i = 0; i < time->tickVector().size(); ++i)
            QVERIFY(std::abs(time->tickVectorLabels()[i].toDouble() - time->tickVector()[i] / kRate) < 1e-9);
        // A rate change leaves the recorded samples at the times they were recorded
        // at (it used to relabel them frame / new rate: 20 s of a 10 s take).
        w.setFrameRate(120.0);
        w.model().setWindowFrames(kFrames);
        w.refresh();
        time = ticksOf();
        most = maxLabel(time);
        QVERIFY2(most >= 8.0 && most <= 10.0, qPrintable(time->tickVectorLabels().join(' ')));
    }

    // Frames to take time: exact at every recorded frame across a rate change (240 Hz
    // then 120 Hz), a seek back, and a one-sample seek while paused.
    void takeTimelineKeepsEachFramesRecordedTime()
    {
        TakeTimeline t;
        std::vector<std::pair<std::int64_t, double>> samples;
        for (std::int64_t f = 0; f < 240; ++f)
            samples.push_back({f, f / 240.0});                 // 1 s at 240 Hz
        for (std::int64_t f = 240; f < 360; ++f)
            samples.push_back({f, 1.0 + (f - 240) / 120.0});   // 1 s more at 120 Hz
        samples.push_back({360, 7.5});                         // a seek while paused
        for (std::int64_t f = 361; f < 400; ++f)
            samples.push_back({f, 0.25 + (f - 361) / 120.0});  // back to 0.25 s, playing
        for (const auto& [f, time] : samples)
            t.append(f, time, f < 250 ? 1 / 240.0 : 1 / 120.0);   // the hint lags the change
        for (const auto& [f, time] : samples)
            QVERIFY2(std::abs(t.timeAt(double(f)) - time) < 1e-9, qPrintable(QString::number(f)));
        QCOMPARE(t.segments().size(), std::size_t(4));
        t.dropBefore(300);
        QCOMPARE(t.segments().size(), std::size_t(3));
        QCOMPARE(t.timeAt(300), 1.5);
        t.append(10, 0.0, 1 / 120.0);   // older than the last: ignored
        QCOMPARE(t.segments().size(), std::size_t(3));
    }

    // The time axis reads take time, the time the transport showed (issue 22, defect
    // 8: it counted run time, 10 000+ after a while): a run that looped after 5 s is
    // labelled 0..5 s twice, each tick with the recorded time of its frame.
    void timeAxisShowsTakeTimeAcrossALoop()
    {
        ProbeRing ring{typeId<Scalar>(), 4096};
        ProbeHistory history{typeId<Scalar>(), 1 << 16};
        const std::int64_t loopAt = kFrames / 2;
        auto takeTime = [loopAt](std::int64_t f) { return double(f < loopAt ? f : f - loopAt) / kRate; };
        for (std::int64_t f = 0; f < kFrames; ++f) {
            const double v = wave(f);
            ring.push(f, takeTime(f), &v);
            if ((f + 1) % 24 == 0)
                history.drainFrom(ring);
        }
        history.drainFrom(ring);
        ScopeWidget w;
        showScalar(w, history);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setFrameRate(kRate);
        w.model().setWindowFrames(kFrames);
        w.refresh();
        w.plot()->replot();
        QCPAxis* time = nullptr;
        for (QCPAxisRect* r : w.plot()->axisRects())
            if (r->axis(QCPAxis::atBottom) && r->axis(QCPAxis::atBottom)->tickLabels())
                time = r->axis(QCPAxis::atBottom);
        QVERIFY(time);
        const QVector<double> ticks = time->tickVector();
        const QVector<QString> labels = time->tickVectorLabels();
        const QString all = QStringList(labels.begin(), labels.end()).join(' ');
        QVERIFY2(ticks.size() >= 6, qPrintable(all));
        int jumps = 0;
        for (qsizetype i = 0; i < ticks.size(); ++i) {
            const double label = labels[i].toDouble();
            QVERIFY2(label <= 5.0 + 1e-9, qPrintable(all));
            // Each label is the take time recorded at its frame.
            const double recorded = takeTime(std::int64_t(std::llround(ticks[i])));
            QVERIFY2(std::abs(label - recorded) < 0.5 / kRate, qPrintable(QStringLiteral("tick at frame %1 reads %2, recorded %3")
                                                                          .arg(ticks[i]).arg(label).arg(recorded)));
            if (i > 0 && label < labels[i - 1].toDouble())
                ++jumps;
            if (i > 0)
                QVERIFY(ticks[i] > ticks[i - 1]);
        }
        QCOMPARE(jumps, 1);   // the loop, once
    }

    // The scope asks for a plot that is readable: at its size hint and its minimum the
    // traces get most of the height; the editor's first-run dock gives it that.
    void scopeHasARoomyDefaultHeight()
    {
        {
            ScopeWidget w;
            w.model().addProbe({1, "value"}, "osc.value", typeId<Scalar>());
            w.probesChanged();
            QVERIFY2(w.sizeHint().height() >= 280, qPrintable(QString::number(w.sizeHint().height())));
            w.resize(w.sizeHint());
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.plot()->replot();
            QVERIFY2(w.traceArea().height() >= 200, qPrintable(QString::number(w.traceArea().height())));
            w.resize(w.minimumSizeHint());
            QCoreApplication::processEvents();
            w.plot()->replot();
            QVERIFY2(w.traceArea().height() >= 150, qPrintable(QString::number(w.traceArea().height())));
        }
        QTemporaryDir dir;
        EditorOptions o;
        o.settingsFile = dir.filePath("settings.ini");
        o.recoveryDir = dir.filePath("recovery");
        o.rateOverride = kRate;
        o.autosaveMs = 600000;
        o.showError = [](const QString&, const QString& m) { QFAIL(qPrintable(m)); };
        MainWindow window(registry_, o);
        QVERIFY(window.openFile(example("sword-fitted.kgraph")));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        for (int pass = 0; pass < 3; ++pass)   // the first-run sizes (queued) and the layout
            QCoreApplication::processEvents();
        QVERIFY(window.scopes()->showInScope(window.document().findNode("swivel"), "left_arm"));
        window.findChild<QDockWidget*>("scopeDock")->raise();
        QCoreApplication::processEvents();
        ScopeWidget* scope = window.scopes()->scope(0);
        scope->plot()->replot();
        QVERIFY2(scope->traceArea().height() >= 200, qPrintable(QString::number(scope->traceArea().height())));
    }

    // ---- the panel and the editor ------------------------------------------------------------

    void panelFollowsTheDocumentsProbes()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(example("sword-fitted.kgraph"), doc).ok);
        GraphRuntime runtime(doc, kRate);
        ScopePanel panel(doc);
        panel.setRuntime(&runtime);
        const NodeId swivel = doc.findNode("swivel"), upper = doc.findNode("upper_state");
        QVERIFY(doc.addProbe(swivel, "left_arm"));
        QCOMPARE(panel.probesOf(0), (QList<ProbeRef>{{swivel, "left_arm"}}));
        panel.findChild<QToolButton*>("newScope")->click();
        QCOMPARE(panel.scopeCount(), 2);
        QCOMPARE(panel.currentIndex(), 1);
        QString why;
        QVERIFY2(panel.showInScope(upper, "state", &why), qPrintable(why));   // probes it in the document
        QVERIFY(doc.hasProbe(upper, "state"));
        QCOMPARE(panel.probesOf(1), (QList<ProbeRef>{{upper, "state"}}));
        QVERIFY(panel.showInScope(swivel, "left_arm"));   // probed already: shown here too
        QCOMPARE(panel.probesOf(1).size(), 2);
        QCOMPARE(doc.probes().size(), 2);
        // Off one scope: still probed, still in the other scope.
        QVERIFY(panel.removeFromScope(1, {swivel, "left_arm"}));
        QVERIFY(doc.hasProbe(swivel, "left_arm"));
        QCOMPARE(panel.probesOf(0).size(), 1);
        // Remove Probe: out of the document and every scope; the graph keeps running.
        QVERIFY(runtime.sync());
        runtime.scheduler().runOffline(10, kRate, [&](std::int64_t) { runtime.drainProbes(); });
        panel.setCurrentIndex(0);
        QWidget* page0 = panel.findChild<QTabWidget*>("scopeTabs")->widget(0);
        QCOMPARE(page0->findChild<QListWidget*>("scopeProbes")->currentRow(), 0);
        page0->findChild<QPushButton*>("removeProbe")->click();
        QVERIFY(!doc.hasProbe(swivel, "left_arm"));
        QVERIFY(panel.probesOf(0).isEmpty());
        QVERIFY(runtime.sync());
        QCOMPARE(runtime.history(upper, "state")->size(), std::size_t(10));
        QCOMPARE(runtime.scheduler().runOffline(10, kRate, [&](std::int64_t) { runtime.drainProbes(); }), 10);
        QCOMPARE(runtime.history(upper, "state")->size(), std::size_t(20));   // the other probe goes on
        // Undo brings the probe back, into the current scope.
        doc.undoStack()->undo();
        QCOMPARE(panel.probesOf(0), (QList<ProbeRef>{{swivel, "left_arm"}}));
        // Renaming a node relabels its traces.
        QVERIFY(doc.renameNode(swivel, "arms"));
        QCOMPARE(panel.scope(0)->model().traces()[0].name, QString("arms.left_arm"));
        // A port that is no output: refused, with the reason.
        QVERIFY(!panel.showInScope(swivel, "nope", &why));
        QVERIFY(why.contains("nope"));
    }

    // What is saved is what the scopes show: "Remove from Scope" in the last scope
    // that shows a probe removes it from the document (one undo step), so a reopened
    // file does not bring it back; while another scope shows it, it stays.
    void removedFromTheLastScopeStaysRemovedInTheFile()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(example("sword-fitted.kgraph"), doc).ok);
        ScopePanel panel(doc);
        const NodeId swivel = doc.findNode("swivel"), upper = doc.findNode("upper_state"),
                     lower = doc.findNode("lower_state");
        QVERIFY(doc.addProbe(swivel, "left_arm"));   // scope 0
        QVERIFY(doc.addProbe(lower, "state"));       // scope 0
        QVERIFY(doc.addProbe(upper, "state"));       // scope 0
        panel.newScope();
        QVERIFY(panel.showInScope(upper, "state"));   // and scope 1
        // Shown elsewhere: hidden here only.
        QVERIFY(panel.removeFromScope(0, {upper, "state"}));
        QVERIFY(doc.hasProbe(upper, "state"));
        QCOMPARE(panel.probesOf(1), (QList<ProbeRef>{{upper, "state"}}));
        // The last scope to show it: gone from the document, one undo step.
        const int steps = doc.undoStack()->count();
        QVERIFY(panel.removeFromScope(1, {upper, "state"}));
        QVERIFY(!doc.hasProbe(upper, "state"));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        // The button does the same (the selected row: swivel.left_arm, the first).
        panel.setCurrentIndex(0);
        QWidget* page0 = panel.findChild<QTabWidget*>("scopeTabs")->widget(0);
        page0->findChild<QListWidget*>("scopeProbes")->setCurrentRow(0);
        page0->findChild<QPushButton*>("removeFromScope")->click();
        QVERIFY(!doc.hasProbe(swivel, "left_arm"));
        QCOMPARE(panel.probesOf(0), (QList<ProbeRef>{{lower, "state"}}));
        // Saved and reopened: only the probe still shown.
        const QString file = tmp_.filePath("removed-probes.kgraph");
        QString why;
        QVERIFY2(saveGraph(file, doc, &why), qPrintable(why));
        GraphDocument reopened(registry_);
        QVERIFY(loadGraph(file, reopened).ok);
        QCOMPARE(reopened.probes(), (QList<ProbeRef>{{lower, "state"}}));
        ScopePanel again(reopened);
        QCOMPARE(again.probesOf(0), (QList<ProbeRef>{{lower, "state"}}));
        // Undo shows the probe again (in the current scope) and probes it again.
        doc.undoStack()->undo();
        QVERIFY(doc.hasProbe(swivel, "left_arm"));
        QVERIFY(panel.probesOf(0).contains(ProbeRef{swivel, "left_arm"}));
    }

    void replacingANodeKeepsItsProbesInTheirScopes()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(example("sword-fitted.kgraph"), doc).ok);
        ScopePanel panel(doc);
        const NodeId swivel = doc.findNode("swivel");
        QVERIFY(doc.addProbe(swivel, "left_arm"));   // into scope 0
        panel.newScope();
        QVERIFY(panel.showInScope(swivel, "right_leg"));   // into scope 1, the current one
        panel.newScope();                                  // scope 2 is current now
        QString why;
        QVERIFY2(doc.replaceNode(swivel, QStringLiteral("body.pole_swivel"), &why), qPrintable(why));
        QCOMPARE(panel.probesOf(0), (QList<ProbeRef>{{swivel, "left_arm"}}));
        QCOMPARE(panel.probesOf(1), (QList<ProbeRef>{{swivel, "right_leg"}}));
        QVERIFY(panel.probesOf(2).isEmpty());
        // And back (undo): still where they were.
        doc.undoStack()->undo();
        QCOMPARE(panel.probesOf(1), (QList<ProbeRef>{{swivel, "right_leg"}}));
        QVERIFY(panel.probesOf(2).isEmpty());
    }

    void editorMarksProbedWiresAndShowsThemInScope()
    {
        QTemporaryDir dir;
        EditorOptions o;
        o.settingsFile = dir.filePath("settings.ini");
        o.recoveryDir = dir.filePath("recovery");
        o.rateOverride = kRate;
        o.autosaveMs = 600000;
        o.showError = [](const QString&, const QString& m) { QFAIL(qPrintable(m)); };
        MainWindow window(registry_, o);
        QVERIFY(window.openFile(example("sword-fitted.kgraph")));
        GraphDocument& doc = window.document();
        QVERIFY(window.findChild<QDockWidget*>("scopeDock"));
        QVERIFY(window.scopes());
        QCOMPARE(window.scopes()->runtime(), window.runtime());
        const NodeId upper = doc.findNode("upper_state");
        Link wire;
        for (const Link& l : doc.links())
            if (l.fromNode == upper && l.fromPort == "state")
                wire = l;
        QVERIFY(wire.fromNode == upper);
        WireItem* item = window.scene()->wireItem(wire);
        QVERIFY(item && !item->isProbed());
        emit window.view()->showInScopeRequested(upper, "state");
        QVERIFY(doc.hasProbe(upper, "state"));
        QVERIFY(item->isProbed());
        QCOMPARE(window.scopes()->probesOf(0), (QList<ProbeRef>{{upper, "state"}}));
        doc.undoStack()->undo();
        QVERIFY(!item->isProbed());
        QVERIFY(window.scopes()->probesOf(0).isEmpty());
        // A rate change: the same runtime at the new rate, which the scopes read.
        GraphRuntime* runtime = window.runtime();
        window.setRate(120.0);
        QCOMPARE(window.runtime(), runtime);
        QCOMPARE(window.scopes()->runtime(), window.runtime());
        QCOMPARE(window.scopes()->scope(0)->frameRate(), 120.0);
    }
};

QTEST_MAIN(TestUiScopes)
#include "tst_ui_scopes.moc"
