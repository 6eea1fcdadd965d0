// The compiler's steps, each small enough to read and test alone. Compiler::compile
// runs them in this order on a GraphSnapshot:
//
//   resolveTypes   every node has a registered type
//   checkLinks     links name existing ports of matching type, each input driven once
//   orderNodes     topological order (Kahn, ready nodes by ascending id), cycles named
//   configureNodes an instance per node: the previous compile's when id, type,
//                  parameter values, rate and folder are unchanged, else a new one,
//                  configured and prepared
//   checkUsedOutputs every connected output can be served (Node::unservedOutput)
//   checkGraphContext what a node says of its place in the graph (graph_context.h)
//   PlanBuilder    slots in one arena, constants of unconnected inputs, port tables,
//                  probe taps
//
// Nodes are addressed by their index in GraphSnapshot::nodes (ascending id).
// Every error names the node (and port). Thread: whichever thread compiles (the
// compile worker or the caller); none of these touches the document or a running
// plan's mutable state.
#pragma once

#include "graph_snapshot.h"
#include "link_rules.h"
#include "plan.h"

#include <QList>

#include <memory>
#include <vector>

namespace kg {

// Why a compile refused a graph, by step: a node whose type is not registered, a
// link that breaks a rule of graph/link_rules.h (`link` says which; a cycle is one),
// a node whose configure() failed (a file that cannot be read, a bad parameter), a
// connected output the node cannot serve (Node::unservedOutput).
enum class CompileErrorKind { UnknownType, Link, Configure, UnservedOutput };

struct CompileError {
    NodeId node = kInvalidNode;
    QString port;        // empty when the error is about the whole node
    QString message;     // names the node (and port), e.g. "osc1.freq: ..."
    CompileErrorKind kind = CompileErrorKind::Configure;
    LinkError link = LinkError::None;   // kind Link: the rule broken
};

namespace compile {

using Errors = QList<CompileError>;

// Step 1.
void resolveTypes(const GraphSnapshot& s, Errors& errors);

// Step 2. For node index n and input index i: drivers[n][i] = {from node index,
// output index}, or {-1, -1} when unconnected. downstream[n]: the node indices fed
// by n, each once.
struct LinkTable {
    std::vector<std::vector<std::pair<int, int>>> drivers;
    std::vector<std::vector<int>> downstream;
};
LinkTable checkLinks(const GraphSnapshot& s, Errors& errors);

// Step 3. Node indices in evaluation order; on a cycle, one error naming its nodes
// and an empty order.
std::vector<int> orderNodes(const GraphSnapshot& s, const LinkTable& links, Errors& errors);

// The instances of the last successful compile, by node id, so the next one can
// reuse those that did not change. Held weakly: an instance is reused only while a
// plan still owns it (the running or pending one), so a finished run's nodes are
// freed with its plan exactly as before.
struct InstanceRecord {
    NodeId id = kInvalidNode;
    const NodeTypeInfo* type = nullptr;
    QVariantMap params;
    double rate = 0;
    QString baseDirectory;
    ParamValues resolved;         // what the instance was configured with
    std::weak_ptr<Node> node;
};
using InstanceCache = std::vector<InstanceRecord>;   // ascending id

struct Instance {
    std::shared_ptr<Node> node;
    ParamValues params;    // every declared parameter, file paths resolved
    bool reused = false;   // taken from `previous` without configure/prepare
    bool bypassed = false; // no instance: the node's outputs pass through (PlanBuilder)
    QStringList mismatches; // checkGraphContext's findings (not errors: the plan is built)
};

// The values a node is configured with: every declared parameter (set value, or the
// canonical default), file paths resolved against the snapshot's folder.
ParamValues resolveParams(const GraphSnapshot& s, const NodeSnapshot& n);

// Step 4. One entry per `order` entry (null node where configure refused, with an
// error naming the node and its reason).
std::vector<Instance> configureNodes(const GraphSnapshot& s, const std::vector<int>& order,
                                     const PrepareContext& prepare, const InstanceCache& previous, Errors& errors);
// Step 4b. For each configured instance, every output that feeds a link is asked
// Node::unservedOutput; a reason becomes an error on that node and port.
void checkUsedOutputs(const GraphSnapshot& s, const LinkTable& links, const std::vector<int>& order,
                      const std::vector<Instance>& instances, Errors& errors);
// Step 4c. Each configured instance that implements GraphContextCheck
// (graph_context.h) is told what drives its inputs (State labels from a
// StateLabelSource), what its outputs feed and the graph's sport; its answer goes
// to Instance::mismatches and from there to the plan's OpInfo. Never an error.
void checkGraphContext(const GraphSnapshot& s, const LinkTable& links, const std::vector<int>& order,
                       std::vector<Instance>& instances);
// The cache a later compile reuses from.
InstanceCache recordInstances(const GraphSnapshot& s, const std::vector<int>& order,
                              const std::vector<Instance>& instances);

// Steps 5-7: lays out the plan. Plan's only builder. A bypassed node gets no op:
// each of its outputs is the slot of its first connected input of the same type,
// or a slot holding the type's default; downstream nodes and taps read that.
class PlanBuilder {
public:
    PlanBuilder(const GraphSnapshot& s, const LinkTable& links, const std::vector<int>& order,
                std::vector<Instance> instances);
    void allocateSlots();   // one slot per output, one constant slot per unconnected input
    void bindPorts();       // constants from same-named parameters, port pointer tables
    void attachTaps();      // probes on outputs that exist with the ring's type
    std::unique_ptr<Plan> take() { return std::move(plan_); }

private:
    const GraphSnapshot& s_;
    const LinkTable& links_;
    std::vector<int> order_;
    std::vector<Instance> instances_;
    std::vector<int> opOfNode_;   // node index -> op index (-1: bypassed)
    std::vector<int> ops_;        // op index -> index into order_/instances_
    std::vector<const int*> outputsOfNode_;   // node index -> its output slot indices
    std::vector<int> bypassSlots_;            // output slots of bypassed nodes
    std::unique_ptr<Plan> plan_;
};

} // namespace compile
} // namespace kg
