#include "report.h"

#include <cmath>

namespace kg::fitting {

namespace {

QString escapeCell(QString s)
{
    s.replace(QLatin1Char('|'), QLatin1String("\\|"));
    s.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return s;
}

QString rowText(const QStringList& cells)
{
    QStringList e;
    for (const QString& c : cells)
        e << escapeCell(c);
    return QStringLiteral("| %1 |\n").arg(e.join(QLatin1String(" | ")));
}

} // namespace

MarkdownTable::MarkdownTable(QStringList header, QString alignment) : header_(std::move(header)), align_(std::move(alignment)) {}

void MarkdownTable::addRow(QStringList cells)
{
    while (cells.size() < header_.size())
        cells << QString();
    rows_.push_back(std::move(cells));
}

QString MarkdownTable::toString() const
{
    QString out = rowText(header_);
    QStringList rule;
    for (int j = 0; j < header_.size(); ++j) {
        const QChar a = j < align_.size() ? align_[j] : QLatin1Char('l');
        rule << (a == QLatin1Char('r') ? QStringLiteral("---:") : a == QLatin1Char('c') ? QStringLiteral(":---:") : QStringLiteral("---"));
    }
    out += QStringLiteral("|%1|\n").arg(rule.join(QLatin1Char('|')));
    for (const QStringList& r : rows_)
        out += rowText(r);
    return out;
}

QString formatSignificant(double v, int significant)
{
    if (!std::isfinite(v))
        return QStringLiteral("-");
    return QString::number(v, 'g', significant);
}

QString formatFixed(double v, int decimals)
{
    if (!std::isfinite(v))
        return QStringLiteral("-");
    return QString::number(v, 'f', decimals);
}

} // namespace kg::fitting
