// The scope's cursor: a vertical line at a frame across the scope's lanes (the state
// lanes and every unit's traces), on its own buffered layer so moving it redraws only
// that layer (the traces' buffers are reused).
//
// Thread: GUI thread. Owned by the QCustomPlot (a QObject child); the axis and rects
// it is given must outlive it or be unset first (setRects({})).
#pragma once

#include <qcustomplot.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace kg::ui {

class ScopeCursor : public QCPLayerable {
public:
    ScopeCursor(QCustomPlot* plot, QCPAxis* timeAxis);

    // The rects it spans, top to bottom (it draws from the first's top to the last's bottom).
    void setRects(std::vector<QCPAxisRect*> rects) { rects_ = std::move(rects); }
    void setFrame(std::optional<std::int64_t> frame) { frame_ = frame; }
    // Redraws the cursor layer alone (the traces are unchanged).
    void redraw();

protected:
    void applyDefaultAntialiasingHint(QCPPainter* painter) const override;
    void draw(QCPPainter* painter) override;
    QRect clipRect() const override;

private:
    std::vector<QCPAxisRect*> rects_;
    QCPAxis* timeAxis_;
    std::optional<std::int64_t> frame_;
};

} // namespace kg::ui
