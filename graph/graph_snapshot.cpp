#include "graph_snapshot.h"

#include "graph_document.h"

#include <algorithm>

namespace kg {

GraphSnapshot GraphSnapshot::of(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare)
{
    GraphSnapshot s;
    s.rate = prepare.rate;
    s.baseDirectory = doc.baseDirectory();
    const QList<NodeId> ids = doc.nodeIds();
    s.nodes.reserve(size_t(ids.size()));
    for (NodeId id : ids) {
        const NodeRecord* r = doc.node(id);
        s.nodes.push_back({id, r->type, r->name, doc.typeOf(id), r->params, r->bypassed});
    }
    s.links.reserve(size_t(doc.links().size()));
    for (const Link& l : doc.links())
        s.links.push_back({l.fromNode, l.fromPort, l.toNode, l.toPort});
    if (probes)
        for (const ProbeEntry& e : probes->entries())
            s.taps.push_back({e.node, e.port, e.ring});
    return s;
}

bool GraphSnapshot::samePlanAs(const GraphSnapshot& o) const
{
    if (rate != o.rate || baseDirectory != o.baseDirectory || nodes.size() != o.nodes.size() || links != o.links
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
