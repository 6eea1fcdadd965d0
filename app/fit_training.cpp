// The training run of kinegraph-cli fit's sport mode (fit_training.h).
#include "fit_training.h"

#include "cli_common.h"

#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/scheduler.h"

#include <QFileInfo>

#include <cmath>

namespace kg::cli {

namespace {

NodeId add(GraphDocument& doc, const QString& type, const QString& name, const QVariantMap& params = {})
{
    QString why;
    const NodeId id = doc.addNode(type, name, &why);
    if (id == kInvalidNode)
        throw CliError{QStringLiteral("fit: internal graph: %1").arg(why)};
    for (auto it = params.begin(); it != params.end(); ++it)
        if (!doc.setParam(id, it.key(), it.value(), &why))
            throw CliError{QStringLiteral("fit: %1").arg(why)};
    return id;
}

void wire(GraphDocument& doc, NodeId a, const char* ap, NodeId b, const char* bp)
{
    const ConnectCheck c = doc.connectPorts({a, ap, b, bp});
    if (!c.ok())
        throw CliError{QStringLiteral("fit: internal graph: %1").arg(c.message)};
}

} // namespace

TrainingFrames runTraining(const TrainingTake& t, const QString& sport,
                           const std::function<void(std::int64_t, std::int64_t)>& progress)
{
    const bool golf = sport == "golf";
    NodeRegistry registry;
    setUpRegistry(registry, {});
    GraphDocument doc(registry);
    const NodeId take = add(doc, "source.take", "take", {{"file", QFileInfo(t.takePath).absoluteFilePath()}});
    QVariantMap bodyParams;
    if (!t.bodyPath.isEmpty())
        bodyParams["file"] = QFileInfo(t.bodyPath).absoluteFilePath();
    const NodeId perf = add(doc, "body.performer", "performer", bodyParams);
    NodeId seg[3];
    const char* segNames[] = {"shoulder", "waist", "tool"};
    for (int i = 0; i < 3; ++i) {
        seg[i] = add(doc, "body.segment", segNames[i], {{"segment", segNames[i]}});
        wire(doc, take, segNames[i], seg[i], "tracker");
        wire(doc, perf, "body", seg[i], "body");
    }
    NodeId upper, lower;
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
    const char* limbs[] = {"left_arm", "right_arm", "left_leg", "right_leg"};
    const char* mids[] = {"left_elbow", "right_elbow", "left_knee", "right_knee"};
    NodeId measure[4];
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

    // Probes on everything the fit needs.
    ProbeSet probes;
    constexpr std::size_t kCap = 1 << 22;
    auto tap = [&](NodeId n, const char* port, TypeId t) { return probes.add(n, port, t, kCap); };
    std::shared_ptr<ProbeRing> segRing[3], uaRing[4], midValid[4];
    for (int i = 0; i < 3; ++i)
        segRing[i] = tap(seg[i], "segment", typeId<Transform>());
    for (int l = 0; l < 4; ++l) {
        uaRing[l] = tap(measure[l], "ua", typeId<Scalar>());
        midValid[l] = tap(doc.findNode(QStringLiteral("mid_%1").arg(limbs[l])), "valid", typeId<Scalar>());
    }
    auto upperState = tap(upper, "state", typeId<State>());
    auto upperTravel = tap(upper, "travel", typeId<Scalar>());
    auto lowerState = tap(lower, "state", typeId<State>());
    auto lowerTravel = tap(lower, "travel", typeId<Scalar>());

    Compiler compiler;
    CompileResult compiled = compiler.compile(doc, &probes, PrepareContext{120.0});
    if (!compiled.ok())
        throw CliError{QStringLiteral("fit: %1").arg(compiled.errors.first().message)};
    const int takeOp = compiled.plan->opIndexOf(take);
    const double duration = compiled.plan->node(std::size_t(takeOp)).sourceDuration();
    Scheduler scheduler;
    scheduler.submit(std::move(compiled.plan));
    const double rate = t.rate;
    const auto frames = static_cast<std::int64_t>(std::floor(duration * rate + 1e-6));
    if (frames >= std::int64_t(kCap))
        throw CliError{QStringLiteral("fit: the take is too long to fit in one pass (%1 frames)").arg(frames)};
    if (progress)
        progress(0, frames);
    scheduler.runOffline(frames, rate, [&](std::int64_t f) {
        if (progress && (f + 1) % 256 == 0)
            progress(f + 1, frames);
    });
    if (progress)
        progress(frames, frames);

    auto scalars = [](ProbeRing& r) {
        std::vector<double> v;
        r.drain([&](std::int64_t, double, const void* x) { v.push_back(*static_cast<const double*>(x)); });
        return v;
    };
    auto transforms = [](ProbeRing& r) {
        std::vector<Transform> v;
        r.drain([&](std::int64_t, double, const void* x) { v.push_back(*static_cast<const Transform*>(x)); });
        return v;
    };
    auto states = [](ProbeRing& r) {
        std::vector<QString> v;
        r.drain([&](std::int64_t, double, const void* x) { v.push_back(QString::fromUtf8(static_cast<const State*>(x)->label.data())); });
        return v;
    };
    std::vector<Transform> segs[3];
    for (int i = 0; i < 3; ++i)
        segs[i] = transforms(*segRing[i]);
    std::vector<double> ua[4], valid[4];
    for (int l = 0; l < 4; ++l) {
        ua[l] = scalars(*uaRing[l]);
        valid[l] = scalars(*midValid[l]);
    }
    const std::vector<QString> us = states(*upperState), ls = states(*lowerState);
    const std::vector<double> ut = scalars(*upperTravel), lt = scalars(*lowerTravel);
    if (segs[0].empty())
        throw CliError{QStringLiteral("fit: %1: no frames").arg(t.label)};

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
        throw CliError{QStringLiteral("fit: %1 has no usable elbow/knee tracker frames (left_elbow, ...): nothing to fit against")
                           .arg(t.label)};

    return out;
}

} // namespace kg::cli
