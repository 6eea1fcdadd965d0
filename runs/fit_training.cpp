// The training run of kinegraph-cli fit's sport mode (fit_training.h).
#include "fit_training.h"

#include "graph/node_registry.h"
#include "nodes/builtin_library.h"

#include "run_error.h"

#include "offline_run.h"

#include "graph/graph_document.h"
#include "take/take.h"
#include "tracker_validity.h"

#include <QFileInfo>

#include <cmath>
#include <type_traits>

namespace kg::runs {

namespace {

NodeId add(GraphDocument& doc, const QString& type, const QString& name, const QVariantMap& params = {})
{
    QString why;
    const NodeId id = doc.addNode(type, name, &why);
    if (id == kInvalidNode)
        throw RunError{QStringLiteral("fit: internal graph: %1").arg(why)};
    for (auto it = params.begin(); it != params.end(); ++it)
        if (!doc.setParam(id, it.key(), it.value(), &why))
            throw RunError{QStringLiteral("fit: %1").arg(why)};
    return id;
}

void wire(GraphDocument& doc, NodeId a, const char* ap, NodeId b, const char* bp)
{
    const LinkCheck c = doc.connectPorts({a, ap, b, bp});
    if (!c.ok())
        throw RunError{QStringLiteral("fit: internal graph: %1").arg(c.message)};
}

} // namespace

TrainingTake trainingTakeFromCapture(const capture::VirtualCapture& c, const QString& label)
{
    TrainingTake t;
    t.label = label;
    t.rate = c.take.rate;
    auto dims = std::make_shared<body::BodyDimensions>();
    QString why;
    if (!body::BodyDimensions::fromJson(c.dims.toJson(), dims.get(), &why))
        throw RunError{QStringLiteral("fit: %1: body dimensions: %2").arg(label, why)};
    t.takeInput = std::make_shared<const ScopedMemoryResource>(
        QStringLiteral("fit-take"), std::make_shared<const take::Take>(take::canonicalTake(c.take)));
    t.bodyInput = std::make_shared<const ScopedMemoryResource>(QStringLiteral("fit-body"),
                                                               std::shared_ptr<const body::BodyDimensions>(dims));
    t.takePath = t.takeInput->name();
    t.bodyPath = t.bodyInput->name();
    return t;
}

namespace {

// The training pipeline: the take's trunk and tool trackers through body.segment,
// the state machines (golf: the swing phase), the grip and the foot lock as the
// effectors, and a body.swivel_measure per limb on the take's elbow / knee tracker.
struct TrainingGraph {
    NodeId take = kInvalidNode;
    NodeId seg[3] = {kInvalidNode, kInvalidNode, kInvalidNode};
    NodeId upper = kInvalidNode, lower = kInvalidNode;
    NodeId measure[4] = {kInvalidNode, kInvalidNode, kInvalidNode, kInvalidNode};
};

const char* const kTrainingLimbs[] = {"left_arm", "right_arm", "left_leg", "right_leg"};

TrainingGraph buildTrainingGraph(GraphDocument& doc, const TrainingTake& t, bool golf)
{
    TrainingGraph tg;
    auto absolute = [](const QString& path) { return isMemoryResource(path) ? path : QFileInfo(path).absoluteFilePath(); };
    const NodeId take = tg.take = add(doc, "source.take", "take", {{"file", absolute(t.takePath)}});
    QVariantMap bodyParams;
    if (!t.bodyPath.isEmpty())
        bodyParams["file"] = absolute(t.bodyPath);
    const NodeId perf = add(doc, "body.performer", "performer", bodyParams);
    NodeId* seg = tg.seg;
    const char* segNames[] = {"shoulder", "waist", "tool"};
    for (int i = 0; i < 3; ++i) {
        seg[i] = add(doc, "body.segment", segNames[i], {{"segment", segNames[i]}});
        wire(doc, take, segNames[i], seg[i], "tracker");
        wire(doc, perf, "body", seg[i], "body");
    }
    NodeId& upper = tg.upper;
    NodeId& lower = tg.lower;
    if (golf) {
        upper = lower = add(doc, "body.swing_phase", "phase");
        wire(doc, seg[2], "segment", upper, "tool");
        wire(doc, perf, "body", upper, "body");
    } else {
        upper = add(doc, "body.yaw_state", "upper_state");
        lower = add(doc, "body.yaw_state", "lower_state");
        wire(doc, seg[0], "segment", upper, "segment");
        wire(doc, seg[1], "segment", lower, "segment");
    }
    const NodeId grip = add(doc, "body.tool_grip", "grip");
    wire(doc, seg[2], "segment", grip, "tool");
    wire(doc, perf, "body", grip, "body");
    const NodeId feet = add(doc, "body.foot_lock", "feet");
    wire(doc, seg[1], "segment", feet, "waist");
    wire(doc, perf, "body", feet, "body");
    const char* const* limbs = kTrainingLimbs;
    const char* mids[] = {"left_elbow", "right_elbow", "left_knee", "right_knee"};
    NodeId* measure = tg.measure;
    for (int l = 0; l < 4; ++l) {
        measure[l] = add(doc, "body.swivel_measure", QStringLiteral("ua_%1").arg(limbs[l]), {{"limb", limbs[l]}});
        const NodeId mid = add(doc, "tracker.split", QStringLiteral("mid_%1").arg(limbs[l]));
        wire(doc, take, mids[l], mid, "sample");
        wire(doc, l < 2 ? seg[0] : seg[1], "segment", measure[l], "segment");
        wire(doc, mid, "position", measure[l], "mid");
        // The effector is the grip point / planted foot, as the pipeline's IK targets
        // are: the fitted UA is the one the pipeline must reproduce.
        if (l == 0)
            wire(doc, grip, "left_hand", measure[l], "end");
        else if (l == 1)
            wire(doc, grip, "right_hand", measure[l], "end");
        else
            wire(doc, feet, l == 2 ? "left_foot" : "right_foot", measure[l], "end");
        wire(doc, perf, "body", measure[l], "body");
    }

    return tg;
}

} // namespace

TrainingFrames runTraining(const TrainingTake& t, const QString& sport,
                           const std::function<void(std::int64_t, std::int64_t)>& progress)
{
    const bool golf = sport == "golf";
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);   // the training graph uses built-in types only
    GraphDocument doc(registry);
    const TrainingGraph tg = buildTrainingGraph(doc, t, golf);
    const NodeId take = tg.take, upper = tg.upper, lower = tg.lower;
    const NodeId* seg = tg.seg;
    const NodeId* measure = tg.measure;
    const char* const* limbs = kTrainingLimbs;
    // Probes on everything the fit needs, drained into vectors as the run goes (so
    // the rings stay small whatever the take's length).
    constexpr std::int64_t kDrainEvery = 256;
    ProbeSet probes;
    struct Collected {
        std::vector<Transform> segs[3];
        std::vector<double> ua[4], valid[4], upperTravel, lowerTravel;
        std::vector<QString> upperState, lowerState;
    } c;
    std::vector<std::function<void()>> drains;
    auto tap = [&](NodeId n, const char* port, TypeId type) { return probes.add(n, port, type, 4 * kDrainEvery); };
    auto collect = [&](NodeId n, const char* port, auto& into) {
        using T = typename std::decay_t<decltype(into)>::value_type;
        if constexpr (std::is_same_v<T, QString>) {
            auto ring = tap(n, port, typeId<State>());
            drains.push_back([ring, &into] {
                ring->drain([&](std::int64_t, double, const void* x) {
                    into.push_back(QString::fromUtf8(static_cast<const State*>(x)->label.data()));
                });
            });
        } else {
            auto ring = tap(n, port, typeId<T>());
            drains.push_back([ring, &into] {
                ring->drain([&](std::int64_t, double, const void* x) { into.push_back(*static_cast<const T*>(x)); });
            });
        }
    };
    for (int i = 0; i < 3; ++i)
        collect(seg[i], "segment", c.segs[i]);
    for (int l = 0; l < 4; ++l) {
        collect(measure[l], "ua", c.ua[l]);
        collect(doc.findNode(QStringLiteral("mid_%1").arg(limbs[l])), "valid", c.valid[l]);
    }
    collect(upper, "state", c.upperState);
    collect(upper, "travel", c.upperTravel);
    collect(lower, "state", c.lowerState);
    collect(lower, "travel", c.lowerTravel);

    TrackerValidity validity(doc, probes, 4 * kDrainEvery);
    drains.push_back([&validity] { validity.drain(); });

    std::unique_ptr<Plan> plan = compileForRun(doc, &probes, 120.0, QStringLiteral("fit"), Mismatches::Refuse);
    const double duration = plan->node(std::size_t(plan->opIndexOf(take))).sourceDuration();
    OfflineRunOptions run;
    run.rate = t.rate;
    run.frames = static_cast<std::int64_t>(std::floor(duration * run.rate + 1e-6));
    run.drainEvery = kDrainEvery;
    run.drain = [&] {
        for (const auto& d : drains)
            d();
    };
    if (progress) {
        progress(0, run.frames);
        run.progress = progress;
    }
    runPlanOffline(std::move(plan), run);

    const std::vector<Transform>* segs = c.segs;
    const std::vector<double>* ua = c.ua;
    const std::vector<double>* valid = c.valid;
    const std::vector<QString>&us = c.upperState, &ls = c.lowerState;
    const std::vector<double>&ut = c.upperTravel, &lt = c.lowerTravel;
    if (segs[0].empty())
        throw RunError{QStringLiteral("fit: %1: no frames").arg(t.label)};
    // The trunk and tool trackers carry every regression input: one never valid would
    // give a set fitted from nothing (issue 24).
    if (const ValidityTap* dead = validity.requiredNeverValid())
        throw RunError{QStringLiteral("fit: %1: the %2 tracker was never valid (0 of %3 frames): nothing to fit from")
                           .arg(t.label, dead->label.section(QLatin1Char('.'), -1))
                           .arg(dead->frames)};

    const std::array<Transform, 3> calibration{segs[0][0], segs[1][0], segs[2][0]};
    TrainingFrames out;
    std::vector<body::FitFrame>& fitFrames = out.frames;
    fitFrames.resize(segs[0].size());
    auto travel = [](double v) { return v > 1.5 ? body::Travel::TowardFront : v > 0.5 ? body::Travel::TowardSide : body::Travel::Any; };
    int& usable = out.usable;
    for (std::size_t f = 0; f < fitFrames.size(); ++f) {
        body::FitFrame& ff = fitFrames[f];
        ff.x = body::channelsOf({segs[0][f], segs[1][f], segs[2][f]}, &calibration);
        ff.state = {us[f], ls[f]};
        ff.travel = {travel(ut[f]), travel(lt[f])};
        const bool keep = t.usable.empty() || (f < t.usable.size() && t.usable[f]);
        for (int l = 0; l < 4; ++l)
            ff.ua[size_t(l)] = keep && valid[l][f] > 0.5 ? ua[l][f] : std::nan("");
        usable += keep && valid[0][f] > 0.5 ? 1 : 0;
    }
    if (usable == 0)
        throw RunError{QStringLiteral("fit: %1 has no usable elbow/knee tracker frames (left_elbow, ...): nothing to fit against")
                           .arg(t.label)};

    return out;
}

} // namespace kg::runs
