#include "graph_snapshot.h"


#include <algorithm>

namespace kg {

bool GraphSnapshot::samePlanAs(const GraphSnapshot& o) const
{
    if (rate != o.rate || sport != o.sport || baseDirectory != o.baseDirectory || nodes.size() != o.nodes.size() || links != o.links
        || taps != o.taps)
        return false;
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (!nodes[i].samePlanAs(o.nodes[i]))
            return false;
    return true;
}

const NodeSnapshot* GraphSnapshot::node(NodeId id) const
{
    auto it = std::lower_bound(nodes.begin(), nodes.end(), id, [](const NodeSnapshot& n, NodeId v) { return n.id < v; });
    return it != nodes.end() && it->id == id ? &*it : nullptr;
}

QString GraphSnapshot::describePort(NodeId id, const QString& port) const
{
    const NodeSnapshot* n = node(id);
    return QStringLiteral("%1.%2").arg(n ? n->name : QStringLiteral("#%1").arg(id), port);
}

} // namespace kg
