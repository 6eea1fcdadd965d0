// Named pose channels: where skeleton-render nodes publish the latest ViewFrame
// (view_frame.h: pose, truth, trackers, feet, IK flags, states) and viewers (the
// editor's viewport, tests, the CLI) read it, through a lock-free triple buffer. A
// channel lives as long as anyone holds it: render nodes take it in configure()
// (the compiling thread, graph/node.h), so it survives plan swaps, and readers keep
// theirs. Thread: channel() takes a mutex (any thread but the scheduler's: configure
// time, or a viewer's GUI thread); the buffer
// itself is one writer (scheduler thread) and one reader: several viewers of one
// channel share one reader (ui/viewport/channel_reader.h).
#pragma once

#include "graph/triple_buffer.h"
#include "view_frame.h"

#include <QString>

#include <memory>

namespace kg::nodes {

using PoseChannel = TripleBuffer<ViewFrame>;

std::shared_ptr<PoseChannel> poseChannel(const QString& name);

} // namespace kg::nodes
