// Capturing a source node's tracker samples for a while: what `kinegraph-cli
// calibrate` averages (and a live calibration will, on a running source.tracker).
//
// A tracker source is a node of type source.take or source.tracker (the live
// devices' node, same output port names: shoulder, waist, tool, left_elbow, ...);
// its TrackerSample outputs are the trackers. The capture runs the graph reduced to
// the source and what it depends on (every other node is removed from `doc` first,
// so no sink writes a file and a broken downstream node does not stop it) from
// frame 0 at `rate` Hz -- offline, or for a live source (source.tracker on a device)
// in real time at the device's rate, frame 0 at its first cycle -- and keeps the
// frames whose time t satisfies start <= t < start + seconds. A source with a `finished` output (source.take)
// must not finish inside the window: the held last frame is no capture.
// Errors throw RunError with one line naming the graph and the node or option.
// Control (main) thread.
#pragma once

#include "graph_edit.h"

#include "graph/probe.h"

#include <QString>

#include <map>
#include <memory>
#include <vector>

namespace kg::runs {

inline const QStringList& trackerSourceTypes()
{
    static const QStringList types{QStringLiteral("source.take"), QStringLiteral("source.tracker")};
    return types;
}

// The graph's tracker source: the one named `name` (which must be of a source type),
// or the only one; `option` names the option that picks one, for the message.
NodeId findTrackerSource(const GraphEditor& g, const QString& name, const QString& option);

struct TrackerTap {
    QString port;                          // the source's output port (the tracker's name)
    std::shared_ptr<ProbeRing> ring;
    std::vector<TrackerSample> samples;    // collected, in frame order
};

// The probes on every TrackerSample output of `source` (and its `finished` output, if
// any), and the samples kept from them: the part a live capture shares.
class TrackerCollector {
public:
    TrackerCollector(const GraphDocument& doc, NodeId source, ProbeSet& probes, std::size_t capacity);
    // Drains every ring, keeping samples with start <= time < end.
    void drain(double start, double end);
    const std::vector<TrackerTap>& taps() const { return taps_; }
    // The first kept frame time at which the source said it had finished, or < 0.
    double finishedAt() const { return finishedAt_; }
    std::uint64_t dropped() const;

private:
    std::vector<TrackerTap> taps_;
    std::shared_ptr<ProbeRing> finished_;
    double finishedAt_ = -1.0;
};

struct SourceCaptureOptions {
    double start = 0.0;      // s, graph time of the first sample kept
    double seconds = 2.0;    // s, the window's length
    double rate = 0;         // Hz; 0: the graph's (GraphDocument::rate); a live source's own rate replaces it
};

struct SourceCapture {
    QString sourceName, sourceType;
    int frames = 0;                                      // frames in the window
    double rate = 0;                                     // Hz, the run's (a live source's own)
    bool live = false;                                   // captured in real time from a device
    std::map<QString, std::vector<TrackerSample>> samples;   // by tracker (output port)
};

// `label` is the graph file, first in messages. Modifies `doc` (see above).
SourceCapture captureSource(GraphDocument& doc, NodeId source, const SourceCaptureOptions& options,
                                   const QString& label);

} // namespace kg::runs
