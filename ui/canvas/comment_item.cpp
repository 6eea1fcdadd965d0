#include "comment_item.h"

#include "graph_scene.h"

#include <QGraphicsSceneMouseEvent>
#include <QPainter>

namespace kg::ui {
namespace {

constexpr double kCorner = 14.0;

} // namespace

CommentItem::CommentItem(int index, const LayoutComment& comment) : index_(index)
{
    setZValue(-1.0);
    setAcceptHoverEvents(true);
    setComment(comment);
}

void CommentItem::setComment(const LayoutComment& comment)
{
    prepareGeometryChange();
    comment_ = comment;
    size_ = comment.rect.size();
    setPos(comment.rect.topLeft());
    update();
}

QRectF CommentItem::boundingRect() const { return {QPointF(0, 0), size_}; }

QRectF CommentItem::sceneRectNow() const { return {pos(), size_}; }

void CommentItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget)
{
    (void)option;
    (void)widget;
    const QRectF r = boundingRect();
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(QColor(0x6a, 0x72, 0x80), 1.0));
    painter->setBrush(QColor(0x4a, 0x55, 0x66, 70));
    painter->drawRoundedRect(r, 4, 4);
    QFont f;
    f.setPointSizeF(9.0);
    painter->setFont(f);
    painter->setPen(QColor(0xc9, 0xcf, 0xd8));
    painter->drawText(r.adjusted(8, 5, -8, -5), Qt::TextWordWrap | Qt::AlignTop | Qt::AlignLeft, comment_.text);
    // Resize grip.
    painter->setPen(QPen(QColor(0x8a, 0x92, 0xa0), 1.0));
    for (int i = 1; i <= 3; ++i) {
        const double d = 4.0 * i;
        painter->drawLine(QPointF(r.right() - d, r.bottom() - 2), QPointF(r.right() - 2, r.bottom() - d));
    }
}

GraphScene* CommentItem::graphScene() const { return qobject_cast<GraphScene*>(scene()); }

void CommentItem::mousePressEvent(QGraphicsSceneMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    pressScene_ = event->scenePos();
    pressRect_ = sceneRectNow();
    const QRectF corner(size_.width() - kCorner, size_.height() - kCorner, kCorner, kCorner);
    drag_ = corner.contains(event->pos()) ? Drag::Resize : Drag::Move;
    carried_.clear();
    if (drag_ == Drag::Move)
        if (GraphScene* s = graphScene())
            carried_ = s->nodesInside(pressRect_);
    event->accept();
}

void CommentItem::mouseMoveEvent(QGraphicsSceneMouseEvent* event)
{
    const QPointF d = event->scenePos() - pressScene_;
    if (drag_ == Drag::Resize) {
        prepareGeometryChange();
        size_ = QSizeF(std::max(60.0, pressRect_.width() + d.x()), std::max(30.0, pressRect_.height() + d.y()));
        update();
    } else if (drag_ == Drag::Move) {
        setPos(pressRect_.topLeft() + d);
        if (GraphScene* s = graphScene())
            s->moveNodeItems(carried_, d);
    }
}

void CommentItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event)
{
    (void)event;
    const Drag was = drag_;
    drag_ = Drag::None;
    if (was == Drag::None)
        return;
    QHash<NodeId, QPointF> moved;
    const QPointF d = event->scenePos() - pressScene_;
    for (auto it = carried_.cbegin(); it != carried_.cend(); ++it)
        moved.insert(it.key(), it.value() + d);
    LayoutComment c = comment_;
    c.rect = sceneRectNow();
    if (GraphScene* s = graphScene())
        s->commitCommentDrag(index_, c, moved);
}

void CommentItem::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event)
{
    (void)event;
    if (GraphScene* s = graphScene())
        emit s->commentEditRequested(index_);
}

} // namespace kg::ui
