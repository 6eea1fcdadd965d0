#include "subnetwork_commands.h"

#include <algorithm>

namespace kg {

int collapseIntoSubnetwork(GraphDocument& doc, const QList<NodeId>& nodes, const QString& name,
                           const QPointF& position, QString* error)
{
    auto fail = [error](const QString& why) {
        if (error)
            *error = why;
        return 0;
    };
    QList<NodeId> members;
    for (NodeId id : nodes)
        if (!members.contains(id))
            members.append(id);
    std::sort(members.begin(), members.end());
    if (members.isEmpty())
        return fail(QStringLiteral("select the nodes to collapse into a subnetwork"));
    for (NodeId id : members) {
        const NodeRecord* r = doc.node(id);
        if (!r)
            return fail(QStringLiteral("no node with id %1").arg(id));
        if (const int in = doc.subnetworkOf(id))
            return fail(QStringLiteral("%1 is already in subnetwork '%2' (subnetworks do not nest)")
                            .arg(r->name, doc.subnetwork(in)->name));
    }
    LayoutSubnetwork s;
    s.id = doc.nextSubnetworkId();
    s.name = name.trimmed().isEmpty() ? QStringLiteral("Subnetwork %1").arg(s.id) : name.trimmed();
    s.members = members;
    s.position = position;
    doc.pushCommand(new InsertSubnetworkCommand(doc, s));
    return s.id;
}

bool explodeSubnetwork(GraphDocument& doc, int id)
{
    if (!doc.subnetwork(id))
        return false;
    doc.pushCommand(new RemoveSubnetworkCommand(doc, id));
    return true;
}

bool renameSubnetwork(GraphDocument& doc, int id, const QString& name)
{
    const LayoutSubnetwork* s = doc.subnetwork(id);
    if (!s || name.trimmed().isEmpty() || s->name == name.trimmed())
        return false;
    LayoutSubnetwork changed = *s;
    changed.name = name.trimmed();
    doc.pushCommand(new SetSubnetworkCommand(doc, changed, false));
    return true;
}

bool moveSubnetwork(GraphDocument& doc, int id, const QPointF& position)
{
    const LayoutSubnetwork* s = doc.subnetwork(id);
    if (!s || s->position == position)
        return false;
    LayoutSubnetwork changed = *s;
    changed.position = position;
    doc.pushCommand(new SetSubnetworkCommand(doc, changed, true));
    return true;
}

bool addToSubnetwork(GraphDocument& doc, int id, const QList<NodeId>& nodes)
{
    const LayoutSubnetwork* s = doc.subnetwork(id);
    if (!s || nodes.isEmpty())
        return false;
    LayoutSubnetwork changed = *s;
    for (NodeId n : nodes) {
        if (!doc.node(n) || doc.subnetworkOf(n) != 0)
            return false;
        if (!changed.members.contains(n))
            changed.members.append(n);
    }
    std::sort(changed.members.begin(), changed.members.end());
    doc.pushCommand(new SetSubnetworkCommand(doc, changed, false));
    return true;
}

InsertSubnetworkCommand::InsertSubnetworkCommand(GraphDocument& doc, LayoutSubnetwork subnet)
    : doc_(doc), subnet_(std::move(subnet))
{
    setText(QStringLiteral("Collapse %1 node(s) into %2").arg(subnet_.members.size()).arg(subnet_.name));
}

RemoveSubnetworkCommand::RemoveSubnetworkCommand(GraphDocument& doc, int id) : doc_(doc)
{
    for (int i = 0; i < doc.subnetworks().size(); ++i)
        if (doc.subnetworks()[i].id == id) {
            index_ = i;
            subnet_ = doc.subnetworks()[i];
        }
    setText(QStringLiteral("Explode %1").arg(subnet_.name));
}

SetSubnetworkCommand::SetSubnetworkCommand(GraphDocument& doc, LayoutSubnetwork subnet, bool isMove)
    : doc_(doc), old_(*doc.subnetwork(subnet.id)), new_(std::move(subnet)), move_(isMove)
{
    setText(isMove                      ? QStringLiteral("Move %1").arg(old_.name)
            : old_.name != new_.name ? QStringLiteral("Rename %1 to %2").arg(old_.name, new_.name)
                                     : QStringLiteral("Add to %1").arg(new_.name));
}

} // namespace kg
