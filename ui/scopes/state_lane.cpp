#include "state_lane.h"

#include "scope_model.h"
#include "scope_palette.h"

#include <algorithm>
#include <cmath>

namespace kg::ui {

StateLane::StateLane(QCustomPlot* plot, QCPAxisRect* rect, QCPAxis* timeAxis, const ScopeModel& model)
    : QCPLayerable(plot), rect_(rect), timeAxis_(timeAxis), model_(model)
{
}

void StateLane::applyDefaultAntialiasingHint(QCPPainter* painter) const { painter->setAntialiasing(false); }

QRect StateLane::clipRect() const { return rect_->outerRect(); }   // the names sit in the left margin

void StateLane::draw(QCPPainter* painter)
{
    const QRect area = rect_->rect();
    const std::vector<int> lanes = model_.stateProbes();
    const QCPRange range = timeAxis_->range();
    const std::int64_t from = std::int64_t(std::floor(range.lower));
    const std::int64_t to = std::int64_t(std::ceil(range.upper)) + 1;
    const QFontMetrics metrics(painter->font());
    painter->fillRect(area, scope_palette::plotArea());
    for (std::size_t k = 0; k < lanes.size(); ++k) {
        const int probe = lanes[k];
        const QRectF band(area.left(), area.top() + int(k) * kLaneHeight + 2, area.width(), kLaneHeight - 4);
        for (const StateSegment& s : model_.stateSegments(probe, from, to)) {
            const double x0 = std::max(timeAxis_->coordToPixel(double(s.startFrame)), band.left());
            const double x1 = std::min(timeAxis_->coordToPixel(double(s.endFrame)), band.right());
            if (x1 <= x0)
                continue;
            const QRectF r(x0, band.top(), x1 - x0, band.height());
            painter->fillRect(r, scope_palette::state(s.value));
            if (metrics.horizontalAdvance(s.label) + 6 < r.width()) {
                painter->setPen(scope_palette::text());
                painter->drawText(r, Qt::AlignCenter, s.label);
            }
        }
        // The lane's name in the left margin (a track header, as in a DCC's dope sheet),
        // right-aligned against the band; ScopeWidget widens the margin to fit it.
        const QString name = model_.probes()[size_t(probe)].label;
        const QRectF header(rect_->outerRect().left() + 2, band.top(), area.left() - rect_->outerRect().left() - 8, band.height());
        painter->setPen(scope_palette::text());
        painter->drawText(header, Qt::AlignRight | Qt::AlignVCenter, metrics.elidedText(name, Qt::ElideLeft, int(header.width())));
    }
}

} // namespace kg::ui
