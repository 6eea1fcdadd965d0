// GraphDocument's Replace With: which registered types can take a node's wires, and
// the swap in one undo step (graph_document.h, replaceNode).
#include "graph_document.h"

#include "document_commands.h"
#include "node_registry.h"

#include <vector>

namespace kg {

QString GraphDocument::replacementProblem(NodeId id, const NodeTypeInfo& type) const
{
    const NodeRecord* r = node(id);
    const NodeTypeInfo* own = typeOf(id);
    for (const Link& l : links_) {
        const bool in = l.toNode == id;
        if (!in && l.fromNode != id)
            continue;
        const QString& port = in ? l.toPort : l.fromPort;
        const std::vector<PortSpec>& ownPorts = in ? own->inputs : own->outputs;
        const std::vector<PortSpec>& newPorts = in ? type.inputs : type.outputs;
        const int a = in ? own->inputIndex(port) : own->outputIndex(port);
        const int b = in ? type.inputIndex(port) : type.outputIndex(port);
        const char* kind = in ? "input" : "output";
        if (a < 0)   // a hand-edited file's link to a port the type lacks: nothing to match
            return QStringLiteral("%1 is wired, but %2 (%3) has no %4 '%5'")
                .arg(describePort(id, port), r->name, r->type, QLatin1String(kind), port);
        if (b < 0)
            return QStringLiteral("%1 is wired, but %2 has no %3 '%4'")
                .arg(describePort(id, port), type.typeName, QLatin1String(kind), port);
        if (ownPorts[size_t(a)].type != newPorts[size_t(b)].type) {
            const TypeInfo* ai = TypeTable::instance().find(ownPorts[size_t(a)].type);
            const TypeInfo* bi = TypeTable::instance().find(newPorts[size_t(b)].type);
            return QStringLiteral("%1 is wired as %2, but %3's %4 '%5' is %6")
                .arg(describePort(id, port), ai ? ai->name : QStringLiteral("?"), type.typeName,
                     QLatin1String(kind), port, bi ? bi->name : QStringLiteral("?"));
        }
    }
    return {};
}

QStringList GraphDocument::replacementTypes(NodeId id) const
{
    QStringList out;
    const NodeRecord* r = node(id);
    if (!r || !typeOf(id))
        return out;
    for (const QString& name : registry_.typeNames()) {
        const NodeTypeInfo* t = registry_.find(name);
        if (name != r->type && t && replacementProblem(id, *t).isEmpty())
            out << name;
    }
    return out;
}

bool GraphDocument::replaceNode(NodeId id, const QString& newType, QString* error)
{
    auto fail = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    const NodeRecord* r = node(id);
    if (!r)
        return fail(QStringLiteral("node %1 does not exist").arg(id));
    if (!typeOf(id))
        return fail(QStringLiteral("cannot replace %1: its type '%2' is not registered (is its plugin loaded?), so its "
                                   "ports cannot be matched")
                        .arg(r->name, r->type));
    const NodeTypeInfo* t = registry_.find(newType);
    if (!t)
        return fail(QStringLiteral("cannot replace %1 with '%2': unknown node type").arg(r->name, newType));
    if (newType == r->type)
        return fail(QStringLiteral("cannot replace %1 with %2: it already is one").arg(r->name, newType));
    const QString problem = replacementProblem(id, *t);
    if (!problem.isEmpty())
        return fail(QStringLiteral("cannot replace %1 with %2: %3").arg(r->name, newType, problem));
    NodeRecord next;
    next.id = id;
    next.type = newType;
    next.name = r->name;
    next.typeVersion = t->version;
    next.bypassed = r->bypassed;
    for (auto it = r->params.begin(); it != r->params.end(); ++it)
        if (const ParamSpec* spec = t->param(it.key()))
            if (const auto canonical = checkParamValue(*spec, it.value(), nullptr))
                next.params[it.key()] = *canonical;
    pushCommand(new ReplaceNodeCommand(*this, next));
    return true;
}

} // namespace kg
