#include "graph_fragment.h"

#include "document_commands.h"
#include "graph_file.h"

#include <QHash>
#include <QJsonArray>
#include <QRegularExpression>
#include <QSet>

namespace kg {

QJsonObject graphFragmentToJson(const GraphDocument& doc, const QList<NodeId>& nodes)
{
    return graphToJsonObject(doc, nodes, GraphParts::NodesOnly);
}

QList<NodeId> pasteGraphFragment(GraphDocument& doc, const QJsonObject& fragment, QPointF offset, QString* error)
{
    // Read (and check) the fragment exactly as a graph file is read, into a scratch
    // document on the same registry: ids, names, types, upgrades, parameters, links.
    GraphDocument scratch(doc.registry());
    scratch.setBaseDirectory(doc.baseDirectory());
    GraphReadOptions options;
    options.refuseUnknownTypes = true;   // a pasted node must be able to run
    const GraphLoadResult read = loadGraphFromObject(fragment, QStringLiteral("fragment"), scratch, options);
    if (!read.ok) {
        if (error)
            *error = read.errorText();
        return {};
    }
    // The fragment's node order (the loader checked every id).
    QList<NodeId> order;
    for (const QJsonValue& n : fragment.value("nodes").toArray())
        order << n.toObject().value("id").toInt();
    if (order.isEmpty())
        return {};

    static const QRegularExpression trailingDigits(QStringLiteral("[0-9]+$"));
    QHash<NodeId, NodeId> newId;
    QList<NodeRecord> records;
    QHash<NodeId, QPointF> positions;
    QSet<QString> taken;   // names given to earlier nodes of this paste
    NodeId next = doc.nextId();
    for (NodeId old : order) {
        NodeRecord r = *scratch.node(old);
        r.id = next++;
        newId[old] = r.id;
        if (doc.findNode(r.name) != kInvalidNode || taken.contains(r.name)) {
            QString stem = r.name;
            stem.remove(trailingDigits);
            r.name = doc.uniqueName(stem.isEmpty() ? r.type.section('.', -1) : stem, taken);
        }
        taken.insert(r.name);
        if (scratch.hasPosition(old))
            positions[r.id] = scratch.position(old) + offset;
        records << r;
    }
    QList<Link> links;
    for (const Link& l : scratch.links())
        links << Link{newId.value(l.fromNode), l.fromPort, newId.value(l.toNode), l.toPort};
    doc.pushCommand(new PasteNodesCommand(doc, records, links, positions));
    QList<NodeId> ids;
    for (const NodeRecord& r : records)
        ids << r.id;
    return ids;
}

} // namespace kg
