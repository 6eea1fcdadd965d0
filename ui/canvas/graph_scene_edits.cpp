// GraphScene's edits: adding, connecting, deleting, bypassing and commenting from
// the canvas, and the wire drags that end in a connection. Each is one undo step on
// the document (a gesture, GraphDocument::Gesture, where it is several edits); a refusal is shown as a
// message where the user is looking and changes nothing. See graph_scene.h.
#include "graph_scene.h"

#include "comment_item.h"
#include "type_colors.h"
#include "wire_item.h"

#include "graph/file_paths.h"
#include "graph/node_registry.h"

#include <QDir>
#include <QFileInfo>

namespace kg::ui {

// ---- edits ----------------------------------------------------------------------------

NodeId GraphScene::addNodeAt(const QString& type, const QPointF& scenePos, QString* error)
{
    const NodeTypeInfo* info = doc_.registry().find(type);
    if (!info) {
        const QString why = QStringLiteral("unknown node type %1").arg(type);
        showMessage(why, scenePos);
        if (error)
            *error = why;
        return kInvalidNode;
    }
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Add %1").arg(info->displayName));
    const NodeId id = doc_.addNode(type, {}, error);   // cannot fail: known type, generated name
    doc_.moveNodes({{id, scenePos}});
    applyShippedFiles(id);
    joinCurrentSubnetwork({id});
    selectNodes({id});
    return id;
}

NodeId GraphScene::addNodeConnected(const QString& type, const QPointF& scenePos, const PortRef& pending)
{
    const QString wanted = portTypeName(pending);
    const NodeTypeInfo* info = doc_.registry().find(type);
    if (!info || !pending.valid())
        return addNodeAt(type, scenePos);
    QString port;
    const auto& ports = pending.side == PortSide::Output ? info->inputs : info->outputs;
    for (const PortSpec& p : ports)
        if (valueTypeName(p.type) == wanted) {
            port = p.name;
            break;
        }
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Add %1 and connect").arg(info->displayName));
    QString why;
    const NodeId id = doc_.addNode(type, {}, &why);   // cannot fail: known type, generated name
    doc_.moveNodes({{id, scenePos}});
    applyShippedFiles(id);
    joinCurrentSubnetwork({id});
    if (!port.isEmpty()) {
        const Link link = pending.side == PortSide::Output ? Link{pending.node, pending.port, id, port}
                                                           : Link{id, port, pending.node, pending.port};
        const LinkCheck c = doc_.connectPorts(link);
        if (!c.ok())
            why = c.message;
    }
    if (!why.isEmpty())
        showMessage(why, scenePos);   // the node stays; the wire was refused
    selectNodes({id});
    return id;
}

QStringList GraphScene::applyShippedFiles(NodeId id)
{
    QStringList set;
    const NodeTypeInfo* type = doc_.typeOf(id);
    if (!type || shippedDataDir_.isEmpty())
        return set;
    for (const ParamSpec& spec : type->params) {
        if (spec.shippedFile.isEmpty() || !doc_.paramValue(id, spec.name).toString().isEmpty())
            continue;
        const QString file = QDir(shippedDataDir_).absoluteFilePath(spec.shippedFile);
        if (!QFileInfo::exists(file))
            continue;
        const QString value = storedFilePath(file, doc_.baseDirectory());
        if (doc_.setParam(id, spec.name, value))
            set << QStringLiteral("%1 = %2").arg(spec.name, value);
    }
    return set;
}

bool GraphScene::replaceNode(NodeId id, const QString& type, QString* error)
{
    const NodeRecord* before = doc_.node(id);
    const NodeTypeInfo* info = doc_.registry().find(type);
    if (!before || !info) {
        if (error)
            *error = QStringLiteral("cannot replace: no such node or type %1").arg(type);
        return false;
    }
    const QString name = before->name, oldType = before->type;
    QStringList shipped;
    {
        GraphDocument::Gesture gesture(doc_, QStringLiteral("Replace %1 with %2").arg(name, info->displayName));
        if (!doc_.replaceNode(id, type, error))
            return false;
        shipped = applyShippedFiles(id);
    }
    selectNodes({id});
    QString text = QStringLiteral("replaced %1 (%2) with %3").arg(name, oldType, type);
    if (!shipped.isEmpty())
        text += QStringLiteral(": ") + shipped.join(QStringLiteral(", "));
    if (NodeItem* item = nodeItem(id))
        showMessage(text, item->scenePos());
    else
        emit messageShown(text);
    return true;
}

bool GraphScene::deleteSelection()
{
    QList<NodeId> nodes = selectedNodes();
    for (int s : selectedSubnetworks())   // a collapsed subnetwork goes with its members
        nodes += doc_.subnetwork(s)->members;
    const QList<Link> links = selectedLinks();
    QList<int> comments = selectedComments();
    if (nodes.isEmpty() && links.isEmpty() && comments.isEmpty())
        return false;
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Delete %1 item(s)").arg(nodes.size() + links.size() + comments.size()));
    for (const Link& l : links)
        doc_.disconnectPorts(l);
    for (NodeId id : nodes)
        doc_.removeNode(id);
    std::sort(comments.begin(), comments.end(), std::greater<int>());
    for (int c : comments)
        doc_.removeComment(c);
    return true;
}

bool GraphScene::toggleBypassSelection()
{
    const QList<NodeId> nodes = selectedNodes();
    if (nodes.isEmpty())
        return false;
    // As in Houdini: all bypassed -> all on; otherwise all bypassed.
    bool allBypassed = true;
    for (NodeId id : nodes)
        allBypassed = allBypassed && doc_.node(id)->bypassed;
    GraphDocument::Gesture gesture(doc_, allBypassed ? QStringLiteral("Un-bypass") : QStringLiteral("Bypass"));
    for (NodeId id : nodes)
        doc_.setBypassed(id, !allBypassed);
    return true;
}

bool GraphScene::connect(const PortRef& a, const PortRef& b, const QPointF& where)
{
    if (!a.valid() || !b.valid())
        return false;
    if (a.side == b.side) {
        showMessage(QStringLiteral("%1 and %2 are both %3s: connect an output to an input")
                        .arg(doc_.describePort(a.node, a.port), doc_.describePort(b.node, b.port),
                             a.side == PortSide::Input ? QStringLiteral("input") : QStringLiteral("output")),
                    where);
        return false;
    }
    const PortRef& out = a.side == PortSide::Output ? a : b;
    const PortRef& in = a.side == PortSide::Output ? b : a;
    const LinkCheck c = doc_.connectPorts(Link{out.node, out.port, in.node, in.port});
    if (!c.ok()) {
        showMessage(c.message, where);
        return false;
    }
    return true;
}

int GraphScene::addCommentAroundSelection(const QString& text, const QPointF& scenePos)
{
    QRectF r = nodesRect(selectedNodes());
    r = r.isNull() ? QRectF(scenePos, QSizeF(300, 160)) : r.adjusted(-30, -60, 30, 30);
    return doc_.addComment(LayoutComment{text, r});
}

// ---- wire drags ---------------------------------------------------------------------------

QString GraphScene::portTypeName(const PortRef& port) const
{
    const NodeTypeInfo* t = doc_.typeOf(port.node);
    if (!t)
        return {};
    if (port.side == PortSide::Input) {
        const int i = t->inputIndex(port.port);
        return i < 0 ? QString() : valueTypeName(t->inputs[size_t(i)].type);
    }
    const int o = t->outputIndex(port.port);
    return o < 0 ? QString() : valueTypeName(t->outputs[size_t(o)].type);
}

void GraphScene::beginWireDrag(const PortRef& from, const QPointF& scenePos)
{
    delete dragWire_;
    dragFrom_ = from;
    dragPickedUp_ = false;
    if (from.side == PortSide::Input) {
        // Pressing a driven input picks its wire up, as in Blender and Houdini.
        for (const Link& l : doc_.links())
            if (l.toNode == from.node && l.toPort == from.port) {
                dragPickedUp_ = true;
                pickedUp_ = l;
                dragFrom_ = PortRef{l.fromNode, PortSide::Output, l.fromPort};
                if (WireItem* w = wireItem(l))
                    w->setVisible(false);
                break;
            }
    }
    const QString type = portTypeName(dragFrom_);
    dragWire_ = new WireItem(Link{}, type.isEmpty() ? QColor(0xc0, 0xc0, 0xc0) : typeColor(type));
    dragWire_->setFlag(QGraphicsItem::ItemIsSelectable, false);
    dragWire_->setZValue(50.0);
    addItem(dragWire_);
    updateWireDrag(scenePos);
}

void GraphScene::updateWireDrag(const QPointF& scenePos)
{
    if (!dragWire_)
        return;
    NodeItem* item = nodeItem(dragFrom_.node);
    if (!item)
        return;
    const QPointF anchor = item->portScenePos(dragFrom_.side, dragFrom_.port);
    if (dragFrom_.side == PortSide::Output)
        dragWire_->setEnds(anchor, scenePos);
    else
        dragWire_->setEnds(scenePos, anchor);
}

PortRef GraphScene::dropTarget(const PortRef& from, const QPointF& scenePos) const
{
    for (QGraphicsItem* it : items(QRectF(scenePos - QPointF(8, 8), QSizeF(16, 16)))) {
        if (it->type() != NodeItem::Type)
            continue;
        auto* node = static_cast<NodeItem*>(it);
        if (const PortRef p = node->portAt(scenePos); p.valid())
            return p;
        if (!node->sceneBoundingRect().contains(scenePos) || node->id() == from.node)
            continue;
        // On the body: the first port of the other side with the same type that is free.
        const QString want = portTypeName(from);
        const QList<PortRow>& rows = from.side == PortSide::Output ? node->geometry().inputs : node->geometry().outputs;
        for (const PortRow& row : rows) {
            if (row.typeName != want)
                continue;
            const PortRef candidate{node->id(), from.side == PortSide::Output ? PortSide::Input : PortSide::Output, row.name};
            bool driven = false;
            if (candidate.side == PortSide::Input)
                for (const Link& l : doc_.links())
                    driven = driven || (l.toNode == candidate.node && l.toPort == candidate.port);
            if (!driven)
                return candidate;
        }
        return {};
    }
    return {};
}

void GraphScene::endWireDrag(const QPointF& scenePos)
{
    if (!dragWire_)
        return;
    delete dragWire_;
    dragWire_ = nullptr;
    const PortRef target = dropTarget(dragFrom_, scenePos);
    const bool overItem = target.valid() || !items(scenePos).isEmpty();
    if (dragPickedUp_) {
        if (WireItem* w = wireItem(pickedUp_))
            w->setVisible(true);
        dragPickedUp_ = false;
        if (target.valid() && target.side == PortSide::Input && target.node == pickedUp_.toNode && target.port == pickedUp_.toPort)
            return;   // put back where it was
        if (!target.valid()) {
            if (!overItem)
                doc_.disconnectPorts(pickedUp_);   // dropped on empty canvas: the wire is removed
            return;
        }
        if (target.side != PortSide::Input) {
            showMessage(QStringLiteral("%1 is an output: drop the wire on an input").arg(doc_.describePort(target.node, target.port)), scenePos);
            return;
        }
        const Link moved{pickedUp_.fromNode, pickedUp_.fromPort, target.node, target.port};
        const LinkCheck c = doc_.canConnect(moved);
        if (!c.ok()) {
            showMessage(c.message, scenePos);
            return;
        }
        GraphDocument::Gesture gesture(doc_, QStringLiteral("Move wire"));
        doc_.disconnectPorts(pickedUp_);
        doc_.connectPorts(moved);
        return;
    }
    if (target.valid()) {
        connect(dragFrom_, target, scenePos);
        return;
    }
    if (!overItem)
        emit wireDroppedOnEmpty(dragFrom_, scenePos);
}

} // namespace kg::ui
