#include "mocap_input.h"

#include "app/cli_common.h"

#include "capture/mocap_take.h"

#include <QDir>
#include <QFileInfo>

namespace kg::cli {

MocapInput loadMocap(const QString& path, const QString& asf, const QString& rigName, const QString& rigFile)
{
    MocapInput in;
    QString error;
    std::optional<mocap::MotionClip> clip = capture::readMocapClip(path, asf, &in.notes, &error);
    if (!clip)
        throw CliError{error};
    in.clip = std::move(*clip);
    in.notes << in.clip.notes;

    std::optional<mocap::RigBinding> binding;
    if (!rigName.isEmpty() && !rigFile.isEmpty())
        throw CliError{QStringLiteral("--rig and --rig-file: give one of them")};
    if (!rigName.isEmpty()) {
        const std::optional<mocap::RigMapping> m = mocap::builtinRig(rigName);
        if (!m) {
            QStringList names;
            for (const mocap::RigMapping& r : mocap::builtinRigs())
                names << r.rig;
            throw CliError{QStringLiteral("--rig %1: no such built-in rig (rigs: %2)").arg(rigName, names.join(", "))};
        }
        binding = mocap::bindRig(in.clip, *m, &error);
    } else if (!rigFile.isEmpty()) {
        const std::optional<mocap::RigMapping> m = mocap::loadRigMapping(rigFile, &error);
        if (!m)
            throw CliError{error};
        binding = mocap::bindRig(in.clip, *m, &error);
    } else {
        binding = mocap::detectRig(in.clip, &error);
        if (binding)
            in.notes << QStringLiteral("rig: %1 (detected)").arg(binding->mapping.rig);
    }
    if (!binding)
        throw CliError{error};
    in.binding = std::move(*binding);
    return in;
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

MocapInput loadMocap(const QString& path, const QCommandLineParser& p)
{
    return loadMocap(path, p.value("asf"), p.value("rig"), p.value("rig-file"));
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
