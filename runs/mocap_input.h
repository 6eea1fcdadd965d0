// Mocap input for kinegraph-cli's convert and eval: read a BVH or CMU ASF/AMC file,
// bind a rig, make the virtual capture. Control (main) thread; throws RunError
// naming the culprit (file, rig, option).
#pragma once

#include "mocap/motion_clip.h"
#include "mocap/rig_binding.h"
#include "capture/virtual_capture.h"

#include <QString>
#include <QStringList>

namespace kg::runs {

struct MocapInput {
    mocap::MotionClip clip;
    mocap::RigBinding binding;
    QStringList notes;   // what was decided on the user's behalf (skeleton file, units, rig)
};

// `path`: .bvh, or .amc with its skeleton `asf`; an empty `asf` looks for
// <subject>.asf beside the .amc (124_08.amc -> 124.asf: the name up to the first
// '_') and says so in notes. Rig: `rigName` (built-in), `rigFile` (JSON), or
// detected among the built-in rigs when both are empty.
MocapInput loadMocap(const QString& path, const QString& asf, const QString& rigName, const QString& rigFile);

} // namespace kg::runs
