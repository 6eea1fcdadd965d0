// Playing a take at frame times: what source.take and source.tracker's recorded
// sources (take:, mocap:) share.
//
// At frame time t a player outputs, for each tracker port, the last sample whose take
// time is <= start + t (a forward cursor: O(1) a frame while playing on; a jump --
// time going back, a loop, or forward by kScanFrames frames or more, as a seek does
// -- is a binary search, with the result a fresh run at that time gives). Past the
// end it holds the last frame (or loops), and reports finished.
// Thread: play() on the scheduler thread (no allocation); the rest on the compiling
// thread (configure; graph/node.h) or, for the const reads, the control thread.
#pragma once

#include "take/take.h"

#include "graph/value_types.h"

#include <array>
#include <memory>

namespace kg::nodes {

// The tracker ports of both source nodes, in port order: the method's three first.
inline constexpr int kTrackerPortCount = 15;
inline constexpr int kRequiredTrackerPorts = 3;   // shoulder, waist, tool
extern const char* const kTrackerPorts[kTrackerPortCount];

// The node types whose outputs are those tracker ports (source.take, source.tracker,
// source.vmc_in): what recording the trackers (run --record-take, the editor's
// Record) looks for. "source.take, source.tracker or source.vmc_in", for messages.
bool isTrackerSourceType(const QString& type);
QString trackerSourceTypesText();

struct TakePlayback {
    std::shared_ptr<const take::Take> take;
    std::array<int, kTrackerPortCount> column{};   // take tracker per port, -1 = none

    // Binds the ports to the take's trackers by name.
    void bind(std::shared_ptr<const take::Take> t);
    double duration(double start) const;
    // Writes the samples at frame time `time` to out[0 .. kTrackerPortCount) (invalid
    // where the take has no such tracker); advances *cursor; returns the take frame.
    int play(double time, double start, bool loop, int* cursor, TrackerSample* const* out, bool* finished) const noexcept;
    // "the take F has no tracker 'P' (it has ...)", or empty when it has it.
    QString missingTracker(int port, const QString& path) const;
};

} // namespace kg::nodes
