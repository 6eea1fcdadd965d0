// GraphScene's subnetworks (graph_scene.h): the collapsed items at the root, the
// level shown, where each wire ends on that level, and the edits the canvas offers.
#include "graph_scene.h"

#include "comment_item.h"
#include "subnet_item.h"
#include "wire_item.h"

#include "graph/subnetwork_commands.h"

#include <QFontMetricsF>
#include <QGraphicsSimpleTextItem>

#include <map>

#include <cmath>

namespace kg::ui {
namespace {

constexpr double kStubLength = 70.0;   // a boundary wire's stub inside a subnetwork
constexpr double kStubSpacing = 14.0;  // between the stubs of one output (a label's line)

QList<PortDecl> declsOf(const GraphDocument& doc, const QList<ProbeRef>& sources)
{
    QList<PortDecl> out;
    for (const ProbeRef& s : sources) {
        PortDecl d{doc.describePort(s.node, s.port), {}, {}};
        if (const NodeTypeInfo* t = doc.typeOf(s.node))
            if (const int i = t->outputIndex(s.port); i >= 0) {
                d.typeName = valueTypeName(t->outputs[size_t(i)].type);
                d.description = t->outputs[size_t(i)].description;
            }
        out.append(d);
    }
    return out;
}

QSet<NodeId> memberSet(const LayoutSubnetwork& s) { return QSet<NodeId>(s.members.begin(), s.members.end()); }

} // namespace

void GraphScene::connectSubnetworks()
{
    auto refresh = [this] { refreshSubnetworks(); };
    auto refreshIfAny = [this] {
        if (!doc_.subnetworks().isEmpty())
            refreshSubnetworks();   // the crossing ports and their labels follow wiring and names
    };
    QObject::connect(&doc_, &GraphDocument::subnetworkAdded, this, refresh);
    QObject::connect(&doc_, &GraphDocument::subnetworkChanged, this, refresh);
    QObject::connect(&doc_, &GraphDocument::subnetworkRemoved, this, refresh);
    QObject::connect(&doc_, &GraphDocument::linkAdded, this, refreshIfAny);
    QObject::connect(&doc_, &GraphDocument::linkRemoved, this, refreshIfAny);
    QObject::connect(&doc_, &GraphDocument::nodeRenamed, this, refreshIfAny);
    QObject::connect(&doc_, &GraphDocument::nodeAdded, this, [this](NodeId id) {
        if (NodeItem* item = nodeItem(id))
            item->setVisible(doc_.subnetworkOf(id) == current_);
    });
    QObject::connect(&doc_, &GraphDocument::commentAdded, this, [this] { applyLevel(); });
    QObject::connect(&doc_, &GraphDocument::commentChanged, this, [this] { applyLevel(); });
    QObject::connect(&doc_, &GraphDocument::commentRemoved, this, [this] { applyLevel(); });
    QObject::connect(&doc_, &GraphDocument::documentReset, this, [this] {
        if (current_ != 0) {
            current_ = 0;
            applyLevel();
            emit currentSubnetworkChanged(0);
        }
    });
}

SubnetItem* GraphScene::subnetItem(int id) const
{
    const auto it = subnets_.find(id);
    return it == subnets_.end() ? nullptr : it->second;
}

QList<int> GraphScene::selectedSubnetworks() const
{
    QList<int> out;
    for (const auto& [id, item] : subnets_)
        if (item->isSelected())
            out.append(id);
    return out;
}

void GraphScene::refreshSubnetworks()
{
    const QList<int> selected = selectedSubnetworks();
    // Out of the table before they go: deleting a selected item changes the scene's
    // selection, and whoever hears that (the view's actions) reads the table, which
    // must not hold a half-destroyed item (a crash on undo of a collapse).
    std::map<int, SubnetItem*> old;
    old.swap(subnets_);
    for (auto& [id, item] : old)
        delete item;
    for (const LayoutSubnetwork& s : doc_.subnetworks()) {
        SubnetworkPorts ports = subnetworkPorts(doc_, memberSet(s));
        NodeGeometry g = SubnetItem::layout(s.name, int(s.members.size()), declsOf(doc_, ports.inputs),
                                            declsOf(doc_, ports.outputs));
        auto* item = new SubnetItem(s.id, s.name, int(s.members.size()), std::move(ports), std::move(g));
        item->setPos(s.position);
        subnets_[s.id] = item;
        addItem(item);
        item->setSelected(selected.contains(s.id));
    }
    if (current_ != 0 && !doc_.subnetwork(current_)) {
        current_ = 0;   // the one shown is gone (exploded, its last member removed, undone)
        applyLevel();
        emit currentSubnetworkChanged(0);
        return;
    }
    applyLevel();
}

void GraphScene::applyLevel()
{
    for (auto& [id, item] : nodes_) {
        const bool shown = doc_.subnetworkOf(id) == current_;
        if (!shown)
            item->setSelected(false);
        item->setVisible(shown);
    }
    for (auto& [id, item] : subnets_) {
        if (current_ != 0)
            item->setSelected(false);
        item->setVisible(current_ == 0);
    }
    for (CommentItem* c : comments_) {
        if (current_ != 0)
            c->setSelected(false);
        c->setVisible(current_ == 0);
    }
    for (auto& [key, wire] : wires_)
        placeWire(wire);
}

void GraphScene::placeWire(WireItem* wire)
{
    const Link& l = wire->link();
    NodeItem* from = nodeItem(l.fromNode);
    NodeItem* to = nodeItem(l.toNode);
    if (!from || !to)
        return;
    QPointF a = from->portScenePos(PortSide::Output, l.fromPort);
    QPointF b = to->portScenePos(PortSide::Input, l.toPort);
    const int fromNet = doc_.subnetworkOf(l.fromNode);
    const int toNet = doc_.subnetworkOf(l.toNode);
    QString stub;        // the label of a boundary stub; empty: none
    bool stubIn = false; // the stub is the wire's source end
    bool shown = true;
    if (current_ == 0) {
        shown = fromNet == 0 || fromNet != toNet;   // wires inside one subnetwork are hidden
        if (SubnetItem* s = fromNet ? subnetItem(fromNet) : nullptr)
            a = s->outputScenePos({l.fromNode, l.fromPort});
        if (SubnetItem* s = toNet ? subnetItem(toNet) : nullptr)
            b = s->inputScenePos({l.fromNode, l.fromPort});
    } else if (fromNet != current_ && toNet != current_) {
        shown = false;
    } else if (fromNet != current_) {
        a = b - QPointF(kStubLength, 0);
        stub = doc_.describePort(l.fromNode, l.fromPort);
        stubIn = true;
    } else if (toNet != current_) {
        // An output feeding several ports outside: one stub each, fanned out below
        // one another so their labels do not print over each other.
        int k = 0;
        for (const Link& other : doc_.links()) {
            if (other == l)
                break;
            if (other.fromNode == l.fromNode && other.fromPort == l.fromPort && doc_.subnetworkOf(other.toNode) != current_)
                ++k;
        }
        b = a + QPointF(kStubLength, k * kStubSpacing);
        stub = doc_.describePort(l.toNode, l.toPort);
    }
    QGraphicsSimpleTextItem* label = nullptr;
    for (QGraphicsItem* child : wire->childItems())
        label = qgraphicsitem_cast<QGraphicsSimpleTextItem*>(child);
    if (stub.isEmpty()) {
        delete label;
    } else {
        if (!label) {
            label = new QGraphicsSimpleTextItem(wire);
            label->setFont(NodeGeometry::labelFont());
            label->setBrush(QColor(0xa8, 0xab, 0xb3));
        }
        label->setText(stub);
        const QRectF r = label->boundingRect();
        const QPointF at = stubIn ? a - QPointF(r.width() + 6, r.height() / 2) : b + QPointF(6, -r.height() / 2);
        label->setPos(wire->mapFromScene(at));
    }
    if (wire->isSelected() && !shown)
        wire->setSelected(false);
    wire->setVisible(shown);
    if (shown)
        wire->setEnds(a, b);
}

bool GraphScene::enterSubnetwork(int id)
{
    if (!doc_.subnetwork(id) || current_ == id)
        return false;
    current_ = id;
    clearSelection();
    applyLevel();
    emit currentSubnetworkChanged(id);
    return true;
}

void GraphScene::leaveSubnetwork()
{
    if (current_ == 0)
        return;
    const int was = current_;
    current_ = 0;
    clearSelection();
    applyLevel();
    if (SubnetItem* item = subnetItem(was))
        item->setSelected(true);   // where the user was, as a DCC selects the subnet on leaving
    emit currentSubnetworkChanged(0);
}

int GraphScene::collapseSelection(const QString& name)
{
    const QList<NodeId> nodes = selectedNodes();
    const QRectF box = nodesRect(nodes);
    if (current_ != 0) {
        showMessage(QStringLiteral("Subnetworks do not nest: leave this one (U) and collapse nodes at the root"),
                    box.isNull() ? sceneRect().center() : box.topLeft());
        return 0;
    }
    if (!selectedSubnetworks().isEmpty()) {
        showMessage(QStringLiteral("A subnetwork is selected: subnetworks do not nest; explode it first"),
                    subnetItem(selectedSubnetworks().first())->scenePos());
        return 0;
    }
    if (nodes.isEmpty())
        return 0;
    const QSet<NodeId> set(nodes.begin(), nodes.end());
    const SubnetworkPorts ports = subnetworkPorts(doc_, set);
    const NodeGeometry g = SubnetItem::layout(name.isEmpty() ? QStringLiteral("Subnetwork %1").arg(doc_.nextSubnetworkId()) : name,
                                              int(nodes.size()), declsOf(doc_, ports.inputs), declsOf(doc_, ports.outputs));
    const QPointF centre = box.center() - QPointF(g.size.width() / 2, g.size.height() / 2);
    const QPointF at(std::round(centre.x() / 10) * 10, std::round(centre.y() / 10) * 10);
    // Members placed by the scene keep where they are drawn: their places go in the
    // same undo step, so entering shows them where they were.
    QHash<NodeId, QPointF> unplaced;
    for (NodeId id : nodes)
        if (!doc_.hasPosition(id))
            unplaced.insert(id, nodeItem(id)->pos());
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Collapse %1 node(s) into a subnetwork").arg(nodes.size()));
    if (!unplaced.isEmpty())
        doc_.moveNodes(unplaced);
    QString why;
    const int id = collapseIntoSubnetwork(doc_, nodes, name, at, &why);
    if (!id) {
        showMessage(why, box.topLeft());
        return 0;
    }
    clearSelection();
    if (SubnetItem* item = subnetItem(id))
        item->setSelected(true);
    return id;
}

bool GraphScene::explodeSelection()
{
    const QList<int> ids = selectedSubnetworks();
    if (ids.isEmpty())
        return false;
    QList<NodeId> members;
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Explode %1 subnetwork(s)").arg(ids.size()));
    for (int id : ids) {
        members += doc_.subnetwork(id)->members;
        explodeSubnetwork(doc_, id);
    }
    selectNodes(members);
    return true;
}

void GraphScene::joinCurrentSubnetwork(const QList<NodeId>& ids)
{
    if (current_ != 0 && !ids.isEmpty())
        addToSubnetwork(doc_, current_, ids);
}

void GraphScene::subnetItemMoved(SubnetItem* item)
{
    for (auto& [key, wire] : wires_) {
        const int a = doc_.subnetworkOf(std::get<0>(key)), b = doc_.subnetworkOf(std::get<2>(key));
        if (a == item->id() || b == item->id())
            placeWire(wire);
    }
}

void GraphScene::commitSubnetMoves()
{
    // Read every moved one first: each command rebuilds the items.
    QList<std::pair<int, QPointF>> moved;
    for (const auto& [id, item] : subnets_)
        if (item->isSelected() && doc_.subnetwork(id) && doc_.subnetwork(id)->position != item->pos())
            moved.append({id, item->pos()});
    if (moved.size() == 1) {
        moveSubnetwork(doc_, moved.first().first, moved.first().second);
        return;
    }
    if (moved.isEmpty())
        return;
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Move %1 subnetworks").arg(moved.size()));
    for (const auto& [id, pos] : moved)
        moveSubnetwork(doc_, id, pos);
}

} // namespace kg::ui
