// The one way a batch command (run, eval, fit) runs a graph: compile it, run it
// offline, drain the caller's probes as it goes, and collect what the nodes report.
// Control (main) thread; errors throw RunError with one line naming the graph.
#pragma once

#include "graph/graph_rate.h"

#include "run_error.h"

#include "graph/plan.h"

#include <QStringList>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace kg {
class GraphDocument;
class LiveSource;
class ProbeSet;
}
namespace kg::nodes {
class LiveOutput;
}

namespace kg::runs {

// What a runner does with the plan's graph mismatches (graph/graph_context.h: a set
// for another sport, a state the set has no formula for, a limb the model lacks).
enum class Mismatches {
    Refuse,   // eval, fit: throw "LABEL: node: mismatch (and N more)"
    Keep,     // run, render, calibrate: the caller reports Plan::mismatches()
};

// Compiles `doc` with `probes` tapped, at `rate`. Throws "LABEL: first error" (and
// "(and N more errors)").
std::unique_ptr<Plan> compileForRun(const GraphDocument& doc, const ProbeSet* probes, double rate, const QString& label,
                                    Mismatches mismatches);

struct OfflineRunOptions {
    std::int64_t frames = 0;
    double rate = kDefaultGraphRate;   // a graph rate (graph_rate.h); the runners refuse others
    // Called every `drainEvery` frames and once at the end: the caller drains its
    // probe rings (size them for at least drainEvery samples, or some are dropped).
    std::int64_t drainEvery = 256;
    std::function<void()> drain;
    // Called with (frames done, frames in all) every 16 drains and at the end.
    std::function<void(std::int64_t, std::int64_t)> progress;
    QString label;   // the graph, first in an output error
};

struct NodeRunReport {
    QString name;
    QString type;
    std::uint32_t meanCookNs = 0;   // sampled mean
    QString problem;                // empty when none
};

struct OfflineRunResult {
    std::int64_t frames = 0;
    double wallSeconds = 0;
    std::vector<NodeRunReport> nodes;   // in evaluation order
    QStringList problems;               // "node: problem", nodes with one only
    QString liveStatus;                 // runPlanLive: the live source's status at the end
    QStringList streams;                // each streaming output's status at the end (LiveOutput)
};

// Runs the plan, then has every node finish its output (Node::finishOutput) while
// the plan is still alive: an output that could not be written throws
// "LABEL: NODE: FILE: reason" (options.label), so the command fails.
OfflineRunResult runPlanOffline(std::unique_ptr<Plan> plan, const OfflineRunOptions& options);

// A graph with a live source runs in real time on the device's clock: one frame per
// device cycle (ExternalClock ticked by the device), for options.frames frames,
// draining every options.drainEvery frames as offline. Throws "LABEL: SOURCE: ..."
// (the device's status) when no frame has run for `stallSeconds` (the device is not
// there, or stopped answering and did not come back), after the frames already run
// were drained. Output files are finished as offline.
OfflineRunResult runPlanLive(std::unique_ptr<Plan> plan, LiveSource& source, const OfflineRunOptions& options,
                             double stallSeconds = 10.0);

// The plan's first output that streams to another program now
// (nodes/io/live_io_nodes.h), or nullptr.
nodes::LiveOutput* findLiveOutput(const Plan& plan);

// A graph with a streaming output and no live source runs paced: options.frames
// frames at options.rate in real time (a receiver sees the motion at its speed),
// each frame at its nominal time frame / rate, so the results are the offline
// run's exactly. Drains and finishes as offline.
OfflineRunResult runPlanPaced(std::unique_ptr<Plan> plan, const OfflineRunOptions& options);

} // namespace kg::runs
