// One calibration (calibration_run.h): the window's mean tracker poses give the
// heading, the trunk trackers' rotation offsets and (with elbow / knee trackers) the
// calibration swivels, written over a base body; writeCalibratedGraph saves the graph
// with its yaw state machines fixed on the heading.
#include "calibration_run.h"
#include "run_error.h"

#include "body/anthropometry.h"
#include "body/body_file.h"
#include "body/euler.h"
#include "body/tracker_calibration.h"

#include "graph/file_paths.h"
#include "graph/graph_file.h"
#include "graph/params.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kg::runs {

namespace {

constexpr double kRad = std::numbers::pi / 180.0;

Vec3 vec3Param(const GraphEditor& g, NodeId id, const QString& name)
{
    const QVariantList v = g.param(id, name).toList();
    return v.size() == 3 ? Vec3(v[0].toDouble(), v[1].toDouble(), v[2].toDouble()) : Vec3::Zero();
}

// The device-to-world alignment of the body.segment nodes the source feeds (world =
// alignment * tracker, as body.segment applies it); identity when none. Several
// segment nodes must agree: the trackers share one device frame.
Transform sourceAlignment(const GraphEditor& g, NodeId source)
{
    std::optional<Transform> found;
    QString foundName;
    for (NodeId id : g.nodesOfType(QStringLiteral("body.segment"))) {
        const std::optional<Link> in = g.driver(id, QStringLiteral("tracker"));
        if (!in || in->fromNode != source)
            continue;
        const Vec3 deg = vec3Param(g, id, QStringLiteral("alignment_rotation")) * kRad;
        const Transform a{vec3Param(g, id, QStringLiteral("alignment_position")),
                          body::quatFromEulerYXZ({deg.x(), deg.y(), deg.z()})};
        if (found && ((found->position - a.position).norm() > 1e-9 || found->rotation.angularDistance(a.rotation) > 1e-9))
            throw RunError{QStringLiteral("%1: body.segment nodes %2 and %3 align the source's trackers differently; "
                                          "calibrate needs one device frame")
                               .arg(g.path(), foundName, g.name(id))};
        if (!found) {
            found = a;
            foundName = g.name(id);
        }
    }
    return found.value_or(Transform{});
}

// body.foot_lock's floor (the legs' calibration end points); 0 when the graph has none.
double floorY(const GraphEditor& g)
{
    const QList<NodeId> locks = g.nodesOfType(QStringLiteral("body.foot_lock"));
    double y = locks.isEmpty() ? 0.0 : g.param(locks.first(), QStringLiteral("floor_y")).toDouble();
    for (NodeId id : locks)
        if (std::abs(g.param(id, QStringLiteral("floor_y")).toDouble() - y) > 1e-12)
            throw RunError{QStringLiteral("%1: body.foot_lock nodes %2 and %3 have different floor_y")
                               .arg(g.path(), g.name(locks.first()), g.name(id))};
    return y;
}


// Which heading a body.yaw_state node gets: that of the segment its input comes from.
enum class Trunk { Shoulder, Waist };
Trunk trunkOf(const GraphEditor& g, NodeId yawState)
{
    const std::optional<Link> in = g.driver(yawState, QStringLiteral("segment"));
    const NodeRecord* from = in ? g.doc().node(in->fromNode) : nullptr;
    if (from && from->type == QLatin1String("body.segment")) {
        const QString kind = g.param(in->fromNode, QStringLiteral("segment")).toString();
        if (kind == QLatin1String("shoulder"))
            return Trunk::Shoulder;
        if (kind == QLatin1String("waist"))
            return Trunk::Waist;
    }
    throw RunError{QStringLiteral("--graph-out: %1: %2's segment input is not a shoulder or waist body.segment, so no "
                                  "heading is known for it")
                       .arg(g.path(), g.name(yawState))};
}


QString trackerLine(const char* name, const body::TrackerMean& m)
{
    if (m.valid == 0)
        return QString::asprintf("  %-11s absent (%d samples, none valid)", name, m.total);
    return QString::asprintf("  %-11s %4d/%-4d  position %5.2f cm RMS (max %5.2f)  rotation %5.2f deg RMS (max %5.2f)", name,
                             m.valid, m.total, m.positionRmsM * 100.0, m.positionMaxM * 100.0, m.rotationRmsDeg, m.rotationMaxDeg);
}

} // namespace

QStringList writeCalibratedGraph(GraphEditor& g, const body::CalibrationResult& r, const QString& path,
                                 const QString& bodyPath)
{
    GraphDocument& doc = g.doc();
    const QDir outDir = QFileInfo(path).absoluteDir();
    QStringList lines;
    for (NodeId id : g.nodesOfType(QStringLiteral("body.yaw_state"))) {
        const Trunk trunk = trunkOf(g, id);
        const double heading = trunk == Trunk::Shoulder ? r.shoulderHeadingDeg : r.waistHeadingDeg;
        g.setParam(id, QStringLiteral("mode"), QStringLiteral("fixed"));
        g.setParam(id, QStringLiteral("reference"), std::clamp(heading, -180.0, 180.0));   // rounding at +-180
        lines << QStringLiteral("%1: fixed, reference %2 deg (the %3 heading)")
                     .arg(g.name(id))
                     .arg(heading, 0, 'f', 2)
                     .arg(trunk == Trunk::Shoulder ? "shoulder" : "waist");
    }
    moveToDirectory(doc, outDir.absolutePath());   // relative file parameters: the same files from there
    const QString bodyFile = storedFilePath(bodyPath, outDir.absolutePath());
    for (NodeId id : g.nodesOfType(QStringLiteral("body.performer"))) {
        if (bodyFile != doc.paramValue(id, QStringLiteral("file")).toString())
            g.setParam(id, QStringLiteral("file"), bodyFile);
        lines << QStringLiteral("%1: file %2").arg(g.name(id), bodyFile);
    }
    QString why;
    if (!saveGraph(path, doc, &why))
        throw RunError{QStringLiteral("--graph-out: %1").arg(why)};
    return lines;
}


CalibrationOutcome runCalibration(const GraphDocument& original, const QString& path, const CalibrationRequest& r)
{
    CalibrationOutcome out;
    // Two copies: one to read the wiring from, one the capture trims to the source.
    const QByteArray json = graphToJson(original);
    GraphDocument doc(original.registry());
    if (const GraphLoadResult l = loadGraphFromJson(json, path, doc); !l.ok)
        throw RunError{l.errorText()};
    doc.setBaseDirectory(original.baseDirectory());   // relative file parameters resolve as in the original
    GraphEditor g(doc, path);
    const NodeId source = findTrackerSource(g, r.sourceName, QStringLiteral("--source NODE"));
    const Transform alignment = sourceAlignment(g, source);
    body::CalibrationInput input;
    input.base = r.base;
    input.floorY = floorY(g);
    GraphDocument captureDoc(original.registry());
    loadGraphFromJson(json, path, captureDoc);
    captureDoc.setBaseDirectory(original.baseDirectory());
    const SourceCapture samples = captureSource(captureDoc, captureDoc.findNode(g.name(source)), r.capture, path);
    for (int i = 0; i < body::kCalibrationTrackerCount; ++i) {
        const QString name = QLatin1String(body::calibrationTrackerName(static_cast<body::CalibrationTracker>(i)));
        const auto it = samples.samples.find(name);
        if (it == samples.samples.end())
            continue;   // the source has no such output: absent (required ones fail in calibrate)
        std::vector<TrackerSample> world = it->second;
        for (TrackerSample& s : world)
            s.pose = alignment * s.pose;
        input.trackers[size_t(i)] = body::meanTrackerPose(world);
    }
    QStringList& lines = out.lines;
    lines << QString::asprintf("source: %s (%s), %d frames at %g Hz from %.3f s (%.3f s)%s", qPrintable(samples.sourceName),
                               qPrintable(samples.sourceType), samples.frames, samples.rate, r.capture.start, r.capture.seconds,
                               samples.live ? ", live" : "");
    lines << QString::asprintf("trackers (valid/frames, spread about the mean; limits %g cm, %g deg RMS):",
                               r.limits.maxPositionRmsM * 100.0, r.limits.maxRotationRmsDeg);
    for (int i = 0; i < body::kCalibrationTrackerCount; ++i)
        lines << trackerLine(body::calibrationTrackerName(static_cast<body::CalibrationTracker>(i)), input.trackers[size_t(i)]);

    QString why;
    if (!body::calibrate(input, r.limits, &out.result, &why)) {
        out.error = QStringLiteral("calibrate: %1: %2: %3").arg(path, samples.sourceName, why);
        return out;
    }
    if (!body::saveBodyFile(r.outPath, out.result.body, &why)) {
        out.error = why;
        return out;
    }
    const body::CalibrationResult& result = out.result;
    lines << QStringLiteral("base body: %1").arg(r.baseText);
    lines << QString::asprintf("heading: shoulder %.2f deg, waist %.2f deg (Ry, Euler YXZ: body.yaw_state's reference)",
                               result.shoulderHeadingDeg, result.waistHeadingDeg);
    lines << QStringLiteral("tracker offsets (rotation measured, upright stance; position the base body's):");
    lines << QString::asprintf("  shoulder_tracker_to_chest  %.2f deg from the base body's", result.shoulderTiltDeg);
    lines << QString::asprintf("  waist_tracker_to_waist     %.2f deg from the base body's", result.waistTiltDeg);
    lines << QStringLiteral("calibration swivel:");
    static const char* kMid[] = {"left_elbow", "right_elbow", "left_knee", "right_knee"};
    for (int l = 0; l < body::kLimbCount; ++l)
        lines << QString::asprintf("  %-9s %7.2f deg (%s)", body::limbName(static_cast<body::Limb>(l)), result.body.calibrationSwivel[size_t(l)],
                                   result.swivelMeasured[size_t(l)] ? qPrintable(QStringLiteral("measured: %1 tracker").arg(kMid[l]))
                                                                    : qPrintable(QStringLiteral("the base body's: no %1 tracker").arg(kMid[l])));
    lines << QStringLiteral("body: %1").arg(r.outPath);
    out.ok = true;
    return out;
}

CalibrationJobResult runEditorCalibration(const CalibrationJob& job)
{
    CalibrationJobResult out;
    try {
        CalibrationRequest request;
        request.capture.seconds = job.seconds;
        request.capture.start = job.start;
        request.sourceName = job.sourceName;
        request.outPath = job.outPath;
        QString why;
        if (!job.baseBodyPath.isEmpty()) {
            if (!body::loadBodyFile(job.baseBodyPath, &request.base, &why)) {
                out.error = why;
                return out;
            }
            request.baseText = job.baseBodyPath;
        } else {
            request.base = body::fromHeight(job.height, {}, &why);
            if (!why.isEmpty()) {
                out.error = why;
                return out;
            }
            request.baseText = QStringLiteral("from height %1 m").arg(job.height);
        }
        GraphDocument doc(*job.registry);
        const GraphLoadResult loaded = loadGraphFromJson(job.graphJson, job.graphPath, doc);
        if (!loaded.ok) {
            out.error = loaded.errorText();
            return out;
        }
        doc.setBaseDirectory(job.baseDirectory);
        const CalibrationOutcome o = runCalibration(doc, job.graphPath, request);
        out.ok = o.ok;
        out.error = o.error;
        out.lines = o.lines;
    } catch (const RunError& e) {
        out.error = e.message;
    }
    return out;
}

} // namespace kg::runs
