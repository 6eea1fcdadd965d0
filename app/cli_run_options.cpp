#include "cli_run_options.h"

#include "cli_common.h"

namespace kg::cli {

void addCaptureOptions(QCommandLineParser& p, const QString& defaultSeconds)
{
    p.addOption({"seconds", QStringLiteral("Length of the window (default %1).").arg(defaultSeconds), "S", defaultSeconds});
    p.addOption({"start", "Graph time the window starts at (default 0).", "S", "0"});
    p.addOption({"rate", graphRateHelp() + QStringLiteral(" A live source runs at its device's rate."), "HZ"});
    p.addOption({"source", "The tracker source node (when the graph has several).", "NODE"});
}

double numberOption(const QCommandLineParser& p, const QString& option, const QString& what, const QString& command)
{
    bool ok = false;
    const double v = p.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw CliError{QStringLiteral("%1: --%2 '%3' is not %4").arg(command, option, p.value(option), what), 2};
    return v;
}

runs::SourceCaptureOptions captureOptionsFrom(const QCommandLineParser& p, const QString& command)
{
    runs::SourceCaptureOptions o;
    o.seconds = numberOption(p, "seconds", "a duration in seconds", command);
    o.start = numberOption(p, "start", "a time in seconds", command);
    o.rate = graphRateOverride(p, command);   // 0: the graph's
    return o;
}

void addMocapOptions(QCommandLineParser& p)
{
    p.addOption({"asf", "Skeleton of an .amc (default: <subject>.asf beside it).", "SKEL.asf"});
    p.addOption({"rig", "Built-in rig mapping: cmu-cgspeed-bvh, cmu-asf, iclone-cc-bvh (default: detected).", "NAME"});
    p.addOption({"rig-file", "Rig mapping JSON (mocap/skeleton_mapping.h).", "F.json"});
    p.addOption({"two-handed-threshold", "Wrist distance under which the tool is held, metres (default 0.25).", "M",
                 "0.25"});
    p.addOption({"calibration-frame", "Mocap frame of the calibration pose (default: the first two-handed one).", "N"});
    p.addOption({"frames-from", "First mocap frame used (0-based, default 0).", "A", "0"});
    p.addOption({"frames-to", "Last mocap frame used (inclusive; default: the last).", "B", "-1"});
}

runs::MocapInput loadMocap(const QString& path, const QCommandLineParser& p)
{
    return runs::loadMocap(path, p.value("asf"), p.value("rig"), p.value("rig-file"));
}

capture::VirtualOptions virtualOptionsFrom(const QCommandLineParser& p, const QString& command)
{
    auto integer = [&](const char* name, int min) {
        bool ok = false;
        const int v = p.value(name).toInt(&ok);
        if (!ok || v < min)
            throw CliError{QStringLiteral("%1: --%2 '%3' is not a frame number").arg(command, name, p.value(name)), 2};
        return v;
    };
    capture::VirtualOptions o;
    bool ok = false;
    o.twoHandedThreshold = p.value("two-handed-threshold").toDouble(&ok);
    if (!ok || !(o.twoHandedThreshold > 0))
        throw CliError{QStringLiteral("%1: --two-handed-threshold '%2' is not a positive distance in metres")
                           .arg(command, p.value("two-handed-threshold")),
                       2};
    o.firstFrame = integer("frames-from", 0);
    o.lastFrame = integer("frames-to", -1);
    if (p.isSet("calibration-frame"))
        o.calibrationFrame = integer("calibration-frame", 0);
    return o;
}

} // namespace kg::cli
