#include "graph_edit.h"

#include "nodes/io/output_files.h"

#include "run_error.h"

namespace kg::runs {

QList<NodeId> GraphEditor::nodesOfType(const QString& type) const
{
    QList<NodeId> ids;
    for (NodeId id : doc_.nodeIds())
        if (doc_.node(id)->type == type)
            ids << id;
    return ids;
}

QString GraphEditor::name(NodeId id) const
{
    const NodeRecord* r = doc_.node(id);
    return r ? r->name : QStringLiteral("#%1").arg(id);
}

NodeId GraphEditor::single(const QString& type, const QString& wanted, const QString& option) const
{
    if (!wanted.isEmpty()) {
        const NodeId id = doc_.findNode(wanted);
        if (id == kInvalidNode)
            throw RunError{QStringLiteral("%1: no node named '%2'").arg(path_, wanted)};
        if (doc_.node(id)->type != type)
            throw RunError{QStringLiteral("%1: node '%2' is a %3, not a %4").arg(path_, wanted, doc_.node(id)->type, type)};
        return id;
    }
    const QList<NodeId> ids = nodesOfType(type);
    if (ids.isEmpty())
        throw RunError{QStringLiteral("%1: the graph has no %2 node").arg(path_, type)};
    if (ids.size() > 1) {
        QStringList names;
        for (NodeId id : ids)
            names << name(id);
        throw RunError{QStringLiteral("%1: the graph has several %2 nodes (%3)%4")
                           .arg(path_, type, names.join(", "),
                                option.isEmpty() ? QString() : QStringLiteral("; pick one with %1").arg(option))};
    }
    return ids.first();
}

std::optional<Link> GraphEditor::driver(NodeId node, const QString& port) const
{
    for (const Link& l : doc_.links())
        if (l.toNode == node && l.toPort == port)
            return l;
    return std::nullopt;
}

void GraphEditor::setParam(NodeId id, const QString& param, const QVariant& value)
{
    QString why;
    if (!doc_.setParam(id, param, value, &why))
        throw RunError{QStringLiteral("%1: %2.%3: %4").arg(path_, name(id), param, why)};
}

NodeId GraphEditor::add(const QString& type, const QString& wanted)
{
    QString why;
    const NodeId id = doc_.addNode(type, doc_.findNode(wanted) == kInvalidNode ? wanted : doc_.uniqueName(wanted), &why);
    if (id == kInvalidNode)
        throw RunError{QStringLiteral("%1: cannot add a %2 node: %3").arg(path_, type, why)};
    return id;
}

void GraphEditor::disconnect(NodeId node, const QString& port)
{
    if (const std::optional<Link> l = driver(node, port))
        doc_.disconnectPorts(*l);
}

void GraphEditor::connect(NodeId fromNode, const QString& fromPort, NodeId toNode, const QString& toPort)
{
    disconnect(toNode, toPort);
    const LinkCheck c = doc_.connectPorts(Link{fromNode, fromPort, toNode, toPort});
    if (!c.ok())
        throw RunError{QStringLiteral("%1: %2").arg(path_, c.message)};
}

void GraphEditor::applySets(const QStringList& sets)
{
    for (const QString& s : sets) {
        const qsizetype eq = s.indexOf('=');
        if (eq < 0)
            throw RunError{QStringLiteral("--set '%1': expected NODE.PARAM=VALUE").arg(s)};
        const auto [nodeName, param] = splitDotted(s.left(eq), "--set NODE.PARAM=VALUE");
        const NodeId id = doc_.findNode(nodeName);
        if (id == kInvalidNode)
            throw RunError{QStringLiteral("--set '%1': the graph has no node named '%2'").arg(s, nodeName)};
        QString why;
        if (!doc_.setParam(id, param, s.mid(eq + 1), &why))
            throw RunError{QStringLiteral("--set '%1': %2").arg(s, why)};
        // A file named on the command line is the user's own choice: a writer may
        // replace it (nodes/io/output_files.h).
        const NodeTypeInfo* t = doc_.typeOf(id);
        if (const ParamSpec* spec = t ? t->param(param) : nullptr; spec && spec->isFilePath)
            nodes::allowOverwriting(resolveFilePath(doc_.paramValue(id, param).toString(), doc_.baseDirectory()));
    }
}

std::pair<QString, QString> splitDotted(const QString& text, const QString& what)
{
    const qsizetype dot = text.indexOf('.');
    if (dot <= 0 || dot == text.size() - 1)
        throw RunError{QStringLiteral("'%1' is not of the form %2").arg(text, what)};
    return {text.left(dot), text.mid(dot + 1)};
}

} // namespace kg::runs
