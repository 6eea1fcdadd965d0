// One scope on screen: a ScopeModel drawn with QCustomPlot. Top to bottom: the state
// timelines (state_lane.h), one lane per State probe; then one value lane per unit
// (ScopeModel::units(): deg, Hz, m, on/off, joints, ...; the first trace of a unit
// makes its lane), each with its own Y axis named by the unit and auto-ranged over
// its own traces (on/off lanes: 0 and 1, ticked off / on), and its legend (probe
// label and channel, colours of scope_palette) to the right of the lane, outside
// the plotted area, so no trace is covered. All lanes share the time axis, labelled
// in seconds of take time under the lowest lane (take_time_ticker.h: the time each
// frame was cooked at, restarting where a loop or seek jumped), and a cursor with
// the values at its frame. Controls: Pause (freeze the window; data keeps arriving),
// Auto Y or a fixed range (for every lane but on/off ones), the window length; in
// the plot, click or drag with the left button places the cursor, the wheel zooms in
// time about the mouse, Shift + wheel scrolls, right or middle drag scrolls
// (scrolling or zooming pauses).
//
// Size: minimumSizeHint() leaves the plot at least kMinPlotHeight pixels (more with
// many lanes), sizeHint() kPlotHeight, so a dock opens with a readable plot.
//
// Data: takeNewSamples() copies the samples the histories gained since the last copy
// into the plot (the model's sources must be set first) and drops what the histories
// discarded, so the plot holds what the histories hold, at most their cap; refresh()
// does that and redraws (ScopePanel calls it on GraphRuntime::statusChanged).
// resetData() starts the copy over (the runtime was replaced). Plot x coordinates
// are frames (the model's time); only the axis labels are seconds.
//
// Thread: GUI thread. Owns its model and plot.
#pragma once

#include "scope_model.h"

#include <qcustomplot.h>   // QCPGraphData, held by value

#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QMouseEvent;
class QToolButton;
class QWheelEvent;

namespace kg::ui {

class ScopeCursor;
class TakeTimeTicker;
class StateLane;

class ScopeWidget : public QWidget {
    Q_OBJECT
public:
    explicit ScopeWidget(QWidget* parent = nullptr);
    ~ScopeWidget() override;

    ScopeModel& model() { return model_; }
    const ScopeModel& model() const { return model_; }

    // After adding or removing probes of the model: rebuilds the traces and lanes.
    void probesChanged();
    void takeNewSamples();
    void refresh();
    void resetData();

    // Pixels of the plot (lanes and time axis): at least kMinPlotHeight (more with many
    // lanes), kPlotHeight in the size hint.
    static constexpr int kMinPlotHeight = 210;
    static constexpr int kPlotHeight = 300;
    static constexpr int kLaneHeight = 60;         // a value lane's least height
    static constexpr int kOnOffLaneHeight = 36;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    // The graph rate (Hz): converts the window length control's seconds to frames,
    // and the time axis' frames to seconds.
    void setFrameRate(double hz);
    double frameRate() const { return rate_; }

    bool paused() const { return !model_.following(); }
    void setPaused(bool on);
    std::optional<std::int64_t> cursorFrame() const { return cursor_; }
    void setCursorFrame(std::optional<std::int64_t> frame);
    QString cursorText() const;            // what the readout shows
    QString overrunText() const;           // the overrun line (empty when none)

    // For tests and the bench: the plot, the traces' pixel area (widget coordinates),
    // and how many samples trace `trace` has in the plot.
    QCustomPlot* plot() const { return plot_; }
    QRect traceArea() const;               // the first value lane's
    QRect laneArea() const;                // empty when the scope has no State probe
    int plottedSamples(int trace) const;

signals:
    void pausedChanged(bool paused);

private:
    struct Mirror {                        // what the plot holds of one probe
        const ProbeHistory* history = nullptr;
        std::optional<std::int64_t> lastFrame;
        std::vector<QCPGraph*> graphs;     // one per channel
    };
    struct Lane {                          // the traces of one unit
        QString unit;
        QCPAxisRect* rect = nullptr;       // traceRect_ for the first
        QCPLegend* legend = nullptr;       // right of the rect; none while it has no trace
    };
    void syncLanes();
    void rebuildLayout();
    void styleLane(Lane& lane, bool lowest);
    int minimumPlotHeight() const;
    void copyNewSamples(int probe, Mirror& m);
    void extendTimeline();   // the ticker's frames -> take time, from the first probe's history
    void updateAxes();
    void replot();
    void mousePressed(QMouseEvent* event);
    void mouseMoved(QMouseEvent* event);
    void mouseReleased(QMouseEvent* event);
    void wheelTurned(QWheelEvent* event);
    std::int64_t frameAtPixel(double x) const;
    void updateControls();

    ScopeModel model_;
    std::vector<Mirror> mirrors_;          // per model probe
    QCustomPlot* plot_ = nullptr;
    QCPAxisRect* traceRect_ = nullptr;     // the first value lane (plot_->xAxis, plot_->yAxis)
    std::vector<Lane> lanes_;              // top to bottom
    QSharedPointer<TakeTimeTicker> ticker_;
    const ProbeHistory* timelineSource_ = nullptr;   // the history extendTimeline() reads
    std::optional<std::int64_t> timelineLast_;       // its last frame taken
    QCPAxisRect* laneRect_ = nullptr;      // only while there are State probes
    StateLane* lane_ = nullptr;
    QCPMarginGroup* margins_ = nullptr;
    ScopeCursor* cursorLine_ = nullptr;
    QToolButton* pause_ = nullptr;
    QCheckBox* autoY_ = nullptr;
    QDoubleSpinBox* yMin_ = nullptr;
    QDoubleSpinBox* yMax_ = nullptr;
    QDoubleSpinBox* windowSeconds_ = nullptr;
    QLabel* readout_ = nullptr;
    QLabel* overrun_ = nullptr;
    std::optional<std::int64_t> cursor_;
    double rate_ = 240.0;
    enum class Drag { None, Cursor, Scroll } drag_ = Drag::None;
    double dragLastX_ = 0;
    std::vector<QVector<QCPGraphData>> buffers_;   // one per channel, reused per copy
    std::vector<QCPGraphData*> out_;
    std::vector<double> sample_;
};

} // namespace kg::ui
