#include "transport_icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace kg::ui {
namespace {

void triangle(QPainter& p, QPointF a, QPointF b, QPointF c)
{
    QPainterPath path;
    path.moveTo(a);
    path.lineTo(b);
    path.lineTo(c);
    path.closeSubpath();
    p.drawPath(path);
}

} // namespace

QIcon transportIcon(TransportGlyph glyph, const QColor& colour)
{
    constexpr int kSize = 32;   // logical 16 px at devicePixelRatio 2
    QPixmap pm(kSize, kSize);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    switch (glyph) {
    case TransportGlyph::Play:
        triangle(p, {9, 6}, {26, 16}, {9, 26});
        break;
    case TransportGlyph::Pause:
        p.drawRoundedRect(QRectF(8, 6, 6, 20), 1.5, 1.5);
        p.drawRoundedRect(QRectF(18, 6, 6, 20), 1.5, 1.5);
        break;
    case TransportGlyph::Stop:
        p.drawRoundedRect(QRectF(8, 8, 16, 16), 2, 2);
        break;
    case TransportGlyph::Step:
        triangle(p, {7, 7}, {20, 16}, {7, 25});
        p.drawRoundedRect(QRectF(21, 7, 4, 18), 1, 1);
        break;
    case TransportGlyph::Loop: {
        QPen pen(colour, 3.2, Qt::SolidLine, Qt::RoundCap);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(6, 7, 20, 18), 40 * 16, 280 * 16);   // an open circle, the gap upper right
        p.setPen(Qt::NoPen);
        p.setBrush(colour);
        triangle(p, {28, 6}, {27, 16}, {19, 10});   // the arrowhead at the arc's start
        break;
    }
    }
    p.end();
    pm.setDevicePixelRatio(2.0);
    return QIcon(pm);
}

} // namespace kg::ui
