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
    // Never drawn (paint() draws): pads the bounding rect for the probe halo and dot.
    setPen(QPen(Qt::transparent, 12.0));
}

QPainterPath WireItem::curve(const QPointF& from, const QPointF& to)
{
    const double dx = std::max(40.0, std::abs(to.x() - from.x()) * 0.5);
    QPainterPath p(from);
    p.cubicTo(from + QPointF(dx, 0), to - QPointF(dx, 0), to);
    return p;
}

void WireItem::setEnds(const QPointF& from, const QPointF& to) { setPath(curve(from, to)); }

void WireItem::setProbed(bool on)
{
    if (probed_ != on) {
        probed_ = on;
        update();
    }
}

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
    if (probed_) {
        // The probe colour of the ports' rings: a dashed halo over the first 40% of
        // the wire (to the end for a short one) and a dot at the source.
        const QColor probe(0x5f, 0xd7, 0xff);
        const QPainterPath p = path();
        QPainterPath stretch(p.pointAtPercent(0));
        for (int i = 1; i <= 16; ++i)
            stretch.lineTo(p.pointAtPercent(0.4 * i / 16.0));
        QPen halo(probe, 6.0, Qt::DashLine, Qt::RoundCap);
        halo.setDashPattern({1.2, 1.2});
        painter->setPen(halo);
        painter->drawPath(stretch);
    }
    painter->setPen(QPen(color_, 2.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path());
    if (probed_) {
        painter->setPen(QPen(QColor(0x15, 0x17, 0x1a), 1.5));
        painter->setBrush(QColor(0x5f, 0xd7, 0xff));
        painter->drawEllipse(path().pointAtPercent(0.12), 4.5, 4.5);
    }
}

} // namespace kg::ui
