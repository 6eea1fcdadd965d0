// The engine's entry points that take a GraphDocument (graph_snapshot.h, compiler.h):
// declared with the engine, defined here with the document, in kg_model, so the
// engine a plugin links (kg_graph) needs neither the document nor QtGui.
#include "compiler.h"
#include "graph_document.h"
#include "graph_snapshot.h"

#include <algorithm>

namespace kg {

GraphSnapshot GraphSnapshot::of(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare)
{
    GraphSnapshot s;
    s.rate = prepare.rate;
    s.baseDirectory = doc.baseDirectory();
    s.sport = doc.sport();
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

CompileResult Compiler::compile(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare)
{
    return compile(GraphSnapshot::of(doc, probes, prepare));
}

CompileResult Compiler::compileIfChanged(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare)
{
    return compileIfChanged(GraphSnapshot::of(doc, probes, prepare));
}

} // namespace kg
