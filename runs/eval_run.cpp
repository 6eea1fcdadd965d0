#include "eval_run.h"

#include "graph/file_paths.h"

#include "run_error.h"
#include "graph_edit.h"

#include "offline_run.h"

#include "body/body_file.h"
#include "take/take.h"
#include "graph/graph_file.h"
#include "graph/probe.h"
#include "graph/resource_cache.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <map>
#include <optional>
#include <type_traits>

namespace kg::runs {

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
            throw RunError{QStringLiteral("%1: several body.two_bone_ik nodes for %2 (%3, %4)")
                               .arg(g.path(), kLimbNames[l], g.name(p.ik[size_t(l)]), g.name(id))};
        p.ik[size_t(l)] = id;
    }
    for (int l = 0; l < body::kLimbCount; ++l)
        if (p.ik[size_t(l)] == kInvalidNode)
            throw RunError{QStringLiteral("%1: the graph has no body.two_bone_ik node for %2").arg(g.path(), kLimbNames[l])};
    return p;
}

// The output that drives `port` of `node`; throws when nothing does.
Link requireDriver(GraphEditor& g, NodeId node, const QString& port)
{
    const std::optional<Link> l = g.driver(node, port);
    if (!l)
        throw RunError{QStringLiteral("%1: %2.%3 is not connected").arg(g.path(), g.name(node), port)};
    return *l;
}

class Rewirer {
public:
    // truth: the source.take whose joint trackers sit on the true joints (the
    // graph's own take, or eval's second one when the graph's plays shoe sensors).
    Rewirer(GraphEditor& g, const Pipeline& p, NodeId truth) : g_(g), p_(p), truth_(truth) {}

    // A tracker.split of the truth take's `tracker` output (made once per tracker).
    NodeId split(const QString& tracker)
    {
        auto it = splits_.find(tracker);
        if (it != splits_.end())
            return it->second;
        const NodeId id = g_.add("tracker.split", "eval_" + tracker);
        g_.connect(truth_, tracker, id, "sample");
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

    // A body.swivel_measure of limb l's true UA about the IK's own axis: the IK's
    // segment, the take's elbow / knee, the true wrist / ankle and the IK's root
    // when it comes from its input.
    NodeId measure(int l, const QString& name)
    {
        const NodeId ik = p_.ik[size_t(l)];
        const Link seg = requireDriver(g_, ik, "segment");
        const NodeId m = g_.add("body.swivel_measure", name);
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
        return m;
    }

    void oracle()
    {
        for (int l = 0; l < body::kLimbCount; ++l)
            g_.connect(measure(l, QStringLiteral("eval_oracle_%1").arg(kLimbNames[l])), "ua", p_.ik[size_t(l)], "ua");
    }

    // The one node driving every IK's ua input (the graph's swivel estimator).
    // Not required: kInvalidNode when the ua inputs are not all driven by one node
    // (then the graph has no estimator to feed).
    NodeId estimator(bool required)
    {
        NodeId est = kInvalidNode;
        for (NodeId ik : p_.ik) {
            const std::optional<Link> l = g_.driver(ik, "ua");
            const bool fits = l && (est == kInvalidNode || l->fromNode == est);
            if (!fits && !required)
                return kInvalidNode;
            if (!l)
                requireDriver(g_, ik, "ua");   // throws, naming the port
            if (!fits)
                throw RunError{QStringLiteral("%1: the IKs' ua inputs come from several nodes (%2, %3): expected one "
                                              "swivel estimator").arg(g_.path(), g_.name(est), g_.name(l->fromNode))};
            est = l->fromNode;
        }
        return est;
    }

    // Gives estimator `est` what the IKs get: their targets on its effector inputs,
    // and their roots on its root inputs (root_from = input) when the IKs take
    // their roots from their inputs.
    void feedEstimator(NodeId est)
    {
        const NodeTypeInfo* t = g_.doc().typeOf(est);
        const bool hasRootFrom = std::any_of(t->params.begin(), t->params.end(),
                                             [](const ParamSpec& p) { return p.name == QLatin1String("root_from"); });
        const bool rootInput = hasRootFrom && g_.param(p_.ik[0], "root_from").toString() == QLatin1String("input");
        if (rootInput)
            g_.setParam(est, "root_from", "input");
        for (int l = 0; l < body::kLimbCount; ++l) {
            const NodeId ik = p_.ik[size_t(l)];
            const Link target = requireDriver(g_, ik, "target");
            if (t->inputIndex(kPoleEnd[l]) < 0)
                return;   // not a swivel estimator of the shared interface: nothing to feed
            g_.connect(target.fromNode, target.fromPort, est, kPoleEnd[l]);
            if (rootInput) {
                const Link root = requireDriver(g_, ik, "root");
                g_.connect(root.fromNode, root.fromPort, est, kRootTracker[l]);
            }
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
        feedEstimator(pole);
        for (int l = 0; l < body::kLimbCount; ++l)
            g_.connect(pole, kLimbNames[l], p_.ik[size_t(l)], "ua");
    }

    // Cuts every wire from a tracker port of the take that is not in `keep`.
    void restrictTrackers(const QStringList& keep)
    {
        const NodeTypeInfo* t = g_.doc().typeOf(p_.take);
        QStringList trackerPorts;
        for (const auto& out : t->outputs)
            if (out.type == typeId<TrackerSample>())
                trackerPorts << out.name;
        for (const QString& k : keep)
            if (!trackerPorts.contains(k))
                throw RunError{QStringLiteral("eval: --trackers: '%1' is not a tracker (%2)").arg(k, trackerPorts.join(", ")), RunError::Usage};
        std::vector<Link> cut;
        for (const Link& l : g_.doc().links())
            if (l.fromNode == p_.take && trackerPorts.contains(l.fromPort) && !keep.contains(l.fromPort))
                cut.push_back(l);
        for (const Link& l : cut)
            g_.disconnect(l.toNode, l.toPort);
    }

private:
    GraphEditor& g_;
    const Pipeline& p_;
    NodeId truth_;
    std::map<QString, NodeId> splits_;
};

// The take the graph plays when the capture has shoe sensors (left_shoe /
// right_shoe, capture/virtual_capture.h): theirs in the left_ankle / right_ankle
// columns, where a real capture's foot sensors are; the capture's own take stays
// the truth.
take::Take withShoeSensors(const take::Take& t)
{
    take::Take out = t;
    for (const char* side : {"left", "right"}) {
        const int shoe = t.trackerIndex(QStringLiteral("%1_shoe").arg(QLatin1String(side)));
        const int ankle = t.trackerIndex(QStringLiteral("%1_ankle").arg(QLatin1String(side)));
        if (shoe >= 0 && ankle >= 0)
            out.samples[size_t(ankle)] = t.samples[size_t(shoe)];
    }
    return out;
}

// Saves the evaluated graph at `path` (see EvalSetup::variantPath); the take and
// performer files go back to what they were (the in-memory capture) afterwards.
void writeVariant(GraphDocument& doc, GraphEditor& g, const Pipeline& p, NodeId truthTake,
                  const capture::VirtualCapture& capture, const QString& path)
{
    const QFileInfo info(path);
    const QString takeFile = info.completeBaseName() + QStringLiteral(".take.csv");
    const QString truthFile = info.completeBaseName() + QStringLiteral(".truth.take.csv");
    const QString bodyFile = info.completeBaseName() + QStringLiteral(".body.json");
    const bool shoes = truthTake != p.take;
    QString why;
    if (!take::saveTake(info.dir().filePath(takeFile), shoes ? withShoeSensors(capture.take) : capture.take, &why)
        || (shoes && !take::saveTake(info.dir().filePath(truthFile), capture.take, &why))
        || !body::saveBodyFile(info.dir().filePath(bodyFile), capture.dims, &why))
        throw RunError{QStringLiteral("--write-graph: %1").arg(why)};
    moveToDirectory(doc, info.absolutePath());   // the other files: the same, from the variant's folder
    const QVariant takeInput = g.param(p.take, "file"), bodyInput = g.param(p.performer, "file");
    const QVariant truthInput = g.param(truthTake, "file");
    g.setParam(p.take, "file", takeFile);
    if (shoes)
        g.setParam(truthTake, "file", truthFile);
    g.setParam(p.performer, "file", bodyFile);
    if (!saveGraph(path, doc, &why))
        throw RunError{QStringLiteral("--write-graph: %1").arg(why)};
    g.setParam(p.take, "file", takeInput);
    if (shoes)
        g.setParam(truthTake, "file", truthInput);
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

namespace {

// The graph rewired for one evaluation: the truth take (with shoe sensors, a second
// take source playing the joints feeds the ghost; else the graph's take), the
// estimator (swapped for setup.estimatorType when asked), the effectors, the limbs'
// measurement nodes, the baseline, the --set overrides; the variant written when asked.
struct EvalWiring {
    NodeId truthTake = kInvalidNode;
    NodeId estimator = kInvalidNode;
    std::array<NodeId, body::kLimbCount> measured{};
};

EvalWiring rewireForEval(GraphDocument& doc, GraphEditor& g, const Pipeline& p, const EvalSetup& setup,
                         const std::optional<ScopedMemoryResource>& truthInput, const capture::VirtualCapture& capture)
{
    EvalWiring w;
    // With shoe sensors, eval's measurement and the graph's truth (the ghost) read a
    // second take source playing the joints; the graph's take plays the sensors.
    NodeId& truthTake = w.truthTake;
    truthTake = p.take;
    if (truthInput) {
        truthTake = g.add("source.take", "eval_truth_take");
        g.setParam(truthTake, "file", truthInput->name());
        g.setParam(truthTake, "start", 0.0);
        g.setParam(truthTake, "loop", false);
        std::vector<Link> ghost;
        for (const Link& l : doc.links())
            if (l.fromNode == p.take && doc.typeOf(l.toNode)->typeName == QLatin1String("body.truth_pose"))
                ghost.push_back(l);
        for (const Link& l : ghost) {
            g.disconnect(l.toNode, l.toPort);
            g.connect(truthTake, l.fromPort, l.toNode, l.toPort);
        }
    }
    Rewirer rewire(g, p, truthTake);
    if (!setup.trackers.isEmpty())
        rewire.restrictTrackers(setup.trackers);

    const bool swapEstimator = !setup.estimatorType.isEmpty();
    NodeId& est = w.estimator;
    if (swapEstimator || setup.collectSwivelInputs || setup.baseline == Baseline::None)
        est = rewire.estimator(/*required=*/swapEstimator || setup.collectSwivelInputs);
    if (swapEstimator) {
        QString why;
        if (doc.typeOf(est)->typeName != setup.estimatorType && !doc.replaceNode(est, setup.estimatorType, &why))
            throw RunError{QStringLiteral("%1: %2").arg(setup.graphPath, why)};
        for (auto it = setup.estimatorParams.begin(); it != setup.estimatorParams.end(); ++it)
            g.setParam(est, it.key(), it.value());
    }
    if (setup.effectors == Effectors::Mocap) {
        rewire.mocapEffectors();
        if (est != kInvalidNode)
            rewire.feedEstimator(est);
    }
    std::array<NodeId, body::kLimbCount>& measured = w.measured;
    if (setup.collectSwivelInputs)
        for (int l = 0; l < body::kLimbCount; ++l)
            measured[size_t(l)] = rewire.measure(l, QStringLiteral("eval_measure_%1").arg(kLimbNames[l]));
    switch (setup.baseline) {
    case Baseline::None: break;
    case Baseline::Constant: rewire.constant(); break;
    case Baseline::Oracle: rewire.oracle(); break;
    case Baseline::Heuristic: rewire.heuristic(); break;
    }
    g.applySets(setup.sets);
    if (!setup.variantPath.isEmpty())
        writeVariant(doc, g, p, truthTake, capture, setup.variantPath);

    return w;
}

// What the estimator read on each frame, from the taps on its inputs' drivers;
// unconnected inputs read their defaults, as the node does.
std::vector<body::SwivelInputs> swivelInputsFrom(const std::array<std::vector<Transform>, 5>& transforms,
                                                 const std::array<std::vector<Vec3>, 8>& vecs, const GraphEditor& g,
                                                 NodeId est, const capture::VirtualCapture& capture, std::int64_t frames)
{
    std::vector<body::SwivelInputs> out;
    auto at = [](const auto& series, size_t f, auto fallback) { return f < series.size() ? series[f] : fallback; };
    const bool rootInput = g.param(est, "root_from").toString() == QLatin1String("input");
    const bool footFrames = g.param(est, "foot_heading").toString() == QLatin1String("frame");
    out.resize(size_t(frames));
    for (size_t f = 0; f < size_t(frames); ++f) {
        body::SwivelInputs& in = out[f];
        in.chest = at(transforms[0], f, Transform{});
        in.waist = at(transforms[1], f, Transform{});
        in.tool = at(transforms[2], f, Transform{});
        in.foot = {at(transforms[3], f, Transform{}), at(transforms[4], f, Transform{})};
        in.footFrames = footFrames;
        in.dt = f == 0 ? 0.0 : 1.0 / capture.take.rate;
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::Limb limb = body::Limb(l);
            in.end[size_t(l)] = at(vecs[size_t(l)], f, Vec3(Vec3::Zero()));
            in.root[size_t(l)] = rootInput ? at(vecs[size_t(4 + l)], f, Vec3(Vec3::Zero()))
                                           : (body::isArm(limb) ? in.chest : in.waist).apply(capture.dims.limbRoot_ls(limb));
        }
    }
    return out;
}

} // namespace

EvalRun runEvaluation(const capture::VirtualCapture& capture, const EvalSetup& setup, const NodeRegistry& registry)
{
    if (!setup.allFrames && capture.twoHandedCount == 0)
        throw RunError{QStringLiteral("%1: no two-handed frame in the take (use --frames all or a larger "
                                      "--two-handed-threshold)")
                           .arg(capture.take.source)};
    // The capture goes to the graph in memory, as a file would (no temporary files).
    const bool shoes = capture.take.trackerIndex(QStringLiteral("left_shoe")) >= 0;
    const ScopedMemoryResource takeInput(QStringLiteral("eval-take"),
                                         std::make_shared<const take::Take>(take::canonicalTake(
                                             shoes ? withShoeSensors(capture.take) : capture.take)));
    std::optional<ScopedMemoryResource> truthInput;
    if (shoes)
        truthInput.emplace(QStringLiteral("eval-truth-take"),
                           std::make_shared<const take::Take>(take::canonicalTake(capture.take)));
    auto dims = std::make_shared<body::BodyDimensions>();
    QString why;
    if (!body::BodyDimensions::fromJson(capture.dims.toJson(), dims.get(), &why))
        throw RunError{QStringLiteral("%1: body dimensions: %2").arg(capture.take.source, why)};
    const ScopedMemoryResource bodyInput(QStringLiteral("eval-body"), std::shared_ptr<const body::BodyDimensions>(dims));
    const QString takePath = takeInput.name(), bodyPath = bodyInput.name();

    GraphDocument doc(registry);
    const GraphLoadResult load = loadGraph(setup.graphPath, doc, {/*refuseUnknownTypes=*/true});
    if (!load.ok)
        throw RunError{load.errors.first().text()};
    GraphEditor g(doc, setup.graphPath);
    const Pipeline p = findPipeline(g, setup.poseNode);
    g.setParam(p.take, "file", takePath);
    g.setParam(p.take, "start", 0.0);
    g.setParam(p.take, "loop", false);
    g.setParam(p.performer, "file", bodyPath);

    const EvalWiring w = rewireForEval(doc, g, p, setup, truthInput, capture);
    const NodeId est = w.estimator;
    const std::array<NodeId, body::kLimbCount>& measured = w.measured;

    constexpr std::int64_t kDrainEvery = 256;
    ProbeSet probes;
    const auto poseRing = probes.add(p.pose, "pose", typeId<Pose>(), 4 * kDrainEvery);
    std::array<std::shared_ptr<ProbeRing>, body::kLimbCount> swivelRings;
    for (int l = 0; l < body::kLimbCount; ++l)
        swivelRings[size_t(l)] = probes.add(p.ik[size_t(l)], "swivel", typeId<Scalar>(), 4 * kDrainEvery);

    EvalRun run;
    const std::int64_t frames = capture.frameCount();
    // Training taps: what the estimator reads, and the measured UA.
    const char* kTransformIns[] = {"shoulder", "waist", "tool", "left_foot_frame", "right_foot_frame"};
    const char* kVecIns[] = {"left_hand", "right_hand", "left_foot", "right_foot",
                             "left_shoulder", "right_shoulder", "left_hip", "right_hip"};
    std::array<std::shared_ptr<ProbeRing>, 5> transformRings;
    std::array<std::shared_ptr<ProbeRing>, 8> vecRings;
    std::array<std::shared_ptr<ProbeRing>, body::kLimbCount> uaRings;
    std::array<std::vector<Transform>, 5> transforms;
    std::array<std::vector<Vec3>, 8> vecs;
    if (setup.collectSwivelInputs) {
        for (size_t i = 0; i < 5; ++i)
            if (const std::optional<Link> d = g.driver(est, kTransformIns[i]))
                transformRings[i] = probes.add(d->fromNode, d->fromPort, typeId<Transform>(), 4 * kDrainEvery);
        for (size_t i = 0; i < 8; ++i)
            if (const std::optional<Link> d = g.driver(est, kVecIns[i]))
                vecRings[i] = probes.add(d->fromNode, d->fromPort, typeId<Vec3>(), 4 * kDrainEvery);
        for (int l = 0; l < body::kLimbCount; ++l)
            uaRings[size_t(l)] = probes.add(measured[size_t(l)], "ua", typeId<Scalar>(), 4 * kDrainEvery);
    }
    auto drainInto = [](const std::shared_ptr<ProbeRing>& ring, auto& into) {
        using T = typename std::decay_t<decltype(into)>::value_type;
        if (ring)
            ring->drain([&](std::int64_t, double, const void* v) { into.push_back(*static_cast<const T*>(v)); });
    };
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
        for (size_t i = 0; i < 5; ++i)
            drainInto(transformRings[i], transforms[i]);
        for (size_t i = 0; i < 8; ++i)
            drainInto(vecRings[i], vecs[i]);
        for (int l = 0; l < body::kLimbCount; ++l)
            drainInto(uaRings[size_t(l)], run.measuredUa[size_t(l)]);
    };
    const OfflineRunResult result =
        runPlanOffline(compileForRun(doc, &probes, options.rate, setup.graphPath, Mismatches::Refuse), options);
    if (std::int64_t(run.poses.size()) != frames)
        throw RunError{QStringLiteral("%1: %2 of %3 poses came back from the run")
                           .arg(setup.graphPath).arg(run.poses.size()).arg(frames)};
    run.problems = result.problems;
    if (setup.collectSwivelInputs) {
        run.swivelInputs = swivelInputsFrom(transforms, vecs, g, est, capture, frames);
        for (int l = 0; l < body::kLimbCount; ++l)
            if (run.measuredUa[size_t(l)].size() != size_t(frames))
                throw RunError{QStringLiteral("%1: %2 of %3 measured swivels came back").arg(setup.graphPath)
                                   .arg(run.measuredUa[size_t(l)].size()).arg(frames)};
    }

    std::vector<bool> used = setup.allFrames ? std::vector<bool>(size_t(frames), true) : capture.twoHanded;
    run.metrics = capture::evaluatePoses(run.poses, capture.truth, run.swivelDeg, used);
    return run;
}

} // namespace kg::runs
