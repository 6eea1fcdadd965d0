#include "scope_widget.h"

#include "port_unit.h"
#include "scope_cursor.h"
#include "scope_palette.h"
#include "take_time_ticker.h"
#include "state_lane.h"

#include <qcustomplot.h>

#include <algorithm>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace kg::ui {
namespace {

void styleAxis(QCPAxis* a)
{
    const QPen pen(scope_palette::axis());
    a->setBasePen(pen);
    a->setTickPen(pen);
    a->setSubTickPen(pen);
    a->setTickLabelColor(scope_palette::text());
    a->setLabelColor(scope_palette::text());
    a->grid()->setPen(QPen(scope_palette::grid(), 0, Qt::DotLine));
    a->grid()->setZeroLinePen(QPen(scope_palette::axis(), 0));
}

void styleLegend(QCPLegend* legend)
{
    legend->setBrush(QBrush(scope_palette::background()));
    legend->setBorderPen(QPen(scope_palette::grid()));
    legend->setTextColor(scope_palette::text());
}

QDoubleSpinBox* spinBox(double lo, double hi, int decimals, QWidget* parent)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setKeyboardTracking(false);
    return s;
}

} // namespace

ScopeWidget::ScopeWidget(QWidget* parent) : QWidget(parent)
{
    plot_ = new QCustomPlot(this);
    plot_->setObjectName(QStringLiteral("scopePlot"));
    plot_->setBackground(QBrush(scope_palette::background()));
    traceRect_ = plot_->axisRect();
    margins_ = new QCPMarginGroup(plot_);
    ticker_ = QSharedPointer<TakeTimeTicker>::create();
    ticker_->setRate(rate_);
    // Each lane has a legend of its own beside it (rebuildLayout), not the plot's
    // one, which QCustomPlot puts inside the first axis rect, over the traces.
    plot_->legend->setVisible(false);
    plot_->setAutoAddPlottableToLegend(false);
    // One polyline per trace, not a line per segment (kinegraph-bench-scopes: 14 ms
    // instead of 70 for 8 x 2400 points).
    plot_->setPlottingHint(QCP::phFastPolylines, true);
    cursorLine_ = new ScopeCursor(plot_, plot_->xAxis);
    QObject::connect(plot_, &QCustomPlot::mousePress, this, &ScopeWidget::mousePressed);
    QObject::connect(plot_, &QCustomPlot::mouseMove, this, &ScopeWidget::mouseMoved);
    QObject::connect(plot_, &QCustomPlot::mouseRelease, this, &ScopeWidget::mouseReleased);
    QObject::connect(plot_, &QCustomPlot::mouseWheel, this, &ScopeWidget::wheelTurned);

    pause_ = new QToolButton(this);
    pause_->setObjectName(QStringLiteral("pauseButton"));
    pause_->setText(tr("Pause"));
    pause_->setCheckable(true);
    pause_->setToolTip(tr("Freeze the time window (data keeps arriving); off: follow the latest frame"));
    QObject::connect(pause_, &QToolButton::toggled, this, &ScopeWidget::setPaused);
    windowSeconds_ = spinBox(0.1, 3600.0, 1, this);
    windowSeconds_->setObjectName(QStringLiteral("windowSeconds"));
    windowSeconds_->setSuffix(tr(" s"));
    windowSeconds_->setToolTip(tr("Length of the time window (wheel over the plot zooms)"));
    QObject::connect(windowSeconds_, &QDoubleSpinBox::valueChanged, this, [this](double s) {
        model_.setWindowFrames(std::llround(s * rate_));
        updateAxes();
        replot();
    });
    autoY_ = new QCheckBox(tr("Auto Y"), this);
    autoY_->setObjectName(QStringLiteral("autoY"));
    autoY_->setChecked(true);
    yMin_ = spinBox(-1e9, 1e9, 3, this);
    yMax_ = spinBox(-1e9, 1e9, 3, this);
    yMin_->setObjectName(QStringLiteral("yMin"));
    yMax_->setObjectName(QStringLiteral("yMax"));
    auto applyFixed = [this] {
        if (!autoY_->isChecked()) {
            model_.setFixedRange(yMin_->value(), yMax_->value());
            updateAxes();
            replot();
        }
    };
    QObject::connect(yMin_, &QDoubleSpinBox::valueChanged, this, applyFixed);
    QObject::connect(yMax_, &QDoubleSpinBox::valueChanged, this, applyFixed);
    QObject::connect(autoY_, &QCheckBox::toggled, this, [this, applyFixed](bool on) {
        model_.setAutoRange(on);   // turned off: fixed at the spin boxes, the auto range shown last
        yMin_->setEnabled(!on);
        yMax_->setEnabled(!on);
        applyFixed();
        updateAxes();
        replot();
    });
    yMin_->setEnabled(false);
    yMax_->setEnabled(false);

    readout_ = new QLabel(this);
    readout_->setObjectName(QStringLiteral("cursorReadout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    overrun_ = new QLabel(this);
    overrun_->setObjectName(QStringLiteral("overrunLabel"));
    overrun_->setStyleSheet(QStringLiteral("color: #f2a054"));
    overrun_->setWordWrap(true);
    overrun_->hide();

    auto* controls = new QHBoxLayout;
    controls->addWidget(pause_);
    controls->addWidget(new QLabel(tr("Window"), this));
    controls->addWidget(windowSeconds_);
    controls->addSpacing(12);
    controls->addWidget(autoY_);
    controls->addWidget(yMin_);
    controls->addWidget(new QLabel(tr("to"), this));
    controls->addWidget(yMax_);
    controls->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(controls);
    layout->addWidget(plot_, 1);
    layout->addWidget(readout_);
    layout->addWidget(overrun_);
    rebuildLayout();
    updateControls();
    readout_->setText(cursorText());
}

ScopeWidget::~ScopeWidget() = default;

QSize ScopeWidget::sizeHint() const
{
    // The layout's hint holds the plot at its minimum; a little more by default.
    const QSize s = QWidget::sizeHint();
    return {std::max(s.width(), 640), s.height() + kPlotHeight - kMinPlotHeight};
}

QSize ScopeWidget::minimumSizeHint() const { return QWidget::minimumSizeHint(); }   // the plot's minimum height included

void ScopeWidget::setFrameRate(double hz)
{
    if (hz > 0 && std::isfinite(hz)) {
        rate_ = hz;
        ticker_->setRate(hz);
        updateControls();
        updateAxes();
        replot();
    }
}

// ---- probes and data --------------------------------------------------------------------

void ScopeWidget::probesChanged()
{
    for (Lane& l : lanes_)
        if (l.legend)
            l.legend->clearItems();   // its items point at the graphs
    plot_->clearGraphs();             // before their axes go with their lanes
    mirrors_.assign(model_.probes().size(), Mirror{});
    syncLanes();
    rebuildLayout();
    const std::vector<ScopeTrace>& traces = model_.traces();
    for (std::size_t t = 0; t < traces.size(); ++t) {
        Lane* lane = &lanes_.front();
        for (Lane& l : lanes_)
            if (l.unit == traces[t].unit)
                lane = &l;
        QCPGraph* g = plot_->addGraph(lane->rect->axis(QCPAxis::atBottom), lane->rect->axis(QCPAxis::atLeft));
        g->setName(traces[t].name);   // the lane's axis gives the unit
        g->setPen(QPen(scope_palette::trace(int(t)), 1.5));
        if (lane->legend)
            g->addToLegend(lane->legend);
        mirrors_[size_t(traces[t].probe)].graphs.push_back(g);
    }
    refresh();
}

void ScopeWidget::resetData()
{
    for (Mirror& m : mirrors_) {
        for (QCPGraph* g : m.graphs)
            g->data()->clear();
        m.history = nullptr;
        m.lastFrame.reset();
    }
}

void ScopeWidget::takeNewSamples()
{
    for (std::size_t p = 0; p < mirrors_.size() && p < model_.probes().size(); ++p)
        copyNewSamples(int(p), mirrors_[p]);
    extendTimeline();
}

void ScopeWidget::extendTimeline()
{
    // Every probe of a run is sampled on the same frames at the same times: the first
    // probe with samples tells the time of all.
    const ProbeHistory* h = nullptr;
    for (const ScopeProbe& p : model_.probes())
        if (p.history && p.history->size() > 0) {
            h = p.history;
            break;
        }
    TakeTimeline& timeline = ticker_->timeline();
    const bool wentBack = h && timelineLast_ && h->frame(h->size() - 1) < *timelineLast_;
    if (h != timelineSource_ || wentBack) {
        timeline.clear();
        timelineSource_ = h;
        timelineLast_.reset();
    }
    if (!h)
        return;
    timeline.dropBefore(h->frame(0));
    const std::size_t from = timelineLast_ ? ScopeModel::lowerBound(*h, *timelineLast_ + 1) : 0;
    for (std::size_t i = from; i < h->size(); ++i)
        timeline.append(h->frame(i), h->time(i), 1.0 / rate_);
    timelineLast_ = h->frame(h->size() - 1);
}

void ScopeWidget::refresh()
{
    takeNewSamples();
    updateAxes();
    readout_->setText(cursorText());
    const QString overrun = overrunText();
    overrun_->setText(overrun);
    overrun_->setVisible(!overrun.isEmpty());
    replot();
}

void ScopeWidget::copyNewSamples(int probe, Mirror& m)
{
    const ProbeHistory* h = model_.probes()[size_t(probe)].history;
    const bool wentBack = h && h->size() > 0 && m.lastFrame && h->frame(h->size() - 1) < *m.lastFrame;
    if (h != m.history || wentBack) {   // another history, or one started over: copy it whole
        for (QCPGraph* g : m.graphs)
            g->data()->clear();
        m.history = h;
        m.lastFrame.reset();
    }
    if (!h || h->size() == 0)
        return;
    const std::size_t from = m.lastFrame ? ScopeModel::lowerBound(*h, *m.lastFrame + 1) : 0;
    m.lastFrame = h->frame(h->size() - 1);
    if (m.graphs.empty())
        return;
    const double oldest = double(h->frame(0));
    for (QCPGraph* g : m.graphs)
        g->data()->removeBefore(oldest);   // what the history discarded
    const std::size_t channels = m.graphs.size();
    const qsizetype n = qsizetype(h->size() - from);
    if (n == 0)
        return;
    sample_.resize(channels);
    if (buffers_.size() < channels)
        buffers_.resize(channels);
    out_.resize(channels);
    for (std::size_t c = 0; c < channels; ++c) {
        buffers_[c].resize(n);   // capacity kept between copies
        out_[c] = buffers_[c].data();   // detached once, not per element
    }
    for (qsizetype k = 0; k < n; ++k) {
        const std::size_t i = from + std::size_t(k);
        const double key = double(h->frame(i));
        model_.sampleValues(probe, i, sample_.data());
        for (std::size_t c = 0; c < channels; ++c)
            out_[c][k] = QCPGraphData(key, sample_[c]);
    }
    // In frame order after what the plot holds: appended at the containers' ends. Into
    // an empty container the first point goes alone: a bulk add would replace its
    // storage (QCPDataContainer::set) and lose the capacity kept through clear().
    for (std::size_t c = 0; c < channels; ++c) {
        QCPGraphDataContainer& d = *m.graphs[c]->data();
        if (d.isEmpty()) {
            d.add(buffers_[c].front());
            if (n > 1)
                d.add(buffers_[c].mid(1), true);
        } else {
            d.add(buffers_[c], true);
        }
    }
}

int ScopeWidget::plottedSamples(int trace) const
{
    const int count = plot_->graphCount();
    return trace >= 0 && trace < count ? plot_->graph(trace)->dataCount() : 0;
}

// ---- drawing ------------------------------------------------------------------------------

void ScopeWidget::syncLanes()
{
    const int lanes = int(model_.stateProbes().size());
    if (lanes > 0 && !laneRect_) {
        plot_->plotLayout()->insertRow(0);
        laneRect_ = new QCPAxisRect(plot_, false);
        plot_->plotLayout()->addElement(0, 0, laneRect_);
        laneRect_->setMarginGroup(QCP::msLeft | QCP::msRight, margins_);
        laneRect_->setAutoMargins(QCP::msLeft | QCP::msRight);
        laneRect_->setMargins(QMargins(0, 6, 0, 0));
        lane_ = new StateLane(plot_, laneRect_, plot_->xAxis, model_);
    } else if (lanes == 0 && laneRect_) {
        cursorLine_->setRects({});   // rebuildLayout sets the rects that are left
        delete lane_;
        lane_ = nullptr;
        plot_->plotLayout()->remove(laneRect_);
        plot_->plotLayout()->simplify();
        laneRect_ = nullptr;
    }
    if (laneRect_) {
        const int h = lanes * StateLane::kLaneHeight;
        laneRect_->setMinimumSize(0, h);
        laneRect_->setMaximumSize(QWIDGETSIZE_MAX, h);
        // A left margin wide enough for the lane names (at most 220 px; longer ones
        // are elided); the margin group gives the traces the same, so time lines up.
        const QFontMetrics metrics(plot_->font());
        int names = 0;
        for (int probe : model_.stateProbes())
            names = std::max(names, metrics.horizontalAdvance(model_.probes()[size_t(probe)].label));
        laneRect_->setMinimumMargins(QMargins(std::min(names + 14, 220), 0, 0, 0));
    }
}

void ScopeWidget::rebuildLayout()
{
    // Empties the grid (keeping the first value lane and the state lanes, deleting
    // the other lanes and the legends), then lays it out again: the state lanes,
    // then a row per unit: [lane | legend above a spacer].
    QCPLayoutGrid* grid = plot_->plotLayout();
    grid->take(traceRect_);
    if (laneRect_)
        grid->take(laneRect_);
    for (const Lane& l : lanes_) {
        if (l.legend)
            grid->remove(l.legend->layout());   // the side column, with the legend
        if (l.rect != traceRect_)
            grid->remove(l.rect);
    }
    lanes_.clear();
    grid->simplify();

    std::vector<QCPAxisRect*> rects;
    int row = 0;
    if (laneRect_) {
        grid->addElement(row, 0, laneRect_);
        grid->setRowStretchFactor(row++, 0.01);   // its own fixed height (syncLanes)
        rects.push_back(laneRect_);
    }
    QStringList units = model_.units();
    const bool anyTrace = !units.isEmpty();
    if (!anyTrace)
        units << QString();   // the empty scope: one lane, for its axes
    for (qsizetype i = 0; i < units.size(); ++i) {
        Lane lane{units[i], i == 0 ? traceRect_ : new QCPAxisRect(plot_), nullptr};
        grid->addElement(row, 0, lane.rect);
        if (anyTrace) {
            auto* side = new QCPLayoutGrid;
            grid->addElement(row, 1, side);
            lane.legend = new QCPLegend;
            side->addElement(0, 0, lane.legend);
            side->addElement(1, 0, new QCPLayoutElement(plot_));   // holds the legend at the top
            side->setRowStretchFactors({0.001, 1.0});
            side->setMargins(QMargins(4, 0, 6, 0));   // the legend's border inside the plot
            lane.legend->setLayer(QStringLiteral("legend"));
            styleLegend(lane.legend);
        }
        grid->setRowStretchFactor(row++, lane.unit == kOnOff ? 0.4 : 1.0);
        rects.push_back(lane.rect);
        lanes_.push_back(lane);
    }
    if (grid->columnCount() > 1) {
        grid->setColumnStretchFactor(0, 1.0);
        grid->setColumnStretchFactor(1, 0.001);   // the legends' width, no more
    }
    for (std::size_t k = 0; k < lanes_.size(); ++k)
        styleLane(lanes_[k], k + 1 == lanes_.size());
    cursorLine_->setRects(std::move(rects));
    plot_->setMinimumHeight(minimumPlotHeight());
    updateGeometry();
}

void ScopeWidget::styleLane(Lane& lane, bool lowest)
{
    QCPAxisRect* r = lane.rect;
    r->setBackground(QBrush(scope_palette::plotArea()));
    r->setMarginGroup(QCP::msLeft | QCP::msRight, margins_);
    r->setMinimumSize(0, lane.unit == kOnOff ? kOnOffLaneHeight : kLaneHeight);
    QCPAxis* time = r->axis(QCPAxis::atBottom);
    QCPAxis* value = r->axis(QCPAxis::atLeft);
    styleAxis(time);
    styleAxis(value);
    time->setTicker(ticker_);
    time->setTickLabels(lowest);   // one time scale, under the lowest lane
    time->setLabel(lowest ? tr("time (s)") : QString());
    value->setLabel(lane.unit.isEmpty() ? tr("no unit") : lane.unit);
    if (lane.unit == kOnOff) {
        auto states = QSharedPointer<QCPAxisTickerText>::create();
        states->addTick(0.0, tr("off"));
        states->addTick(1.0, tr("on"));
        value->setTicker(states);
    } else {
        value->setTicker(QSharedPointer<QCPAxisTicker>::create());
    }
}

int ScopeWidget::minimumPlotHeight() const
{
    int h = 40;   // the time axis' labels
    if (laneRect_)
        h += int(model_.stateProbes().size()) * StateLane::kLaneHeight + 6;
    for (const Lane& l : lanes_)
        h += (l.unit == kOnOff ? kOnOffLaneHeight : kLaneHeight) + 12;
    return std::max(h, int(kMinPlotHeight));
}

void ScopeWidget::updateAxes()
{
    const FrameRange w = model_.window();
    for (const Lane& l : lanes_) {
        l.rect->axis(QCPAxis::atBottom)->setRange(double(w.begin), double(w.end));
        const auto [lo, hi] = model_.yRange(l.unit);
        l.rect->axis(QCPAxis::atLeft)->setRange(lo, hi);
    }
    const auto [lo, hi] = model_.yRange();
    if (model_.autoRange()) {   // the range a switch to fixed would start from
        const QSignalBlocker b1(yMin_), b2(yMax_);
        yMin_->setValue(lo);
        yMax_->setValue(hi);
    }
    cursorLine_->setFrame(cursor_);
}

void ScopeWidget::replot() { plot_->replot(); }

QRect ScopeWidget::traceArea() const { return traceRect_->rect().translated(plot_->pos()); }

QRect ScopeWidget::laneArea() const { return laneRect_ ? laneRect_->rect().translated(plot_->pos()) : QRect(); }

QString ScopeWidget::cursorText() const
{
    if (!cursor_)
        return tr("Click the plot for the values at a frame.");
    const QString text = model_.cursorText(*cursor_);
    return text.isEmpty() ? tr("frame %1: no samples").arg(*cursor_) : text;
}

QString ScopeWidget::overrunText() const
{
    const QStringList lost = model_.overruns();
    return lost.isEmpty() ? QString() : tr("Overrun: %1").arg(lost.join(QStringLiteral(" | ")));
}

// ---- controls and mouse ---------------------------------------------------------------------

void ScopeWidget::setPaused(bool on)
{
    if (paused() != on) {
        model_.setFollowing(!on);
        emit pausedChanged(on);
    }
    updateControls();
    updateAxes();
    replot();
}

void ScopeWidget::setCursorFrame(std::optional<std::int64_t> frame)
{
    cursor_ = frame;
    readout_->setText(cursorText());
    cursorLine_->setFrame(cursor_);
    cursorLine_->redraw();   // the traces' layers as they are
}

void ScopeWidget::updateControls()
{
    const QSignalBlocker b1(pause_), b2(windowSeconds_);
    pause_->setChecked(paused());
    windowSeconds_->setValue(double(model_.windowFrames()) / rate_);
}

std::int64_t ScopeWidget::frameAtPixel(double x) const { return std::llround(plot_->xAxis->pixelToCoord(x)); }

void ScopeWidget::mousePressed(QMouseEvent* event)
{
    const QPointF pos = event->position();
    bool inLanes = laneRect_ && laneRect_->rect().contains(pos.toPoint());
    for (const Lane& l : lanes_)
        inLanes = inLanes || l.rect->rect().contains(pos.toPoint());
    if (!inLanes)
        return;
    if (event->button() == Qt::LeftButton) {
        drag_ = Drag::Cursor;
        setCursorFrame(frameAtPixel(pos.x()));
    } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        drag_ = Drag::Scroll;
        dragLastX_ = pos.x();
    }
}

void ScopeWidget::mouseMoved(QMouseEvent* event)
{
    const double x = event->position().x();
    if (drag_ == Drag::Cursor) {
        setCursorFrame(frameAtPixel(x));
    } else if (drag_ == Drag::Scroll) {
        const double framesPerPixel = double(model_.windowFrames()) / std::max(1, traceRect_->width());
        const auto frames = std::int64_t(std::llround((dragLastX_ - x) * framesPerPixel));
        if (frames != 0) {
            model_.scrollBy(frames);
            dragLastX_ -= double(frames) / framesPerPixel;
            const bool was = pause_->isChecked();
            updateControls();
            if (!was)
                emit pausedChanged(true);
            updateAxes();
            replot();
        }
    }
}

void ScopeWidget::mouseReleased(QMouseEvent*) { drag_ = Drag::None; }

void ScopeWidget::wheelTurned(QWheelEvent* event)
{
    const bool was = paused();
    const double steps = (event->angleDelta().y() != 0 ? event->angleDelta().y() : event->angleDelta().x()) / 120.0;
    if (steps == 0)
        return;
    if (event->modifiers() & Qt::ShiftModifier || event->angleDelta().y() == 0)
        model_.scrollBy(-std::llround(steps * double(model_.windowFrames()) / 10.0));
    else
        model_.zoomBy(std::pow(0.8, steps), frameAtPixel(event->position().x()));
    updateControls();
    if (!was)
        emit pausedChanged(true);
    updateAxes();
    replot();
    event->accept();
}

} // namespace kg::ui
