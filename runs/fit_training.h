// The training run behind kinegraph-cli fit's sport mode: one take through the
// training pipeline as a graph -- segments, the sport's state machines (yaw state
// per group, or golf's swing phase), tool grip and foot lock for the effectors, and
// body.swivel_measure on the measured elbows and knees (the same swivel function
// the IK uses) -- giving one body::FitFrame per take frame. The channels are
// relative to the take's first frame (the calibration pose).
//
// Control (main) thread. Errors (a graph that does not compile, a take without
// frames or without elbow/knee trackers) throw RunError naming the take.
#pragma once

#include "body/fit_set.h"
#include "capture/virtual_capture.h"
#include "graph/resource_cache.h"

#include <QString>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace kg::runs {

struct TrainingTake {
    QString takePath;                 // take CSV, or a "memory:" take (a converted mocap file)
    QString bodyPath;                 // body dimensions JSON or "memory:" body; empty: the default body
    QString label;                    // for messages and the set's note
    double rate = 120.0;              // Hz the pipeline runs at
    std::vector<bool> usable;         // per take frame; false: UA left NaN (not fitted). Empty: every frame
    // Keep the memory take and body (if any) listed while the take is in use.
    std::shared_ptr<const ScopedMemoryResource> takeInput, bodyInput;
};

struct TrainingFrames {
    std::vector<body::FitFrame> frames;
    int usable = 0;                   // frames with a measured UA
};

// A virtual capture's take and body as a training take, handed to the training
// graph in memory as files would read back (the body round-trips its JSON); every
// frame usable. `label` names it in messages. Throws RunError on a body that does
// not read back.
TrainingTake trainingTakeFromCapture(const capture::VirtualCapture& capture, const QString& label);

// progress(frame, frames) is called now and then during the run (may be empty).
TrainingFrames runTraining(const TrainingTake& take, const QString& sport,
                           const std::function<void(std::int64_t, std::int64_t)>& progress);

} // namespace kg::runs
