// The state timelines of a scope, drawn by QCustomPlot in their own axis rect above
// the traces: one lane per State probe, a coloured band per run of one state with its
// label ("front", "downswing") where it fits, and the probe's label at the lane's
// left. Time maps through the traces' key axis, so bands and traces line up.
//
// Thread: GUI thread. Owned by the QCustomPlot (a QObject child), deleted by the
// ScopeWidget when the scope has no State probe left. The model and axes must
// outlive it.
#pragma once

#include <qcustomplot.h>

namespace kg::ui {

class ScopeModel;

class StateLane : public QCPLayerable {
public:
    static constexpr int kLaneHeight = 22;   // pixels per State probe

    StateLane(QCustomPlot* plot, QCPAxisRect* rect, QCPAxis* timeAxis, const ScopeModel& model);

    QCPAxisRect* rect() const { return rect_; }

protected:
    void applyDefaultAntialiasingHint(QCPPainter* painter) const override;
    void draw(QCPPainter* painter) override;
    QRect clipRect() const override;

private:
    QCPAxisRect* rect_;
    QCPAxis* timeAxis_;
    const ScopeModel& model_;
};

} // namespace kg::ui
