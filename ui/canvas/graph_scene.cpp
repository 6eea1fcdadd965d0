#include "graph_scene.h"

#include "comment_item.h"
#include "type_colors.h"
#include "wire_item.h"

#include "graph/node_registry.h"
#include "graph/value_types.h"

#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QPainter>

#include <cmath>
#include <utility>

namespace kg::ui {
namespace {

auto wireKey(const Link& l) { return std::make_tuple(l.fromNode, l.fromPort, l.toNode, l.toPort); }

QList<PortDecl> declsOf(const std::vector<PortSpec>& ports)
{
    QList<PortDecl> out;
    for (const PortSpec& p : ports)
        out.append({p.name, valueTypeName(p.type), p.description});
    return out;
}

// A message bubble: text on a dark rounded box.
class MessageItem : public QGraphicsItem {
public:
    explicit MessageItem(QString text) : text_(std::move(text))
    {
        QFont f;
        f.setPointSizeF(9.0);
        font_ = f;
        const QFontMetricsF fm(font_);
        rect_ = fm.boundingRect(QRectF(0, 0, 420, 1e6), Qt::TextWordWrap, text_).adjusted(-8, -6, 8, 6);
        rect_.moveTopLeft(QPointF(12, 12));
        setZValue(100.0);
    }
    QRectF boundingRect() const override { return rect_; }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override
    {
        p->setRenderHint(QPainter::Antialiasing, true);
        p->setPen(QPen(QColor(0xe5, 0x48, 0x48), 1.5));
        p->setBrush(QColor(0x22, 0x23, 0x26, 235));
        p->drawRoundedRect(rect_, 5, 5);
        p->setFont(font_);
        p->setPen(QColor(0xf2, 0xf2, 0xf2));
        p->drawText(rect_.adjusted(8, 6, -8, -6), Qt::TextWordWrap, text_);
    }

private:
    QString text_;
    QFont font_;
    QRectF rect_;
};

} // namespace

GraphScene::GraphScene(GraphDocument& doc, QObject* parent) : QGraphicsScene(parent), doc_(doc)
{
    qRegisterMetaType<kg::ui::PortRef>();
    setSceneRect(-20000, -20000, 40000, 40000);
    setItemIndexMethod(QGraphicsScene::BspTreeIndex);
    messageTimer_.setSingleShot(true);
    QObject::connect(&messageTimer_, &QTimer::timeout, this, [this] {
        delete message_;
        message_ = nullptr;
    });
    QObject::connect(&doc_, &GraphDocument::nodeAdded, this, [this](NodeId id) {
        addNodeItem(id);
        placeUnpositioned();
    });
    QObject::connect(&doc_, &GraphDocument::nodeRemoved, this, &GraphScene::removeNodeItem);
    QObject::connect(&doc_, &GraphDocument::nodeRenamed, this, &GraphScene::refreshNodeItem);
    QObject::connect(&doc_, &GraphDocument::bypassChanged, this, [this](NodeId id) {
        if (NodeItem* item = nodeItem(id))
            if (const NodeRecord* r = doc_.node(id))
                item->setBypassed(r->bypassed);
    });
    QObject::connect(&doc_, &GraphDocument::linkAdded, this, [this](const Link& l) {
        addWire(l);
        // A node of unknown type shows the ports its links use.
        for (NodeId id : {l.fromNode, l.toNode})
            if (!doc_.typeOf(id))
                refreshNodeItem(id);
    });
    QObject::connect(&doc_, &GraphDocument::linkRemoved, this, &GraphScene::removeWire);
    QObject::connect(&doc_, &GraphDocument::nodeMoved, this, [this](NodeId id) {
        NodeItem* item = nodeItem(id);
        if (item && doc_.hasPosition(id) && item->pos() != doc_.position(id))
            item->setPos(doc_.position(id));
    });
    QObject::connect(&doc_, &GraphDocument::commentAdded, this, &GraphScene::rebuildComments);
    QObject::connect(&doc_, &GraphDocument::commentChanged, this, &GraphScene::rebuildComments);
    QObject::connect(&doc_, &GraphDocument::commentRemoved, this, &GraphScene::rebuildComments);
    QObject::connect(&doc_, &GraphDocument::probeAdded, this, [this](NodeId id, const QString&) { refreshProbes(id); });
    QObject::connect(&doc_, &GraphDocument::probeRemoved, this, [this](NodeId id, const QString&) { refreshProbes(id); });
    connectSubnetworks();
    build();
}

GraphScene::~GraphScene()
{
    // The base class deletes the items: first stop listening, forget them and send no
    // signal (selectionChanged) to owners that may be half destroyed themselves.
    QObject::disconnect(&doc_, nullptr, this, nullptr);
    blockSignals(true);
    nodes_.clear();
    wires_.clear();
    comments_.clear();
    subnets_.clear();
    dragWire_ = nullptr;
    message_ = nullptr;
}

void GraphScene::build()
{
    for (NodeId id : doc_.nodeIds())
        addNodeItem(id);
    for (const Link& l : doc_.links())
        addWire(l);
    placeUnpositioned();
    rebuildComments();
    refreshSubnetworks();
}

NodeItem* GraphScene::nodeItem(NodeId id) const
{
    const auto it = nodes_.find(id);
    return it == nodes_.end() ? nullptr : it->second;
}

WireItem* GraphScene::wireItem(const Link& link) const
{
    const auto it = wires_.find(wireKey(link));
    return it == wires_.end() ? nullptr : it->second;
}

CommentItem* GraphScene::commentItem(int index) const { return index >= 0 && index < comments_.size() ? comments_[index] : nullptr; }

static NodeGeometry geometryOf(const GraphDocument& doc, NodeId id, QString* subtitle, QColor* header)
{
    const NodeRecord* r = doc.node(id);
    const NodeTypeInfo* t = doc.typeOf(id);
    if (t) {
        *subtitle = t->displayName.isEmpty() ? t->typeName : t->displayName;
        *header = categoryColor(t->category);
        return layoutNode(r->name, *subtitle, declsOf(t->inputs), declsOf(t->outputs));
    }
    // Unknown type (plugin not loaded): the ports its links and probes name.
    QList<PortDecl> ins, outs;
    QSet<QString> seenIn, seenOut;
    for (const Link& l : doc.links()) {
        if (l.toNode == id && !seenIn.contains(l.toPort)) {
            seenIn.insert(l.toPort);
            ins.append({l.toPort, {}, {}});
        }
        if (l.fromNode == id && !seenOut.contains(l.fromPort)) {
            seenOut.insert(l.fromPort);
            outs.append({l.fromPort, {}, {}});
        }
    }
    *subtitle = r->type;
    *header = QColor(0x5a, 0x4a, 0x2a);
    return layoutNode(r->name, *subtitle, ins, outs);
}

void GraphScene::addNodeItem(NodeId id)
{
    const NodeRecord* r = doc_.node(id);
    if (!r || nodes_.count(id))
        return;
    QString subtitle;
    QColor header;
    NodeGeometry g = geometryOf(doc_, id, &subtitle, &header);
    auto* item = new NodeItem(id, std::move(g), r->name, subtitle, header);
    item->setBypassed(r->bypassed);
    if (!doc_.typeOf(id))
        item->setUnknownType(QStringLiteral("unknown type %1: its plugin is not loaded; kept as saved").arg(r->type));
    nodes_[id] = item;
    addItem(item);
    if (doc_.hasPosition(id))
        item->setPos(doc_.position(id));
    else
        item->setData(0, true);   // placed by the scene, not the document
    refreshProbes(id);
    applyStatus(item);
}

void GraphScene::removeNodeItem(NodeId id)
{
    // Links go first through linkRemoved; remove any left so no wire dangles.
    for (auto it = wires_.begin(); it != wires_.end();) {
        const Link& l = it->second->link();
        if (l.fromNode == id || l.toNode == id) {
            WireItem* wire = it->second;
            it = wires_.erase(it);   // out of the table first (see removeWire)
            delete wire;
        } else {
            ++it;
        }
    }
    const auto it = nodes_.find(id);
    if (it == nodes_.end())
        return;
    NodeItem* item = it->second;
    nodes_.erase(it);   // out of the table first (see removeWire)
    delete item;
}

void GraphScene::refreshNodeItem(NodeId id)
{
    NodeItem* item = nodeItem(id);
    const NodeRecord* r = doc_.node(id);
    if (!item || !r)
        return;
    QString subtitle;
    QColor header;
    item->setGeometry(geometryOf(doc_, id, &subtitle, &header), r->name);
    updateWiresOf(id);
}

void GraphScene::addWire(const Link& link)
{
    if (wires_.count(wireKey(link)))
        return;
    QString type;
    if (const NodeTypeInfo* t = doc_.typeOf(link.fromNode))
        if (const int i = t->outputIndex(link.fromPort); i >= 0)
            type = valueTypeName(t->outputs[size_t(i)].type);
    auto* w = new WireItem(link, type.isEmpty() ? QColor(0x90, 0x90, 0x90) : typeColor(type));
    wires_[wireKey(link)] = w;
    w->setProbed(doc_.hasProbe(link.fromNode, link.fromPort));
    addItem(w);
    updateWire(w);
}

void GraphScene::removeWire(const Link& link)
{
    const auto it = wires_.find(wireKey(link));
    if (it == wires_.end())
        return;
    // Out of the table before it goes: deleting a selected item changes the scene's
    // selection, and listeners (the view's actions, the inspector) read the tables.
    WireItem* wire = it->second;
    wires_.erase(it);
    delete wire;
}

void GraphScene::updateWire(WireItem* wire) { placeWire(wire); }

void GraphScene::updateWiresOf(NodeId id)
{
    for (auto& [key, wire] : wires_)
        if (std::get<0>(key) == id || std::get<2>(key) == id)
            updateWire(wire);
}

void GraphScene::nodeItemMoved(NodeItem* item) { updateWiresOf(item->id()); }

void GraphScene::rebuildComments()
{
    const QList<CommentItem*> old = std::exchange(comments_, {});   // out of the table first (see removeWire)
    for (CommentItem* c : old)
        delete c;
    const QList<LayoutComment>& list = doc_.comments();
    for (int i = 0; i < list.size(); ++i) {
        auto* c = new CommentItem(i, list[i]);
        comments_.append(c);
        addItem(c);
    }
}

void GraphScene::refreshProbes(NodeId id)
{
    NodeItem* item = nodeItem(id);
    if (!item)
        return;
    QSet<QString> ports;
    for (const ProbeRef& p : doc_.probes())
        if (p.node == id)
            ports.insert(p.port);
    item->setProbedOutputs(ports);
    for (auto& [key, wire] : wires_)
        if (std::get<0>(key) == id)
            wire->setProbed(ports.contains(std::get<1>(key)));
}

void GraphScene::placeUnpositioned()
{
    // Nodes without a saved position: columns by depth along the links (sources left),
    // rows in id order, right of everything the document places.
    QList<NodeId> pending;
    for (auto& [id, item] : nodes_)
        if (!doc_.hasPosition(id) && item->data(0).toBool())
            pending.append(id);
    if (pending.isEmpty())
        return;
    QHash<NodeId, int> depth;
    for (int pass = 0; pass < int(pending.size()); ++pass) {
        bool changed = false;
        for (const Link& l : doc_.links()) {
            const int d = depth.value(l.fromNode, 0) + 1;
            if (d > depth.value(l.toNode, 0) && d <= int(pending.size())) {
                depth[l.toNode] = d;
                changed = true;
            }
        }
        if (!changed)
            break;
    }
    double left = 0, top = 0;
    bool any = false;
    for (auto& [id, item] : nodes_)
        if (doc_.hasPosition(id)) {
            const QRectF r = item->sceneBoundingRect();
            left = any ? std::max(left, r.right() + 60) : r.right() + 60;
            top = any ? std::min(top, r.top()) : r.top();
            any = true;
        }
    QHash<int, double> columnY;
    for (NodeId id : pending) {
        NodeItem* item = nodes_[id];
        const int d = depth.value(id, 0);
        const double y = columnY.value(d, top);
        item->setPos(left + d * 240.0, y);
        columnY[d] = y + item->geometry().size.height() + 40.0;
        item->setData(0, false);
    }
}

// ---- selection ------------------------------------------------------------------------

QList<NodeId> GraphScene::selectedNodes() const
{
    QList<NodeId> out;
    for (const auto& [id, item] : nodes_)
        if (item->isSelected())
            out.append(id);
    return out;
}

QList<Link> GraphScene::selectedLinks() const
{
    QList<Link> out;
    for (const auto& [key, wire] : wires_)
        if (wire->isSelected())
            out.append(wire->link());
    return out;
}

QList<int> GraphScene::selectedComments() const
{
    QList<int> out;
    for (CommentItem* c : comments_)
        if (c->isSelected())
            out.append(c->index());
    return out;
}

void GraphScene::selectNodes(const QList<NodeId>& ids)
{
    clearSelection();
    for (NodeId id : ids)
        if (NodeItem* item = nodeItem(id))
            item->setSelected(true);
}

QRectF GraphScene::nodesRect(const QList<NodeId>& ids) const
{
    QRectF r;
    for (NodeId id : ids)
        if (NodeItem* item = nodeItem(id))
            r = r.united(item->sceneBoundingRect());
    return r;
}

// ---- moves ------------------------------------------------------------------------------

QHash<NodeId, QPointF> GraphScene::nodesInside(const QRectF& sceneRect) const
{
    QHash<NodeId, QPointF> out;
    for (const auto& [id, item] : nodes_)
        if (item->isVisible() && sceneRect.contains(QRectF(item->pos(), item->geometry().size)))
            out.insert(id, item->pos());
    return out;
}

void GraphScene::moveNodeItems(const QHash<NodeId, QPointF>& start, const QPointF& delta)
{
    for (auto it = start.cbegin(); it != start.cend(); ++it)
        if (NodeItem* item = nodeItem(it.key()))
            item->setPos(it.value() + delta);
}

void GraphScene::commitCommentDrag(int index, const LayoutComment& comment, const QHash<NodeId, QPointF>& nodes)
{
    GraphDocument::Gesture gesture(doc_, QStringLiteral("Move comment"));
    if (!nodes.isEmpty())
        doc_.moveNodes(nodes);
    doc_.setComment(index, comment);
}

void GraphScene::commitNodeMoves()
{
    QHash<NodeId, QPointF> moved;
    for (const auto& [id, item] : nodes_)
        if (item->isSelected() && (!doc_.hasPosition(id) || doc_.position(id) != item->pos()))
            moved.insert(id, item->pos());
    if (!moved.isEmpty())
        doc_.moveNodes(moved);
}

void GraphScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event)
{
    QGraphicsScene::mouseReleaseEvent(event);
    if (event->button() == Qt::LeftButton) {
        commitNodeMoves();
        commitSubnetMoves();
    }
}

// ---- status ----------------------------------------------------------------------------

void GraphScene::applyStatus(NodeItem* item)
{
    const NodeStatus* s = status_ ? status_->find(item->id()) : nullptr;
    item->setProblem(s ? s->problem : QString());
    item->setCookNs(s ? s->meanCookNs : 0, showCook_);
    const auto e = compileErrors_.constFind(item->id());
    if (e != compileErrors_.cend())
        item->setCompileError(e->first, e->second);
    else
        item->setCompileError({}, {});
}

void GraphScene::setStatus(const std::shared_ptr<const NodeStatusSnapshot>& status)
{
    status_ = status;
    for (auto& [id, item] : nodes_)
        applyStatus(item);
}

void GraphScene::setCompileErrors(const QList<CompileError>& errors)
{
    compileErrors_.clear();
    for (const CompileError& e : errors) {
        if (e.node == kInvalidNode)
            continue;
        auto& entry = compileErrors_[e.node];
        entry.first = entry.first.isEmpty() ? e.message : entry.first + QLatin1Char('\n') + e.message;
        if (!e.port.isEmpty())
            entry.second.insert(e.port);
    }
    for (auto& [id, item] : nodes_)
        applyStatus(item);
}

void GraphScene::setShowCookTimes(bool show)
{
    showCook_ = show;
    for (auto& [id, item] : nodes_)
        applyStatus(item);
}

void GraphScene::showMessage(const QString& text, const QPointF& scenePos)
{
    lastMessage_ = text;
    delete message_;
    message_ = new MessageItem(text);
    // Screen-sized whatever the zoom, and kept inside the view (a refusal at the
    // canvas edge was clipped): moved left / up just enough to fit.
    message_->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    QPointF at = scenePos;
    if (!views().isEmpty()) {
        const QGraphicsView* v = views().first();
        const QRectF visible = v->mapToScene(v->viewport()->rect()).boundingRect();
        const double zoom = v->transform().m11() > 0 ? v->transform().m11() : 1.0;
        const QRectF box = message_->boundingRect();   // pixels from the item's origin
        const double right = (box.right() + 4.0) / zoom, bottom = (box.bottom() + 4.0) / zoom;
        at.setX(std::max(visible.left(), std::min(at.x(), visible.right() - right)));
        at.setY(std::max(visible.top(), std::min(at.y(), visible.bottom() - bottom)));
    }
    message_->setPos(at);
    addItem(message_);
    messageTimer_.start(4000);
    emit messageShown(text);
}

void GraphScene::drawBackground(QPainter* painter, const QRectF& rect)
{
    painter->fillRect(rect, QColor(0x1f, 0x20, 0x23));
    const double scale = painter->worldTransform().m11();
    double step = 20.0;
    while (step * scale < 8.0)
        step *= 5.0;
    QVector<QLineF> minor, major;
    const double left = std::floor(rect.left() / step) * step;
    const double top = std::floor(rect.top() / step) * step;
    for (double x = left; x < rect.right(); x += step)
        (std::fmod(std::abs(x), step * 5.0) < 0.5 ? major : minor).append(QLineF(x, rect.top(), x, rect.bottom()));
    for (double y = top; y < rect.bottom(); y += step)
        (std::fmod(std::abs(y), step * 5.0) < 0.5 ? major : minor).append(QLineF(rect.left(), y, rect.right(), y));
    painter->setPen(QPen(QColor(0x27, 0x29, 0x2d), 0));
    painter->drawLines(minor);
    painter->setPen(QPen(QColor(0x30, 0x32, 0x37), 0));
    painter->drawLines(major);
}

} // namespace kg::ui
