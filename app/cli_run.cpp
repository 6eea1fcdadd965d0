// kinegraph-cli run: load a graph, override parameters, tap probes, run offline;
// optionally write the Pose of a body.pose node as BVH (capture/pose_clip.h) and
// record the source node's tracker outputs as a take (--record-take). Both are
// written as the run goes, by sink nodes added to the graph for the run
// (body.bvh_writer, io.take_recorder: their writer threads flush every few frames),
// so a killed run leaves every frame but the last few: the take in T.csv, the BVH in
// OUT.bvh.part (renamed to OUT.bvh when the run ends).
#include "cli_commands.h"
#include "cli_common.h"
#include "runs/graph_edit.h"
#include "runs/offline_run.h"
#include "runs/tracker_validity.h"

#include "body/body_value.h"

#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/probe_csv.h"
#include "graph/live_source.h"
#include "nodes/io/output_files.h"
#include "nodes/sources/take_playback.h"

#include <QCommandLineParser>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives
namespace {

struct ProbeRequest {
    QString label;
    NodeId node;
    QString port;
    std::shared_ptr<ProbeRing> ring;
};

// --probe NODE.PORT: adds each to the document's probe list (not undoable; after the
// probes the graph saves, a port already probed kept once). Throws on a port that
// cannot be tapped.
void addProbeOptions(GraphDocument& doc, const QStringList& specs)
{
    for (const QString& s : specs) {
        const auto [nodeName, port] = splitDotted(s, "--probe NODE.PORT");
        const NodeId id = doc.findNode(nodeName);
        if (id == kInvalidNode)
            throw CliError{QStringLiteral("--probe '%1': the graph has no node named '%2'").arg(s, nodeName)};
        const NodeTypeInfo* t = doc.typeOf(id);
        if (!t)
            throw CliError{QStringLiteral("--probe '%1': %2 has unknown type '%3' (is its plugin loaded?)")
                               .arg(s, nodeName, doc.node(id)->type)};
        const int index = t->outputIndex(port);
        if (index < 0) {
            QStringList names;
            for (const PortSpec& p : t->outputs)
                    names << p.name;
            throw CliError{QStringLiteral("--probe '%1': %2 has no output '%3' (outputs: %4)")
                               .arg(s, nodeName, port, names.join(", "))};
        }
        doc.applyInsertProbe({id, port});
    }
}

// Taps exactly the document's probe list, in its order. A saved probe on a port that
// cannot be tapped (the loader warned already) is skipped with a warning.
std::vector<ProbeRequest> makeProbes(const GraphDocument& doc, ProbeSet& probes, std::size_t capacity)
{
    std::vector<ProbeRequest> out;
    for (const ProbeRef& pr : doc.probes()) {
        const NodeTypeInfo* t = doc.typeOf(pr.node);
        const QString label = doc.describePort(pr.node, pr.port);
        const int index = t ? t->outputIndex(pr.port) : -1;
        if (index < 0) {
            printErr(QStringLiteral("kinegraph-cli: warning: saved probe %1 not tapped (no such output)").arg(label));
            continue;
        }
        out.push_back({label, pr.node, pr.port, probes.add(pr.node, pr.port, t->outputs[size_t(index)].type, capacity)});
    }
    return out;
}

void printProgress(std::int64_t done, std::int64_t total)
{
    const int width = 40;
    const int filled = int(double(done) / double(std::max<std::int64_t>(total, 1)) * width);
    std::fprintf(stderr, "\r[%s%s] %lld/%lld frames", std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(width - filled), '.').c_str(), static_cast<long long>(done),
                 static_cast<long long>(total));
    std::fflush(stderr);
}

QString formatValue(TypeId type, const void* value)
{
    const TypeInfo* t = TypeTable::instance().find(type);
    std::vector<double> cols(size_t(t->columns.size()));
    t->toColumns(value, cols.data());
    QStringList parts;
    for (qsizetype i = 0; i < t->columns.size(); ++i)
        parts << (t->columns[i].isEmpty() ? QString() : t->columns[i] + '=') + QString::number(cols[size_t(i)], 'g', 6);
    return parts.join(' ');
}

// The source node for --record-take: `wanted` (--source NODE), else the graph's only
// tracker source (nodes::isTrackerSourceType). Throws naming the graph.
NodeId recordSource(const GraphEditor& g, const QString& wanted)
{
    if (!wanted.isEmpty()) {
        const NodeId id = g.doc().findNode(wanted);
        if (id == kInvalidNode)
            throw CliError{QStringLiteral("%1: --source: no node named '%2'").arg(g.path(), wanted)};
        if (!nodes::isTrackerSourceType(g.doc().node(id)->type))
            throw CliError{QStringLiteral("%1: --source: node '%2' is a %3, not a %4")
                               .arg(g.path(), wanted, g.doc().node(id)->type, nodes::trackerSourceTypesText())};
        return id;
    }
    QList<NodeId> ids;
    for (NodeId id : g.doc().nodeIds())
        if (nodes::isTrackerSourceType(g.doc().node(id)->type))
            ids << id;
    if (ids.isEmpty())
        throw CliError{QStringLiteral("%1: --record-take: the graph has no %2 node").arg(g.path(), nodes::trackerSourceTypesText())};
    if (ids.size() > 1) {
        QStringList names;
        for (NodeId id : ids)
            names << g.name(id);
        throw CliError{QStringLiteral("%1: --record-take: the graph has several sources (%2): choose one with --source NODE")
                           .arg(g.path(), names.join(", "))};
    }
    return ids.first();
}

// The last value a Scalar probe ring holds (drained), or `fallback`.
double lastScalar(ProbeRing* ring, double fallback)
{
    double v = fallback;
    if (ring)
        ring->drain([&](std::int64_t, double, const void* p) { v = *static_cast<const double*>(p); });
    return v;
}

} // namespace

namespace {

// Ring capacity covers a full drain interval with room to spare.
constexpr std::int64_t kDrainEvery = 256;

void addRunOptions(QCommandLineParser& p)
{
    p.addHelpOption();
    p.addPositionalArgument("graph", "The .kgraph file to run.");
    p.addOption({"frames", "Number of frames to run (default 600).", "N", "600"});
    p.addOption({"rate", graphRateHelp(), "HZ"});
    p.addOption({"set", "Override a parameter (repeatable).", "NODE.PARAM=VALUE"});
    p.addOption({"probe", "Tap an output port (repeatable), besides the probes the graph saves.", "NODE.PORT"});
    p.addOption({"probe-out", "Write the probed signals (the graph's saved probes and --probe) to a CSV file.", "FILE.csv"});
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
    p.addOption({"bvh-out", "Write the Pose of the graph's body.pose node as BVH (metres).", "OUT.bvh"});
    p.addOption({"pose", "The body.pose node for --bvh-out (when the graph has several).", "NODE"});
    p.addOption({"record-take", "Record the source node's tracker outputs (every tracker it gives) as a take CSV, "
                                "written as the run goes (what source.take plays back).", "T.csv"});
    p.addOption({"source", "The source node for --record-take (when the graph has several).", "NODE"});
    p.addOption({"overwrite", "Let the graph's writers (body.bvh_writer, io.take_recorder) replace existing files that "
                              "Kinegraph did not write; without it such a file is refused and left as it is."});
    p.addOption({"dump-plan", "Print the compiled plan before running."});
    p.addOption({"offline", "Run as fast as possible even when the graph streams to another program (io.vmc_out, "
                            "io.vrchat_trackers), which otherwise paces the run in real time."});
    p.addOption({"quiet", "No summary, no progress bar."});
    p.addOption({"keep-going", "Exit 0 even when a trunk or tool tracker the graph uses (shoulder, waist, tool) was never "
                               "valid in the run (the body then rested on nothing there), or a node's file does not fit "
                               "the graph (a regression set for another sport or without a state its classifier gives, "
                               "a model without a limb an IK node reads). Either is printed on stderr; the outputs are "
                               "written either way."});
}

qint64 frameCountOption(const QCommandLineParser& p)
{
    bool ok = false;
    const qint64 frames = p.value("frames").toLongLong(&ok);
    if (!ok || frames < 0)
        throw CliError{QStringLiteral("run: --frames '%1' is not a non-negative integer").arg(p.value("frames")), 2};
    return frames;
}

// The options that only make sense with another: --probe-out needs a probe, --pose
// needs --bvh-out, --source needs --record-take.
void checkOutputOptions(const QCommandLineParser& p, bool noProbe)
{
    if (p.isSet("probe-out") && noProbe)
        throw CliError{QStringLiteral("run: --probe-out needs a probe: the graph saves none; add --probe NODE.PORT"), 2};
    if (p.isSet("pose") && !p.isSet("bvh-out"))
        throw CliError{QStringLiteral("run: --pose needs --bvh-out"), 2};
    if (p.isSet("source") && !p.isSet("record-take"))
        throw CliError{QStringLiteral("run: --source needs --record-take"), 2};
}

void openProbeCsv(ProbeCsvWriter& csv, const QString& file, const std::vector<ProbeRequest>& requests)
{
    std::vector<ProbeCsvWriter::Column> cols;
    for (const ProbeRequest& r : requests)
        cols.push_back({r.label, r.ring});
    QString why;
    if (!csv.open(file, cols, &why))
        throw CliError{why};
}

// The recording sinks, added to the graph for this run (not saved): --bvh-out a
// body.bvh_writer on body.pose's pose and the body it was made with (the BVH's rest
// offsets; the defaults when body.pose's body is unconnected), --record-take an
// io.take_recorder on every tracker port the source serves (the take's trackers, the
// live source's mapped stations), both with absolute files. Their frame counters are
// tapped. `plan` is the graph compiled without them (what the source serves).
struct RecordingSinks {
    std::shared_ptr<ProbeRing> bvhFrames, takeFrames, takeDropped;
    bool added() const { return bvhFrames || takeFrames; }
};

RecordingSinks addRecordingSinks(GraphEditor& g, ProbeSet& probes, const Plan& plan, const QCommandLineParser& p,
                                 NodeId poseNode, NodeId sourceNode, const QString& path)
{
    RecordingSinks sinks;
    if (poseNode != kInvalidNode) {
        const NodeId writer = g.add("body.bvh_writer", "run_bvh_out");
        g.setParam(writer, "file", QFileInfo(p.value("bvh-out")).absoluteFilePath());
        nodes::allowOverwriting(p.value("bvh-out"));   // the user's own choice (nodes/io/output_files.h)
        g.connect(poseNode, "pose", writer, "pose");
        if (const std::optional<Link> body = g.driver(poseNode, "body"))
            g.connect(body->fromNode, body->fromPort, writer, "body");
        sinks.bvhFrames = probes.add(writer, "frames", typeId<Scalar>(), 4 * kDrainEvery);
    }
    if (sourceNode != kInvalidNode) {
        const Node* ports = nullptr;
        for (std::size_t i = 0; i < plan.opCount(); ++i)
            if (plan.opInfo(i).id == sourceNode)
                ports = &plan.node(i);
        if (!ports)
            throw CliError{QStringLiteral("%1: --record-take: the source %2 does not run (bypassed?)").arg(path, g.name(sourceNode))};
        const NodeId recorder = g.add("io.take_recorder", "run_record_take");
        g.setParam(recorder, "file", QFileInfo(p.value("record-take")).absoluteFilePath());
        nodes::allowOverwriting(p.value("record-take"));
        int served = 0;
        for (int i = 0; i < nodes::kTrackerPortCount; ++i)
            if (ports->servesOutput(i)) {
                g.connect(sourceNode, nodes::kTrackerPorts[i], recorder, nodes::kTrackerPorts[i]);
                ++served;
            }
        if (served == 0)
            throw CliError{QStringLiteral("%1: --record-take: the source %2 gives no tracker").arg(path, g.name(sourceNode))};
        sinks.takeFrames = probes.add(recorder, "frames", typeId<Scalar>(), 4 * kDrainEvery);
        sinks.takeDropped = probes.add(recorder, "dropped", typeId<Scalar>(), 4 * kDrainEvery);
    }
    return sinks;
}

// What the sinks said last (frames written, dropped).
struct SinkTally {
    double bvhFrames = 0, takeFrames = 0, takeDropped = 0;
};

// What a run prints unless --quiet.
struct RunSummary {
    const GraphDocument* doc = nullptr;
    QString path;
    qint64 frames = 0;
    double rate = 0;
    bool live = false, paced = false, writeCsv = false;
    QString trackersValid;   // runs::TrackerValidity::summary()
};

void printRunSummary(const QCommandLineParser& p, const RunSummary& r, const OfflineRunResult& run, const SinkTally& t,
                     const std::vector<ProbeRequest>& requests, const std::vector<QString>& lastValues)
{
    const GraphDocument& doc = *r.doc;
    const QString& path = r.path;
    const qint64 frames = r.frames;
    const double rate = r.rate;
    const double seconds = run.wallSeconds;
    std::printf("graph: %s\n", QFileInfo(path).fileName().toLocal8Bit().constData());
    std::printf("nodes: %d\nlinks: %d\n", int(doc.nodeIds().size()), int(doc.links().size()));
    std::printf("frames: %lld at %g Hz (%.3f s of signal)\n", static_cast<long long>(frames), rate,
                double(frames) / rate);
    std::printf("wall: %.3f s (%.0f frames/s)\n", seconds, seconds > 0 ? double(frames) / seconds : 0.0);
    if (r.live)
        std::printf("live: %s\n", run.liveStatus.toLocal8Bit().constData());
    if (r.paced)
        std::printf("paced: real time at %g Hz (a streaming output; --offline runs as fast as it can)\n", rate);
    for (const QString& stream : run.streams)
        std::printf("stream: %s\n", stream.toLocal8Bit().constData());
    if (!r.trackersValid.isEmpty())
        std::printf("trackers valid: %s\n", r.trackersValid.toLocal8Bit().constData());
    if (!run.nodes.empty()) {
        std::printf("cook time per node (sampled mean):\n");
        for (const NodeRunReport& n : run.nodes)
            std::printf("  %-20s %-24s %8u ns%s%s\n", n.name.toLocal8Bit().constData(),
                        n.type.toLocal8Bit().constData(), n.meanCookNs, n.problem.isEmpty() ? "" : "  problem: ",
                        n.problem.toLocal8Bit().constData());
    }
    if (p.isSet("bvh-out"))
        std::printf("bvh: %lld frames written to %s\n", static_cast<long long>(t.bvhFrames), qPrintable(p.value("bvh-out")));
    if (p.isSet("record-take"))
        std::printf("take: %lld frames recorded to %s (%lld dropped)\n", static_cast<long long>(t.takeFrames),
                    qPrintable(p.value("record-take")), static_cast<long long>(t.takeDropped));
    if (r.writeCsv)
        std::printf("probes: %d written to %s\n", int(requests.size()),
                    p.value("probe-out").toLocal8Bit().constData());
    else
        for (size_t i = 0; i < requests.size(); ++i)
            std::printf("probe %s (last): %s\n", requests[i].label.toLocal8Bit().constData(),
                        lastValues[i].toLocal8Bit().constData());
}

// A file that does not fit the graph (graph/graph_context.h): said before the run.
QStringList printMismatches(const Plan& plan, const QString& path)
{
    const QStringList mismatches = plan.mismatches();
    for (const QString& m : mismatches)
        std::fprintf(stderr, "run: %s: %s\n", qPrintable(path), qPrintable(m));
    return mismatches;
}

// After the run: a result that rests on nothing fails it, unless --keep-going. The
// outputs were written either way.
void refuseUnfoundedRun(const QCommandLineParser& p, const QString& path, const runs::TrackerValidity& validity,
                        const QStringList& mismatches)
{
    if (p.isSet("keep-going"))
        return;
    // A trunk or tool tracker the graph uses that was never valid: the body rested on nothing.
    if (const runs::ValidityTap* dead = validity.requiredNeverValid())
        throw CliError{QStringLiteral("run: %1: %2 was never valid (0 of %3 frames): the body did not follow it; the outputs "
                                      "were written, but this run is not a result (--keep-going accepts it)")
                           .arg(path, dead->label)
                           .arg(dead->frames)};
    if (!mismatches.isEmpty())
        throw CliError{QStringLiteral("run: %1: a node's file does not fit the graph (%2 problem%3 above): the outputs were "
                                      "written, but this run is not a result (--keep-going accepts it)")
                           .arg(path)
                           .arg(mismatches.size())
                           .arg(mismatches.size() > 1 ? "s" : "")};
}

} // namespace

int runCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription("Run a graph offline (deterministic, as fast as possible) and print a summary. A graph with a live "
                                 "source (source.tracker on a device) runs in real time on the device's clock instead.");
    addRunOptions(p);
    if (!p.parse(args))
        throw CliError{QStringLiteral("run: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (p.positionalArguments().size() != 1)
        throw CliError{QStringLiteral("run: expected one GRAPH file (try run --help)"), 2};
    const qint64 frames = frameCountOption(p);

    nodes::allowOverwritingAll(p.isSet("overwrite"));
    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    GraphDocument doc(registry);
    const QString path = p.positionalArguments().first();
    loadGraphOrThrow(path, doc);
    double rate = graphRateOption(p, doc, QStringLiteral("run"));
    GraphEditor(doc, path).applySets(p.values("set"));

    ProbeSet probes;
    // One probe list: the graph's saved probes first, then --probe.
    addProbeOptions(doc, p.values("probe"));
    std::vector<ProbeRequest> requests = makeProbes(doc, probes, 4 * kDrainEvery);
    runs::TrackerValidity validity(doc, probes, 4 * kDrainEvery);
    checkOutputOptions(p, requests.empty());
    const bool writeBvh = p.isSet("bvh-out");
    const bool recordTake = p.isSet("record-take");
    GraphEditor g(doc, path);
    const NodeId poseNode = writeBvh ? g.single("body.pose", p.value("pose"), "--pose NODE") : kInvalidNode;
    const NodeId sourceNode = recordTake ? recordSource(g, p.value("source")) : kInvalidNode;

    std::unique_ptr<Plan> plan = compileForRun(doc, &probes, rate, path, runs::Mismatches::Keep);
    const QStringList mismatches = printMismatches(*plan, path);
    // A live source: real time on the device's clock, at its rate (compiled again at
    // that rate while the first plan holds the device, so it is not reopened).
    LiveSource* live = findLiveSource(*plan);
    bool compileAgain = false;
    if (live && live->liveRate() != rate) {
        rate = live->liveRate();
        compileAgain = true;
    }
    const RecordingSinks sinks = addRecordingSinks(g, probes, *plan, p, poseNode, sourceNode, path);
    compileAgain = compileAgain || sinks.added();
    if (compileAgain) {
        std::unique_ptr<Plan> again = compileForRun(doc, &probes, rate, path, runs::Mismatches::Keep);
        plan = std::move(again);
        live = findLiveSource(*plan);
    }
    if (p.isSet("dump-plan"))
        std::fputs(plan->dump().toLocal8Bit().constData(), stdout);

    ProbeCsvWriter csv;
    const bool writeCsv = p.isSet("probe-out");
    if (writeCsv)
        openProbeCsv(csv, p.value("probe-out"), requests);

    const bool quiet = p.isSet("quiet");
    const bool progress = !quiet && stderrIsTerminal() && frames >= 10000;
    std::vector<QString> lastValues(requests.size());
    OfflineRunOptions options;
    options.frames = frames;
    options.rate = rate;
    options.drainEvery = kDrainEvery;
    options.label = path;
    SinkTally tally;
    options.drain = [&] {
        validity.drain();
        tally.bvhFrames = lastScalar(sinks.bvhFrames.get(), tally.bvhFrames);
        tally.takeFrames = lastScalar(sinks.takeFrames.get(), tally.takeFrames);
        tally.takeDropped = lastScalar(sinks.takeDropped.get(), tally.takeDropped);
        if (writeCsv) {
            csv.drain();
            return;
        }
        for (size_t i = 0; i < requests.size(); ++i)
            requests[i].ring->drain([&](std::int64_t, double, const void* v) {
                lastValues[i] = formatValue(requests[i].ring->type(), v);
            });
    };
    if (progress)
        options.progress = [](std::int64_t done, std::int64_t total) {
            printProgress(done, total);
            if (done == total)
                std::fputc('\n', stderr);
        };
    // A streaming output (io.vmc_out, io.vrchat_trackers) with no live source: paced in
    // real time at the rate, unless --offline.
    const bool paced = !live && !p.isSet("offline") && findLiveOutput(*plan);
    const OfflineRunResult run = live    ? runPlanLive(std::move(plan), *live, options)
                                 : paced ? runPlanPaced(std::move(plan), options)
                                         : runPlanOffline(std::move(plan), options);
    if (writeCsv) {
        QString why;
        if (!csv.close(&why))
            throw CliError{why};
    }

    validity.drain();
    if (!quiet)
        printRunSummary(p, {&doc, path, frames, rate, live != nullptr, paced, writeCsv, validity.summary()}, run, tally,
                        requests, lastValues);
    refuseUnfoundedRun(p, path, validity, mismatches);
    return 0;
}

} // namespace kg::cli
