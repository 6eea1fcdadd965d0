#include "wire_item.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace kg::ui {

WireItem::WireItem(const Link& link, const QColor& color) : link_(link), color_(color)
{
    setFlag(ItemIsSelectable, true);
    setZValue(0.0);
}

QPainterPath WireItem::curve(const QPointF& from, const QPointF& to)
{
    const double dx = std::max(40.0, std::abs(to.x() - from.x()) * 0.5);
    QPainterPath p(from);
    p.cubicTo(from + QPointF(dx, 0), to - QPointF(dx, 0), to);
    return p;
}

void WireItem::setEnds(const QPointF& from, const QPointF& to) { setPath(curve(from, to)); }

QPainterPath WireItem::shape() const
{
    QPainterPathStroker stroker;
    stroker.setWidth(10.0);
    return stroker.createStroke(path());
}

void WireItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget)
{
    (void)option;
    (void)widget;
    // Far out: thin, aliased lines (hundreds of antialiased curves dominate a repaint).
    const bool far = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform()) < 0.35;
    painter->setRenderHint(QPainter::Antialiasing, !far);
    if (far) {
        painter->setPen(QPen(isSelected() ? QColor(0xff, 0xa5, 0x2e) : color_, 0));
        painter->drawPath(path());
        return;
    }
    if (isSelected()) {
        painter->setPen(QPen(QColor(0xff, 0xa5, 0x2e), 4.0));
        painter->drawPath(path());
    }
    painter->setPen(QPen(color_, 2.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path());
}

} // namespace kg::ui
