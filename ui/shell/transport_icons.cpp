#include "transport_icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace kg::ui {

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
    case TransportGlyph::Play: {
        QPainterPath path;
        path.moveTo(9, 6);
        path.lineTo(26, 16);
        path.lineTo(9, 26);
        path.closeSubpath();
        p.drawPath(path);
        break;
    }
    case TransportGlyph::Pause:
        p.drawRoundedRect(QRectF(8, 6, 6, 20), 1.5, 1.5);
        p.drawRoundedRect(QRectF(18, 6, 6, 20), 1.5, 1.5);
        break;
    case TransportGlyph::Stop:
        p.drawRoundedRect(QRectF(8, 8, 16, 16), 2, 2);
        break;
    case TransportGlyph::Step: {
        QPainterPath path;
        path.moveTo(7, 7);
        path.lineTo(20, 16);
        path.lineTo(7, 25);
        path.closeSubpath();
        p.drawPath(path);
        p.drawRoundedRect(QRectF(21, 7, 4, 18), 1, 1);
        break;
    }
    case TransportGlyph::Loop: {
        QPen pen(colour, 3.2, Qt::SolidLine, Qt::RoundCap);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(6, 7, 20, 18), 40 * 16, 280 * 16);   // an open circle, the gap upper right
        p.setPen(Qt::NoPen);
        p.setBrush(colour);
        QPainterPath head;   // the arrowhead at the arc's start, pointing along it
        head.moveTo(28, 6);
        head.lineTo(27, 16);
        head.lineTo(19, 10);
        head.closeSubpath();
        p.drawPath(head);
        break;
    }
    }
    p.end();
    pm.setDevicePixelRatio(2.0);
    return QIcon(pm);
}

} // namespace kg::ui
