// kinegraph-cli foot-pivot: a foot sensor's offset to the ankle (body.foot_lock's
// sensor_offset) by pivot calibration (body/pivot_calibration.h): run GRAPH's tracker
// source for a window in which the performer, shank still, circles each foot, and
// fit the point each foot sensor (left_ankle / right_ankle) turned about.
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_run_options.h"
#include "runs/graph_edit.h"
#include "runs/source_capture.h"

#include "body/foot_sensor.h"
#include "body/pivot_calibration.h"

#include "graph/graph_file.h"

#include <QCommandLineParser>

#include <cmath>
#include <cstdio>
#include <optional>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives

namespace {

QString vec(const Vec3& v) { return QString::asprintf("%.4f,%.4f,%.4f", v.x(), v.y(), v.z()); }

} // namespace

int footPivotCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "A foot sensor's offset to the ankle (body.foot_lock's sensor_offset) by pivot calibration: run GRAPH's "
        "tracker source for --seconds from --start, while the performer holds each shank still and circles the foot "
        "(up, down, in, out), and fit the point each foot sensor (left_ankle, right_ankle) turned about. Prints each "
        "foot's fit and the sensor_offset to set (the left foot's convention: the right's x mirrored; the mean when "
        "both feet are there).");
    p.addHelpOption();
    p.addPositionalArgument("graph", "The .kgraph file with the tracker source.");
    addCaptureOptions(p, QStringLiteral("5"));
    p.addOption({"set", "Override a parameter (repeatable).", "NODE.PARAM=VALUE"});
    p.addOption({"max-wander", "Refuse when the fitted ankle wanders more than this, metres RMS (default 0.015).", "M", "0.015"});
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
    if (!p.parse(args))
        throw CliError{QStringLiteral("foot-pivot: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (p.positionalArguments().size() != 1)
        throw CliError{QStringLiteral("foot-pivot: expected one GRAPH file (try foot-pivot --help)"), 2};
    const SourceCaptureOptions capture = captureOptionsFrom(p, QStringLiteral("foot-pivot"));
    body::PivotLimits limits;
    limits.maxRmsM = numberOption(p, "max-wander", "a distance in metres", QStringLiteral("foot-pivot"));
    if (!(capture.seconds > 0) || !(limits.maxRmsM > 0))
        throw CliError{QStringLiteral("foot-pivot: --seconds and --max-wander must be above 0"), 2};

    const QString path = p.positionalArguments().first();
    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    GraphDocument doc(registry);
    loadGraphOrThrow(path, doc);
    GraphEditor g(doc, path);
    g.applySets(p.values("set"));
    const NodeId source = findTrackerSource(g, p.value("source"), QStringLiteral("--source"));
    const SourceCapture samples = captureSource(doc, source, capture, path);
    std::printf("source: %s (%s), %d frames at %g Hz from %.3f s (%.3f s)\n", qPrintable(samples.sourceName),
                qPrintable(samples.sourceType), samples.frames, samples.rate, capture.start, capture.seconds);

    std::optional<Vec3> found[2];
    QStringList refused;
    for (int s = 0; s < 2; ++s) {
        const QString name = s == 0 ? QStringLiteral("left_ankle") : QStringLiteral("right_ankle");
        const auto it = samples.samples.find(name);
        if (it == samples.samples.end() || it->second.empty()) {
            std::printf("%s: no samples\n", qPrintable(name));
            continue;
        }
        const body::PivotFit fit = body::fitPivot(it->second, limits);
        if (!fit.ok) {
            std::printf("%s: refused: %s\n", qPrintable(name), qPrintable(fit.error));
            refused << QStringLiteral("%1: %2").arg(name, fit.error);
            continue;
        }
        std::printf("%s: ankle %s m in the sensor's frame; turned %.1f deg RMS about its main axis, %.1f about the "
                    "second; the ankle wanders %.2f cm RMS (max %.2f); %d of %d samples\n",
                    qPrintable(name), qPrintable(vec(fit.offset)), fit.mainAxisDeg, fit.secondAxisDeg, fit.rmsM * 100.0,
                    fit.maxM * 100.0, fit.used, fit.total);
        found[s] = body::footSensorOffset(fit.offset, s);   // the right's x mirrored: the left foot's convention
    }
    if (!found[0] && !found[1])
        throw CliError{QStringLiteral("foot-pivot: %1: %2").arg(path, refused.isEmpty() ? QStringLiteral("no foot sensor "
                                                                                                       "(left_ankle, right_ankle) in the window")
                                                                                  : refused.join("; "))};
    Vec3 offset = found[0] && found[1] ? 0.5 * (*found[0] + *found[1]) : (found[0] ? *found[0] : *found[1]);
    if (found[0] && found[1])
        std::printf("the feet differ by %.2f cm (left, and right mirrored)\n", (*found[0] - *found[1]).norm() * 100.0);
    std::printf("sensor_offset: %s  (e.g. --set feet.sensor_offset=%s, sensor_calibration none)\n", qPrintable(vec(offset)),
                qPrintable(vec(offset)));
    return refused.isEmpty() ? 0 : 1;
}

} // namespace kg::cli
