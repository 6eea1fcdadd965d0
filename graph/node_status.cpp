#include "node_status.h"

#include "plan.h"

#include <algorithm>

namespace kg {

const NodeStatus* NodeStatusSnapshot::find(NodeId id) const
{
    auto it = std::lower_bound(nodes.begin(), nodes.end(), id, [](const NodeStatus& s, NodeId v) { return s.id < v; });
    return it != nodes.end() && it->id == id ? &*it : nullptr;
}

void readPlanStatus(const Plan& plan, NodeStatusSnapshot& out)
{
    out.nodes.clear();
    out.nodes.reserve(plan.opCount());
    out.sourceDuration = -1.0;
    for (std::size_t i = 0; i < plan.opCount(); ++i) {
        out.sourceDuration = std::max(out.sourceDuration, plan.node(i).sourceDuration());
        NodeStatus s;
        s.id = plan.opInfo(i).id;
        s.inPlan = true;
        if (const char* p = plan.node(i).problem())
            s.problem = QString::fromUtf8(p);
        // What the compile found wrong with the node's place in the graph stays on it
        // while the plan runs (graph_context.h), after its run-time problem.
        for (const QString& m : plan.opInfo(i).mismatches)
            s.problem += (s.problem.isEmpty() ? QString() : QStringLiteral("\n")) + m;
        const OpStats& st = plan.opStats(i);
        s.lastCookNs = st.lastNs.load(std::memory_order_relaxed);
        s.meanCookNs = st.meanNs.load(std::memory_order_relaxed);
        s.cookSamples = st.samples.load(std::memory_order_relaxed);
        out.nodes.push_back(std::move(s));
    }
    std::sort(out.nodes.begin(), out.nodes.end(), [](const NodeStatus& a, const NodeStatus& b) { return a.id < b.id; });
}

void addBypassedStatus(const std::vector<NodeId>& bypassed, NodeStatusSnapshot& out)
{
    for (NodeId id : bypassed) {
        NodeStatus s;
        s.id = id;
        s.bypassed = true;
        out.nodes.push_back(std::move(s));
    }
    std::sort(out.nodes.begin(), out.nodes.end(), [](const NodeStatus& a, const NodeStatus& b) { return a.id < b.id; });
}

} // namespace kg
