// The scope's time axis ticks: the plot's x coordinates are frames (ScopeModel's
// time), the ticks sit at round seconds of take time (0.5 s, 1 s, 2 s, ... apart, as
// many as QCPAxisTicker's tick count asks for) and are labelled with it: the time
// the transport showed when that frame was cooked (take_timeline.h). Where the take
// time jumps (a loop, a seek) the ticks start again from the new time, and a rate
// change keeps every older sample at the time it was recorded at. With no samples
// yet the ticks are run time (frame / rate).
//
// Thread: GUI thread. Shared by the axes of a scope's lanes (QSharedPointer); it owns
// the timeline the scope fills (timeline()), so the axes never outlive it.
#pragma once

#include "take_timeline.h"

#include <qcustomplot.h>

namespace kg::ui {

class TakeTimeTicker : public QCPAxisTicker {
public:
    void setRate(double hz) { rate_ = hz; }   // > 0 (the caller checks)
    double rate() const { return rate_; }
    TakeTimeline& timeline() { return timeline_; }
    const TakeTimeline& timeline() const { return timeline_; }

protected:
    double getTickStep(const QCPRange& frames) override;
    int getSubTickCount(double tickStepFrames) override;
    QString getTickLabel(double frame, const QLocale& locale, QChar formatChar, int precision) override;
    QVector<double> createTickVector(double tickStepFrames, const QCPRange& frames) override;
    QVector<double> createSubTickVector(int subTickCount, const QVector<double>& ticks) override;

private:
    double secondsAt(double frame) const { return timeline_.empty() ? frame / rate_ : timeline_.timeAt(frame); }

    double rate_ = 240.0;
    double stepSeconds_ = 1.0;   // of the last getTickStep
    TakeTimeline timeline_;
};

} // namespace kg::ui
