#include "take_time_ticker.h"

#include <cmath>

namespace kg::ui {

double TakeTimeTicker::getTickStep(const QCPRange& frames)
{
    // The span the window shows, in seconds at the current rate: the step that gives
    // QCPAxisTicker's tick count over it.
    stepSeconds_ = QCPAxisTicker::getTickStep(QCPRange(frames.lower / rate_, frames.upper / rate_));
    return stepSeconds_ * rate_;
}

int TakeTimeTicker::getSubTickCount(double tickStepFrames) { return QCPAxisTicker::getSubTickCount(tickStepFrames / rate_); }

QVector<double> TakeTimeTicker::createTickVector(double tickStepFrames, const QCPRange& frames)
{
    if (timeline_.empty())
        return QCPAxisTicker::createTickVector(tickStepFrames, frames);
    QVector<double> ticks;
    const auto& segments = timeline_.segments();
    const int first = timeline_.segmentAt(frames.lower);
    const int last = timeline_.segmentAt(frames.upper);
    const double minGap = 0.5 * tickStepFrames;   // no crowding where segments are short
    for (int i = first; i <= last; ++i) {
        const TakeTimeline::Segment& s = segments[std::size_t(i)];
        const double from = i == first ? frames.lower : double(s.frame);
        const double to = i == last ? frames.upper : double(segments[std::size_t(i) + 1].frame);
        const double t0 = s.time + (from - double(s.frame)) * s.dt;
        const double t1 = s.time + (to - double(s.frame)) * s.dt;
        for (double k = std::ceil(t0 / stepSeconds_ - 1e-9); k * stepSeconds_ <= t1 + 1e-9; k += 1) {
            const double f = double(s.frame) + (k * stepSeconds_ - s.time) / s.dt;
            if (f >= to && i != last)
                break;   // belongs to the next segment
            if (!ticks.isEmpty() && f - ticks.last() < minGap)
                continue;
            ticks.append(f);
        }
    }
    return ticks;
}

QVector<double> TakeTimeTicker::createSubTickVector(int subTickCount, const QVector<double>& ticks)
{
    if (timeline_.empty())
        return QCPAxisTicker::createSubTickVector(subTickCount, ticks);
    // Between two ticks of one segment only (across a jump they would mark nothing).
    QVector<double> sub;
    for (qsizetype i = 0; i + 1 < ticks.size(); ++i) {
        if (timeline_.segmentAt(ticks[i]) != timeline_.segmentAt(ticks[i + 1]))
            continue;
        const double step = (ticks[i + 1] - ticks[i]) / (subTickCount + 1);
        for (int k = 1; k <= subTickCount; ++k)
            sub.append(ticks[i] + k * step);
    }
    return sub;
}

QString TakeTimeTicker::getTickLabel(double frame, const QLocale& locale, QChar formatChar, int precision)
{
    double seconds = secondsAt(frame);
    if (std::abs(seconds) < 1e-9)
        seconds = 0.0;   // no "-0" or "1e-17" at the origin
    // Round to the step's precision: a tick computed from the time reads back exact.
    seconds = std::round(seconds / stepSeconds_ * 1e6) / 1e6 * stepSeconds_;
    return QCPAxisTicker::getTickLabel(seconds, locale, formatChar, precision);
}

} // namespace kg::ui
