// Markdown pieces of fit reports (kinegraph-cli fit --report): tables and number
// formatting. Thread: pure functions, any thread.
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace kg::fitting {

// A GitHub-flavoured markdown table. Cells are escaped ('|' -> '\|', newlines ->
// spaces); a row shorter than the header is padded with empty cells.
class MarkdownTable {
public:
    explicit MarkdownTable(QStringList header, QString alignment = {});   // alignment: one of "lrc" per column (default: l)
    void addRow(QStringList cells);
    QString toString() const;                 // ends with a newline
    int rowCount() const { return int(rows_.size()); }

private:
    QStringList header_;
    QString align_;
    std::vector<QStringList> rows_;
};

// `v` with `significant` digits ('g' style, no exponent for moderate values);
// "-" for NaN / infinity.
QString formatSignificant(double v, int significant = 4);
// `v` with `decimals` places; "-" for NaN / infinity.
QString formatFixed(double v, int decimals = 3);

} // namespace kg::fitting
