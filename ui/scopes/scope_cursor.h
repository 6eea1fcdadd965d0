// The scope's cursor: a vertical line at a frame across the traces and the state
// lanes, on its own buffered layer so moving it redraws only that layer (the traces'
// buffers are reused).
//
// Thread: GUI thread. Owned by the QCustomPlot (a QObject child); the axis and rects
// it is given must outlive it or be unset first (setLaneRect(nullptr)).
#pragma once

#include <qcustomplot.h>

#include <cstdint>
#include <optional>

namespace kg::ui {

class ScopeCursor : public QCPLayerable {
public:
    ScopeCursor(QCustomPlot* plot, QCPAxisRect* traces, QCPAxis* timeAxis);

    void setLaneRect(QCPAxisRect* lanes) { lanes_ = lanes; }
    void setFrame(std::optional<std::int64_t> frame) { frame_ = frame; }
    // Redraws the cursor layer alone (the traces are unchanged).
    void redraw();

protected:
    void applyDefaultAntialiasingHint(QCPPainter* painter) const override;
    void draw(QCPPainter* painter) override;
    QRect clipRect() const override;

private:
    QCPAxisRect* traces_;
    QCPAxisRect* lanes_ = nullptr;
    QCPAxis* timeAxis_;
    std::optional<std::int64_t> frame_;
};

} // namespace kg::ui
