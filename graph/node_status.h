// What the UI shows on each node of the running graph, as a value it can keep:
// problem text, sampled cook time, whether the node is in the running plan or
// bypassed, and the last value of each probed output port.
//
// A NodeStatusSnapshot is made on the control thread from the scheduler's current
// plan (while that plan is certainly alive: before the same thread's next
// collectRetired) and from the runtime's probe histories; it holds no pointer into
// a plan, so a reader may keep it as long as it likes. Immutable once made.
#pragma once

#include "node.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace kg {

class Plan;

struct ProbedValue {
    QString port;
    std::int64_t frame = -1;            // -1: nothing arrived yet
    double time = 0.0;
    std::vector<double> components;     // the value's CSV columns (TypeInfo::columns)
};

struct NodeStatus {
    NodeId id = kInvalidNode;
    bool inPlan = false;                // false: not in the running plan (new, refused or bypassed)
    bool bypassed = false;              // in the graph that runs, and bypassed there
    // The node's run-time problem, then its graph mismatches (graph_context.h), one
    // per line ('\n' between); empty when none.
    QString problem;
    std::uint32_t lastCookNs = 0;       // sampled (every 64th frame by default)
    std::uint32_t meanCookNs = 0;
    std::uint32_t cookSamples = 0;
    std::vector<ProbedValue> probes;    // the node's probed outputs, in probe order
};

struct NodeStatusSnapshot {
    std::uint64_t planSwaps = 0;        // how many plans the scheduler had taken when read
    std::int64_t framesCooked = 0;
    // The running plan's natural length in seconds: the largest Node::sourceDuration()
    // of its nodes (a take's length), -1 when none plays anything finite (or no plan).
    double sourceDuration = -1.0;
    // The scheduler's frame times (whole plan, ns): the last frame's, and the largest
    // since the run started (Scheduler::lastFrameNs, maxFrameNs).
    std::uint32_t lastFrameNs = 0;
    std::uint32_t maxFrameNs = 0;
    // Frames its clock counted late (dropped) in the current real-time run
    // (Scheduler::lateFrames); 0 when not running.
    std::uint64_t lateFrames = 0;
    std::vector<NodeStatus> nodes;      // ascending id

    const NodeStatus* find(NodeId id) const;
};

// Control thread, with `plan` alive. Fills one entry per op of the plan, and
// sourceDuration.
void readPlanStatus(const Plan& plan, NodeStatusSnapshot& out);
// Adds an entry (bypassed, not in plan) for each node bypassed in the graph last
// submitted to the scheduler.
void addBypassedStatus(const std::vector<NodeId>& bypassed, NodeStatusSnapshot& out);

} // namespace kg
