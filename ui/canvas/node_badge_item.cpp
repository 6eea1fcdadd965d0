#include "node_badge_item.h"

#include "node_geometry.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>

namespace kg::ui {
namespace {

constexpr double kPad = 5.0;

} // namespace

NodeBadgeItem::NodeBadgeItem()
{
    setZValue(kZ);
    setAcceptedMouseButtons(Qt::NoButton);
    setAcceptHoverEvents(false);
    setVisible(false);
}

QFont NodeBadgeItem::font()
{
    QFont f = NodeGeometry::labelFont();
    f.setPointSizeF(f.pointSizeF() + 1.0);
    return f;
}

void NodeBadgeItem::setText(const QString& text, QColor colour, double width)
{
    if (text == text_ && colour == colour_ && width == rect_.width())
        return;
    prepareGeometryChange();
    text_ = text;
    colour_ = colour;
    const QFontMetricsF fm(font());
    shown_ = fm.elidedText(text, Qt::ElideRight, width);
    rect_ = QRectF(kPad, kPad, std::min(width, fm.horizontalAdvance(shown_) + 1.0), fm.height());
    setVisible(!text.isEmpty());
    update();
}

QRectF NodeBadgeItem::boundingRect() const { return rect_.adjusted(-kPad, -kPad, kPad, kPad); }

void NodeBadgeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget)
{
    (void)option;
    (void)widget;
    painter->setRenderHint(QPainter::Antialiasing, true);
    const QRectF back = boundingRect();
    painter->setPen(QPen(colour_, 1.0));
    painter->setBrush(QColor(0x1b, 0x1c, 0x1f, 235));
    painter->drawRoundedRect(back.adjusted(0.5, 0.5, -0.5, -0.5), 4, 4);
    painter->setPen(colour_.lighter(115));
    painter->setFont(font());
    painter->drawText(rect_, Qt::AlignLeft | Qt::AlignVCenter, shown_);
}

} // namespace kg::ui
