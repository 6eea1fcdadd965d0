// An immutable, compiled graph: node instances in topological order with typed,
// pre-allocated value slots, plus the probe taps.
//
// Built by the Compiler on the control thread; run by the Scheduler on its thread.
// Its structure never changes after compile; what changes while it runs is node
// state (inside the node instances) and the cook statistics (atomics, readable from
// any thread while the plan is alive). It owns its node instances, so removing a
// node from the document cannot free it under a running frame. It is destroyed on
// the control thread (the scheduler hands retired plans back).
//
// Instances are shared (shared_ptr): a compile reuses the instances of nodes whose
// id, type and parameter values did not change, so the new plan holds the very
// objects the running one does, state and all, and only one of the two plans is ever
// run (the scheduler's current one). adoptStateFrom() skips such shared instances.
#pragma once

#include "node.h"
#include "probe.h"

#include <QStringList>

#include <atomic>
#include <memory>
#include <span>
#include <vector>

namespace kg {

namespace compile {
class PlanBuilder;
}

struct OpStats {
    std::atomic<std::uint32_t> lastNs{0};     // last sampled cook time
    std::atomic<std::uint32_t> meanNs{0};     // exponential mean of sampled cook times (1/8 weight)
    std::atomic<std::uint32_t> samples{0};
};

class Plan {
public:
    struct OpInfo {
        NodeId id = kInvalidNode;
        QString name;
        QString type;
        const NodeTypeInfo* typeInfo = nullptr;
        // Views into the plan's flat tables (one allocation for all ops, not three per op).
        std::span<const int> inputSlots;    // slot index per input port
        std::span<const int> outputSlots;   // slot index per output port
        std::span<const char> inputLinked;  // 0: a constant slot (parameter or type default)
        // What the node said of its place in the graph (graph_context.h), one line
        // each, without the node's name; empty when it fits.
        QStringList mismatches;
    };
    struct SlotInfo {
        TypeId type = kInvalidType;
        std::size_t offset = 0;
        const TypeInfo* info = nullptr;   // resolved once at compile (the type table locks)
    };

    ~Plan();
    Plan(const Plan&) = delete;
    Plan& operator=(const Plan&) = delete;

    // ---- scheduler thread --------------------------------------------------------
    void run(const FrameContext& frame) noexcept;
    // Same as run(), also sampling each node's cook time into stats.
    void runProfiled(const FrameContext& frame) noexcept;
    void resetNodes() noexcept;
    // Carries node state (and cook stats) over from the plan this one replaces,
    // matching nodes by id: the same type adopts (Node::adoptState) with the stats;
    // another type under the same id (a replaced node) gets adoptForeignState and
    // keeps its own stats. Allocation-free (merge of two sorted id lists).
    void adoptStateFrom(Plan& previous) noexcept;

    // ---- any thread (immutable parts) ---------------------------------------------
    std::size_t opCount() const { return ops_.size(); }
    const OpInfo& opInfo(std::size_t i) const { return info_[i]; }
    const OpStats& opStats(std::size_t i) const { return stats_[i]; }
    Node& node(std::size_t i) const { return *nodes_[i]; }
    int opIndexOf(NodeId id) const;                  // -1 if absent
    // Nodes this plan took over from the compile before it (not configured again).
    std::size_t reusedNodeCount() const { return reusedNodes_; }
    std::shared_ptr<Node> sharedNode(std::size_t i) const { return nodes_[i]; }
    std::size_t slotCount() const { return slots_.size(); }
    const SlotInfo& slot(std::size_t i) const { return slots_[i]; }
    const void* slotValue(std::size_t i) const { return arena_ + slots_[i].offset; }
    std::size_t tapCount() const { return taps_.size(); }
    double rate() const { return rate_; }

    // Every op's graph mismatches (graph_context.h), "name: mismatch", in op order.
    QStringList mismatches() const;

    // ---- control thread, no frame running (the run has ended) ---------------------
    // Every node's Node::finishOutput, in op order: "name: reason" for each output
    // that could not be written. The one way a run's end completes its files (batch
    // runners, the editor's Stop).
    QStringList finishOutputs() const;

    // A stable text rendering of order, slots and taps, for golden tests and --dump.
    QString dump() const;

private:
    friend class compile::PlanBuilder;
    Plan() = default;

    struct Op {
        Node* node;
        PortIO io;
    };
    struct Tap {
        const void* value;
        ProbeRing* ring;
    };

    std::vector<std::shared_ptr<Node>> nodes_;        // per op, topological order
    std::vector<Op> ops_;
    std::vector<OpInfo> info_;
    std::unique_ptr<OpStats[]> stats_;
    std::vector<std::pair<NodeId, int>> byId_;        // (node id, op index), sorted by id
    std::vector<SlotInfo> slots_;
    std::vector<int> slotTable_;                      // OpInfo::inputSlots/outputSlots point here
    std::vector<char> linkedTable_;                   // OpInfo::inputLinked points here
    std::byte* arena_ = nullptr;
    std::size_t arenaSize_ = 0;
    std::vector<const void*> inPtrs_;
    std::vector<void*> outPtrs_;
    std::vector<Tap> taps_;
    std::vector<std::shared_ptr<ProbeRing>> rings_;   // keep tapped rings alive
    std::vector<std::pair<NodeId, QString>> tapNames_;
    double rate_ = 60.0;
    std::size_t reusedNodes_ = 0;
};

} // namespace kg
