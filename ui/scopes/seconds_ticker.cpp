#include "seconds_ticker.h"

#include <cmath>

namespace kg::ui {

double SecondsTicker::getTickStep(const QCPRange& frames)
{
    const double seconds = QCPAxisTicker::getTickStep(QCPRange(frames.lower / rate_, frames.upper / rate_));
    return seconds * rate_;
}

int SecondsTicker::getSubTickCount(double tickStepFrames) { return QCPAxisTicker::getSubTickCount(tickStepFrames / rate_); }

QString SecondsTicker::getTickLabel(double frame, const QLocale& locale, QChar formatChar, int precision)
{
    double seconds = frame / rate_;
    if (std::abs(seconds) < 1e-9)
        seconds = 0.0;   // no "-0" or "1e-17" at the origin
    return QCPAxisTicker::getTickLabel(seconds, locale, formatChar, precision);
}

} // namespace kg::ui
