#include "eval_run.h"

#include "cli_common.h"
#include "graph_edit.h"

#include "offline_run.h"

#include "body/body_file.h"
#include "take/take.h"
#include "graph/graph_file.h"
#include "graph/probe.h"
#include "graph/resource_cache.h"

#include <QDir>
#include <QFileInfo>

#include <map>

namespace kg::cli {

namespace {

const char* kLimbNames[] = {"left_arm", "right_arm", "left_leg", "right_leg"};
// Per limb: the take's trackers on its root, mid joint and effector.
const char* kRootTracker[] = {"left_shoulder", "right_shoulder", "left_hip", "right_hip"};
const char* kMidTracker[] = {"left_elbow", "right_elbow", "left_knee", "right_knee"};
const char* kEndTracker[] = {"left_wrist", "right_wrist", "left_ankle", "right_ankle"};
// body.pole_swivel's input per limb: effector, root.
const char* kPoleEnd[] = {"left_hand", "right_hand", "left_foot", "right_foot"};

struct Pipeline {
    NodeId take = kInvalidNode, performer = kInvalidNode, pose = kInvalidNode;
    std::array<NodeId, body::kLimbCount> ik{};
};

Pipeline findPipeline(GraphEditor& g, const QString& poseNode)
{
    Pipeline p;
    p.take = g.single("source.take");
    p.performer = g.single("body.performer");
    p.pose = g.single("body.pose", poseNode, "--pose NODE");
    p.ik.fill(kInvalidNode);
    for (NodeId id : g.nodesOfType("body.two_bone_ik")) {
        const int l = int(QStringList{kLimbNames[0], kLimbNames[1], kLimbNames[2], kLimbNames[3]}.indexOf(
            g.param(id, "limb").toString()));
        if (l < 0)
            continue;
        if (p.ik[size_t(l)] != kInvalidNode)
            throw CliError{QStringLiteral("%1: several body.two_bone_ik nodes for %2 (%3, %4)")
                               .arg(g.path(), kLimbNames[l], g.name(p.ik[size_t(l)]), g.name(id))};
        p.ik[size_t(l)] = id;
    }
    for (int l = 0; l < body::kLimbCount; ++l)
        if (p.ik[size_t(l)] == kInvalidNode)
            throw CliError{QStringLiteral("%1: the graph has no body.two_bone_ik node for %2").arg(g.path(), kLimbNames[l])};
    return p;
}

// The output that drives `port` of `node`; throws when nothing does.
Link requireDriver(GraphEditor& g, NodeId node, const QString& port)
{
    const std::optional<Link> l = g.driver(node, port);
    if (!l)
        throw CliError{QStringLiteral("%1: %2.%3 is not connected").arg(g.path(), g.name(node), port)};
    return *l;
}

class Rewirer {
public:
    Rewirer(GraphEditor& g, const Pipeline& p) : g_(g), p_(p) {}

    // A tracker.split of the take's `tracker` output (made once per tracker).
    NodeId split(const QString& tracker)
    {
        auto it = splits_.find(tracker);
        if (it != splits_.end())
            return it->second;
        const NodeId id = g_.add("tracker.split", "eval_" + tracker);
        g_.connect(p_.take, tracker, id, "sample");
        splits_[tracker] = id;
        return id;
    }

    void mocapEffectors()
    {
        for (int l = 0; l < body::kLimbCount; ++l) {
            const NodeId ik = p_.ik[size_t(l)];
            g_.connect(split(kEndTracker[l]), "position", ik, "target");
            g_.connect(split(kRootTracker[l]), "position", ik, "root");
            g_.setParam(ik, "root_from", "input");
        }
    }

    void constant()
    {
        for (NodeId ik : p_.ik) {
            g_.disconnect(ik, "ua");
            g_.setParam(ik, "ua", 0.0);
        }
    }

    void oracle()
    {
        for (int l = 0; l < body::kLimbCount; ++l) {
            const NodeId ik = p_.ik[size_t(l)];
            const Link seg = requireDriver(g_, ik, "segment");
            const NodeId m = g_.add("body.swivel_measure", QStringLiteral("eval_oracle_%1").arg(kLimbNames[l]));
            g_.setParam(m, "limb", kLimbNames[l]);
            g_.connect(seg.fromNode, seg.fromPort, m, "segment");
            g_.connect(split(kMidTracker[l]), "position", m, "mid");
            g_.connect(split(kEndTracker[l]), "position", m, "end");
            g_.connect(p_.performer, "body", m, "body");
            if (g_.param(ik, "root_from").toString() == QLatin1String("input")) {
                const Link root = requireDriver(g_, ik, "root");
                g_.setParam(m, "root_from", "input");
                g_.connect(root.fromNode, root.fromPort, m, "root");
            }
            g_.connect(m, "ua", ik, "ua");
        }
    }

    void heuristic()
    {
        const NodeId pole = g_.add("body.pole_swivel", "eval_pole");
        const Link chest = requireDriver(g_, p_.ik[0], "segment");
        const Link waist = requireDriver(g_, p_.ik[2], "segment");
        g_.connect(chest.fromNode, chest.fromPort, pole, "shoulder");
        g_.connect(waist.fromNode, waist.fromPort, pole, "waist");
        g_.connect(p_.performer, "body", pole, "body");
        const bool rootInput = g_.param(p_.ik[0], "root_from").toString() == QLatin1String("input");
        if (rootInput)
            g_.setParam(pole, "root_from", "input");
        for (int l = 0; l < body::kLimbCount; ++l) {
            const NodeId ik = p_.ik[size_t(l)];
            const Link target = requireDriver(g_, ik, "target");
            g_.connect(target.fromNode, target.fromPort, pole, kPoleEnd[l]);
            if (rootInput) {
                const Link root = requireDriver(g_, ik, "root");
                g_.connect(root.fromNode, root.fromPort, pole, kRootTracker[l]);
            }
            g_.connect(pole, kLimbNames[l], ik, "ua");
        }
    }

private:
    GraphEditor& g_;
    const Pipeline& p_;
    std::map<QString, NodeId> splits_;
};

// Saves the evaluated graph at `path` (see EvalSetup::variantPath); the take and
// performer files go back to what they were (the in-memory capture) afterwards.
void writeVariant(GraphDocument& doc, GraphEditor& g, const Pipeline& p, const capture::VirtualCapture& capture,
                  const QString& path)
{
    const QFileInfo info(path);
    const QString takeFile = info.completeBaseName() + QStringLiteral(".take.csv");
    const QString bodyFile = info.completeBaseName() + QStringLiteral(".body.json");
    QString why;
    if (!take::saveTake(info.dir().filePath(takeFile), capture.take, &why)
        || !body::saveBodyFile(info.dir().filePath(bodyFile), capture.dims, &why))
        throw CliError{QStringLiteral("--write-graph: %1").arg(why)};
    for (NodeId id : doc.nodeIds()) {
        const NodeTypeInfo* t = doc.typeOf(id);
        if (!t || id == p.take || id == p.performer)
            continue;
        for (const ParamSpec& spec : t->params) {
            const QString v = doc.paramValue(id, spec.name).toString();
            if (spec.isFilePath && resolveFilePath(v, doc.baseDirectory()) != v)
                g.setParam(id, spec.name, resolveFilePath(v, doc.baseDirectory()));
        }
    }
    const QVariant takeInput = g.param(p.take, "file"), bodyInput = g.param(p.performer, "file");
    g.setParam(p.take, "file", takeFile);
    g.setParam(p.performer, "file", bodyFile);
    if (!saveGraph(path, doc, &why))
        throw CliError{QStringLiteral("--write-graph: %1").arg(why)};
    g.setParam(p.take, "file", takeInput);
    g.setParam(p.performer, "file", bodyInput);
}

} // namespace

const char* baselineName(Baseline b)
{
    switch (b) {
    case Baseline::None: return "none";
    case Baseline::Constant: return "constant";
    case Baseline::Heuristic: return "heuristic";
    case Baseline::Oracle: return "oracle";
    }
    return "none";
}

const char* effectorsName(Effectors e) { return e == Effectors::Mocap ? "mocap" : "pipeline"; }

EvalRun runEvaluation(const capture::VirtualCapture& capture, const EvalSetup& setup, const NodeRegistry& registry)
{
    if (!setup.allFrames && capture.twoHandedCount == 0)
        throw CliError{QStringLiteral("%1: no two-handed frame in the take (use --frames all or a larger "
                                      "--two-handed-threshold)")
                           .arg(capture.take.source)};
    // The capture goes to the graph in memory, as a file would (no temporary files).
    const ScopedMemoryResource takeInput(QStringLiteral("eval-take"),
                                         std::make_shared<const take::Take>(take::canonicalTake(capture.take)));
    auto dims = std::make_shared<body::BodyDimensions>();
    QString why;
    if (!body::BodyDimensions::fromJson(capture.dims.toJson(), dims.get(), &why))
        throw CliError{QStringLiteral("%1: body dimensions: %2").arg(capture.take.source, why)};
    const ScopedMemoryResource bodyInput(QStringLiteral("eval-body"), std::shared_ptr<const body::BodyDimensions>(dims));
    const QString takePath = takeInput.name(), bodyPath = bodyInput.name();

    GraphDocument doc(registry);
    const GraphLoadResult load = loadGraph(setup.graphPath, doc);
    if (!load.ok)
        throw CliError{load.errors.first().text()};
    GraphEditor g(doc, setup.graphPath);
    const Pipeline p = findPipeline(g, setup.poseNode);
    g.setParam(p.take, "file", takePath);
    g.setParam(p.take, "start", 0.0);
    g.setParam(p.take, "loop", false);
    g.setParam(p.performer, "file", bodyPath);

    Rewirer rewire(g, p);
    if (setup.effectors == Effectors::Mocap)
        rewire.mocapEffectors();
    switch (setup.baseline) {
    case Baseline::None: break;
    case Baseline::Constant: rewire.constant(); break;
    case Baseline::Oracle: rewire.oracle(); break;
    case Baseline::Heuristic: rewire.heuristic(); break;
    }
    g.applySets(setup.sets);
    if (!setup.variantPath.isEmpty())
        writeVariant(doc, g, p, capture, setup.variantPath);

    constexpr std::int64_t kDrainEvery = 256;
    ProbeSet probes;
    const auto poseRing = probes.add(p.pose, "pose", typeId<Pose>(), 4 * kDrainEvery);
    std::array<std::shared_ptr<ProbeRing>, body::kLimbCount> swivelRings;
    for (int l = 0; l < body::kLimbCount; ++l)
        swivelRings[size_t(l)] = probes.add(p.ik[size_t(l)], "swivel", typeId<Scalar>(), 4 * kDrainEvery);

    EvalRun run;
    const std::int64_t frames = capture.frameCount();
    run.poses.reserve(size_t(frames));
    OfflineRunOptions options;
    options.rate = capture.take.rate;
    options.frames = frames;
    options.drainEvery = kDrainEvery;
    options.label = setup.graphPath;
    options.drain = [&] {
        poseRing->drain([&](std::int64_t, double, const void* v) { run.poses.push_back(*static_cast<const Pose*>(v)); });
        for (int l = 0; l < body::kLimbCount; ++l)
            swivelRings[size_t(l)]->drain([&](std::int64_t, double, const void* v) {
                run.swivelDeg[size_t(l)].push_back(*static_cast<const double*>(v));
            });
    };
    const OfflineRunResult result =
        runPlanOffline(compileForRun(doc, &probes, options.rate, setup.graphPath), options);
    if (std::int64_t(run.poses.size()) != frames)
        throw CliError{QStringLiteral("%1: %2 of %3 poses came back from the run")
                           .arg(setup.graphPath).arg(run.poses.size()).arg(frames)};
    run.problems = result.problems;

    std::vector<bool> used = setup.allFrames ? std::vector<bool>(size_t(frames), true) : capture.twoHanded;
    run.metrics = capture::evaluatePoses(run.poses, capture.truth, run.swivelDeg, used);
    return run;
}

} // namespace kg::cli
