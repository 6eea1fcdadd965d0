#include "document_commands.h"

#include "node_registry.h"

namespace kg {

AddNodeCommand::AddNodeCommand(GraphDocument& doc, NodeRecord record)
    : doc_(doc), record_(std::move(record))
{
    setText(QStringLiteral("Add %1").arg(record_.name));
}

void AddNodeCommand::redo() { doc_.applyInsertNode(record_); }
void AddNodeCommand::undo() { doc_.applyRemoveNode(record_.id); }

RemoveNodeCommand::RemoveNodeCommand(GraphDocument& doc, NodeId id) : doc_(doc)
{
    record_ = *doc.node(id);
    for (int i = 0; i < doc.links().size(); ++i)
        if (doc.links()[i].fromNode == id || doc.links()[i].toNode == id)
            links_.append({i, doc.links()[i]});
    if (doc.hasPosition(id))
        position_ = doc.position(id);
    for (int i = 0; i < doc.probes().size(); ++i)
        if (doc.probes()[i].node == id)
            probes_.append({i, doc.probes()[i]});
    for (int i = 0; i < doc.subnetworks().size(); ++i)
        if (doc.subnetworks()[i].members.contains(id))
            subnet_ = std::make_pair(i, doc.subnetworks()[i]);
    setText(QStringLiteral("Remove %1").arg(record_.name));
}

void RemoveNodeCommand::redo()
{
    for (const auto& entry : links_)
        doc_.applyRemoveLink(entry.second);
    for (const auto& entry : probes_)
        doc_.applyRemoveProbe(entry.second);
    if (subnet_) {
        LayoutSubnetwork left = subnet_->second;
        left.members.removeOne(record_.id);
        if (left.members.isEmpty())
            doc_.applyRemoveSubnetwork(left.id);
        else
            doc_.applySetSubnetwork(left);
    }
    doc_.applyRemoveNode(record_.id);   // drops the position
}

void RemoveNodeCommand::undo()
{
    doc_.applyInsertNode(record_);
    if (position_)
        doc_.applySetPosition(record_.id, position_);
    if (subnet_) {
        if (doc_.subnetwork(subnet_->second.id))
            doc_.applySetSubnetwork(subnet_->second);
        else
            doc_.applyInsertSubnetwork(subnet_->second, subnet_->first);
    }
    // Ascending indices: each lands where it was once the earlier ones are back, so
    // an undone removal saves the same file as before it.
    for (const auto& [index, link] : links_)
        doc_.applyInsertLink(link, index);
    for (const auto& [index, probe] : probes_)
        doc_.applyInsertProbe(probe, index);
}

ReplaceNodeCommand::ReplaceNodeCommand(GraphDocument& doc, NodeRecord replacement)
    : doc_(doc), new_(std::move(replacement))
{
    old_ = *doc.node(new_.id);
    const NodeId id = old_.id;
    for (int i = 0; i < doc.links().size(); ++i)
        if (doc.links()[i].fromNode == id || doc.links()[i].toNode == id)
            links_.append({i, doc.links()[i]});
    if (doc.hasPosition(id))
        position_ = doc.position(id);
    // A probe stays when the new type has an output of its name and value type. Its
    // index after redo: its place among the probes that remain.
    const NodeTypeInfo* from = doc.registry().find(old_.type);
    const NodeTypeInfo* to = doc.registry().find(new_.type);
    int dropped = 0;
    for (int i = 0; i < doc.probes().size(); ++i) {
        const ProbeRef& p = doc.probes()[i];
        if (p.node != id)
            continue;
        oldProbes_.append({i, p});
        const int a = from ? from->outputIndex(p.port) : -1;
        const int b = to ? to->outputIndex(p.port) : -1;
        if (a >= 0 && b >= 0 && from->outputs[size_t(a)].type == to->outputs[size_t(b)].type)
            newProbes_.append({i - dropped, p});
        else
            ++dropped;
    }
    setText(QStringLiteral("Replace %1 with %2").arg(old_.name, new_.type));
}

void ReplaceNodeCommand::install(const NodeRecord& record, const QList<std::pair<int, ProbeRef>>& probes)
{
    const NodeId id = record.id;
    for (const auto& entry : links_)
        doc_.applyRemoveLink(entry.second);
    QList<ProbeRef> current;
    for (const ProbeRef& p : doc_.probes())
        if (p.node == id)
            current << p;
    for (const ProbeRef& p : current)
        doc_.applyRemoveProbe(p);
    doc_.applyRemoveNode(id);   // drops the position
    doc_.applyInsertNode(record);
    if (position_)
        doc_.applySetPosition(id, position_);
    // Ascending indices: each lands where it was once the earlier ones are back.
    for (const auto& [index, link] : links_)
        doc_.applyInsertLink(link, index);
    for (const auto& [index, probe] : probes)
        doc_.applyInsertProbe(probe, index);
}

PasteNodesCommand::PasteNodesCommand(GraphDocument& doc, QList<NodeRecord> nodes, QList<Link> links,
                                     QHash<NodeId, QPointF> positions)
    : doc_(doc), nodes_(std::move(nodes)), links_(std::move(links)), positions_(std::move(positions))
{
    setText(nodes_.size() == 1 ? QStringLiteral("Paste 1 node") : QStringLiteral("Paste %1 nodes").arg(nodes_.size()));
}

void PasteNodesCommand::redo()
{
    for (const NodeRecord& r : nodes_) {
        doc_.applyInsertNode(r);
        if (positions_.contains(r.id))
            doc_.applySetPosition(r.id, positions_.value(r.id));
    }
    for (const Link& l : links_)
        doc_.applyInsertLink(l);
}

void PasteNodesCommand::undo()
{
    for (auto it = links_.rbegin(); it != links_.rend(); ++it)
        doc_.applyRemoveLink(*it);
    for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it)
        doc_.applyRemoveNode(it->id);   // drops the position
}

ConnectCommand::ConnectCommand(GraphDocument& doc, Link link) : doc_(doc), link_(std::move(link))
{
    setText(QStringLiteral("Connect %1 to %2")
                .arg(doc.describePort(link_.fromNode, link_.fromPort), doc.describePort(link_.toNode, link_.toPort)));
}

DisconnectCommand::DisconnectCommand(GraphDocument& doc, Link link)
    : doc_(doc), link_(std::move(link)), index_(int(doc.links().indexOf(link_)))
{
    setText(QStringLiteral("Disconnect %1 from %2")
                .arg(doc.describePort(link_.fromNode, link_.fromPort), doc.describePort(link_.toNode, link_.toPort)));
}

SetParamCommand::SetParamCommand(GraphDocument& doc, NodeId id, QString param, QVariant newValue)
    : doc_(doc), id_(id), param_(std::move(param)), new_(std::move(newValue))
{
    old_ = doc.node(id)->params.value(param_);
    setText(QStringLiteral("Set %1.%2").arg(doc.node(id)->name, param_));
}

RenameNodeCommand::RenameNodeCommand(GraphDocument& doc, NodeId id, QString name)
    : doc_(doc), id_(id), old_(doc.node(id)->name), new_(std::move(name))
{
    setText(QStringLiteral("Rename %1 to %2").arg(old_, new_));
}

SetBypassCommand::SetBypassCommand(GraphDocument& doc, NodeId id, bool bypassed)
    : doc_(doc), id_(id), bypassed_(bypassed)
{
    setText(QStringLiteral("%1 %2").arg(bypassed ? QStringLiteral("Bypass") : QStringLiteral("Enable"), doc.node(id)->name));
}

SetRateCommand::SetRateCommand(GraphDocument& doc, double hz) : doc_(doc), old_(doc.hasRate() ? doc.rate() : 0.0), new_(hz)
{
    setText(QStringLiteral("Graph rate %1 Hz").arg(hz, 0, 'g', 6));
}

SetSportCommand::SetSportCommand(GraphDocument& doc, QString sport) : doc_(doc), old_(doc.sport()), new_(std::move(sport))
{
    setText(new_.isEmpty() ? QStringLiteral("Graph sport none") : QStringLiteral("Graph sport %1").arg(new_));
}

MoveNodesCommand::MoveNodesCommand(GraphDocument& doc, QHash<NodeId, QPointF> positions)
    : doc_(doc), new_(std::move(positions))
{
    for (auto it = new_.begin(); it != new_.end(); ++it)
        old_[it.key()] = doc.hasPosition(it.key()) ? std::optional(doc.position(it.key())) : std::nullopt;
    setText(new_.size() == 1 ? QStringLiteral("Move %1").arg(doc.node(new_.begin().key())->name)
                             : QStringLiteral("Move %1 nodes").arg(new_.size()));
}

void MoveNodesCommand::redo()
{
    for (auto it = new_.begin(); it != new_.end(); ++it)
        doc_.applySetPosition(it.key(), it.value());
}

void MoveNodesCommand::undo()
{
    for (auto it = old_.begin(); it != old_.end(); ++it)
        doc_.applySetPosition(it.key(), it.value());
}

AddCommentCommand::AddCommentCommand(GraphDocument& doc, LayoutComment comment)
    : doc_(doc), index_(int(doc.comments().size())), comment_(std::move(comment))
{
    setText(QStringLiteral("Add comment"));
}

SetCommentCommand::SetCommentCommand(GraphDocument& doc, int index, LayoutComment comment)
    : doc_(doc), index_(index), old_(doc.comments().at(index)), new_(std::move(comment))
{
    setText(QStringLiteral("Edit comment"));
}

RemoveCommentCommand::RemoveCommentCommand(GraphDocument& doc, int index)
    : doc_(doc), index_(index), comment_(doc.comments().at(index))
{
    setText(QStringLiteral("Remove comment"));
}

AddProbeCommand::AddProbeCommand(GraphDocument& doc, ProbeRef probe) : doc_(doc), probe_(std::move(probe))
{
    setText(QStringLiteral("Probe %1").arg(doc.describePort(probe_.node, probe_.port)));
}

RemoveProbeCommand::RemoveProbeCommand(GraphDocument& doc, ProbeRef probe)
    : doc_(doc), probe_(std::move(probe)), index_(int(doc.probes().indexOf(probe_)))
{
    setText(QStringLiteral("Remove probe %1").arg(doc.describePort(probe_.node, probe_.port)));
}

} // namespace kg
