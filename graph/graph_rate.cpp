#include "graph_rate.h"

#include <cmath>

namespace kg {

bool isGraphRate(double hz) { return std::isfinite(hz) && hz > 0 && hz <= kMaxGraphRate; }

QString graphRateRule() { return QStringLiteral("a number of Hz in (0, %1]").arg(kMaxGraphRate, 0, 'f', 0); }

std::optional<double> parseGraphRate(const QString& text, QString* why)
{
    bool ok = false;
    const double hz = text.trimmed().toDouble(&ok);
    if (ok && isGraphRate(hz))
        return hz;
    if (why)
        *why = QStringLiteral("'%1' is not a graph rate: expected %2").arg(text.left(40), graphRateRule());
    return std::nullopt;
}

std::int64_t frameAt(double seconds, double rate)
{
    if (!isGraphRate(rate) || !std::isfinite(seconds))
        return 0;
    return std::llround(seconds * rate);
}

} // namespace kg
