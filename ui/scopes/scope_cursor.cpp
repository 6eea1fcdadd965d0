#include "scope_cursor.h"

#include "scope_palette.h"

namespace kg::ui {

ScopeCursor::ScopeCursor(QCustomPlot* plot, QCPAxis* timeAxis) : QCPLayerable(plot), timeAxis_(timeAxis)
{
    plot->addLayer(QStringLiteral("cursor"), plot->layer(QStringLiteral("overlay")), QCustomPlot::limBelow);
    QCPLayer* layer = plot->layer(QStringLiteral("cursor"));
    layer->setMode(QCPLayer::lmBuffered);
    setLayer(layer);
}

void ScopeCursor::redraw() { layer()->replot(); }

void ScopeCursor::applyDefaultAntialiasingHint(QCPPainter* painter) const { painter->setAntialiasing(false); }

QRect ScopeCursor::clipRect() const
{
    QRect area;
    for (const QCPAxisRect* r : rects_)
        area = area.united(r->rect());
    return area;
}

void ScopeCursor::draw(QCPPainter* painter)
{
    if (!frame_ || rects_.empty())
        return;
    const QRect area = clipRect();
    const double x = timeAxis_->coordToPixel(double(*frame_));
    if (x < area.left() || x > area.right())
        return;
    painter->setPen(QPen(scope_palette::cursor(), 1.0));
    painter->drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
}

} // namespace kg::ui
