// The scope's time axis ticks: the plot's x coordinates are frames (ScopeModel's
// time), the ticks sit at round seconds of run time (frame / rate: 0.5 s, 1 s,
// 2 s, ... apart, as many as QCPAxisTicker's tick count asks for) and are labelled
// in seconds. Run time counts the frames cooked since the run began, so it never
// jumps back when the transport seeks or loops; the cursor readout gives the take
// time of the sample under it.
//
// Thread: GUI thread. Shared by the axes of a scope's lanes (QSharedPointer).
#pragma once

#include <qcustomplot.h>

namespace kg::ui {

class SecondsTicker : public QCPAxisTicker {
public:
    void setRate(double hz) { rate_ = hz; }   // > 0 (the caller checks)
    double rate() const { return rate_; }

protected:
    double getTickStep(const QCPRange& frames) override;
    int getSubTickCount(double tickStepFrames) override;
    QString getTickLabel(double frame, const QLocale& locale, QChar formatChar, int precision) override;

private:
    double rate_ = 240.0;
};

} // namespace kg::ui
