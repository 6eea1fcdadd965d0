#include "mocap_input.h"

#include "run_error.h"

#include "capture/mocap_take.h"

#include <QDir>
#include <QFileInfo>

namespace kg::runs {

MocapInput loadMocap(const QString& path, const QString& asf, const QString& rigName, const QString& rigFile)
{
    MocapInput in;
    QString error;
    std::optional<mocap::MotionClip> clip = capture::readMocapClip(path, asf, &in.notes, &error);
    if (!clip)
        throw RunError{error};
    in.clip = std::move(*clip);
    in.notes << in.clip.notes;

    std::optional<mocap::RigBinding> binding;
    if (!rigName.isEmpty() && !rigFile.isEmpty())
        throw RunError{QStringLiteral("--rig and --rig-file: give one of them")};
    if (!rigName.isEmpty()) {
        const std::optional<mocap::RigMapping> m = mocap::builtinRig(rigName);
        if (!m) {
            QStringList names;
            for (const mocap::RigMapping& r : mocap::builtinRigs())
                names << r.rig;
            throw RunError{QStringLiteral("--rig %1: no such built-in rig (rigs: %2)").arg(rigName, names.join(", "))};
        }
        binding = mocap::bindRig(in.clip, *m, &error);
    } else if (!rigFile.isEmpty()) {
        const std::optional<mocap::RigMapping> m = mocap::loadRigMapping(rigFile, &error);
        if (!m)
            throw RunError{error};
        binding = mocap::bindRig(in.clip, *m, &error);
    } else {
        binding = mocap::detectRig(in.clip, &error);
        if (binding)
            in.notes << QStringLiteral("rig: %1 (detected)").arg(binding->mapping.rig);
    }
    if (!binding)
        throw RunError{error};
    in.binding = std::move(*binding);
    return in;
}

} // namespace kg::runs
