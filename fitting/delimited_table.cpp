#include "delimited_table.h"

#include "io/bounded_file.h"

#include <QFile>

#include <cmath>
#include <vector>

namespace kg::fitting {

namespace {

struct Cell {
    QString text;
    int column = 0;    // 1-based character column where the cell starts
};

QChar detectSeparator(const QString& header)
{
    int counts[3] = {0, 0, 0};
    const QChar seps[3] = {QLatin1Char(','), QLatin1Char(';'), QLatin1Char('\t')};
    bool quoted = false;
    for (QChar c : header) {
        if (c == QLatin1Char('"'))
            quoted = !quoted;
        else if (!quoted)
            for (int k = 0; k < 3; ++k)
                counts[k] += c == seps[k] ? 1 : 0;
    }
    int best = 0;
    for (int k = 1; k < 3; ++k)
        if (counts[k] > counts[best])
            best = k;
    return seps[best];
}

// Splits one line; false with *why for an unterminated quote.
bool splitLine(const QString& line, QChar sep, std::vector<Cell>* cells, QString* why, int* whyColumn)
{
    cells->clear();
    int i = 0;
    const int n = int(line.size());
    while (true) {
        Cell c;
        c.column = i + 1;
        while (i < n && line[i] == QLatin1Char(' '))
            ++i;
        if (i < n && line[i] == QLatin1Char('"')) {
            const int open = i;
            ++i;
            while (true) {
                if (i >= n) {
                    *why = QStringLiteral("unterminated quote");
                    *whyColumn = open + 1;
                    return false;
                }
                if (line[i] == QLatin1Char('"')) {
                    if (i + 1 < n && line[i + 1] == QLatin1Char('"')) {
                        c.text += QLatin1Char('"');
                        i += 2;
                        continue;
                    }
                    ++i;
                    break;
                }
                c.text += line[i++];
            }
            while (i < n && line[i] != sep)
                ++i;   // spaces after the closing quote
        } else {
            const int start = i;
            while (i < n && line[i] != sep)
                ++i;
            c.text = line.mid(start, i - start).trimmed();
        }
        cells->push_back(c);
        if (i >= n)
            return true;
        ++i;   // the separator
    }
}

bool isMissing(const QString& s)
{
    return s.isEmpty() || s.compare(QLatin1String("nan"), Qt::CaseInsensitive) == 0 || s == QLatin1String("NA") ||
           s == QLatin1String("-");
}

} // namespace

bool parseNumericColumns(const QByteArray& bytes, const QString& fileName, const QStringList& wanted,
                         NumericColumns* out, QString* error)
{
    QString text = QString::fromUtf8(bytes);
    if (text.startsWith(QChar(0xFEFF)))
        text.remove(0, 1);
    text.remove(QLatin1Char('\r'));
    const QStringList lines = text.split(QLatin1Char('\n'));
    auto fail = [&](int line, int column, const QString& what) {
        *error = column > 0 ? QStringLiteral("%1:%2:%3: %4").arg(fileName).arg(line).arg(column).arg(what)
                            : QStringLiteral("%1:%2: %3").arg(fileName).arg(line).arg(what);
        return false;
    };
    int h = 0;
    while (h < lines.size() && lines[h].trimmed().isEmpty())
        ++h;
    if (h == lines.size()) {
        *error = QStringLiteral("%1: empty: expected a header row of column names").arg(fileName);
        return false;
    }
    const QChar sep = detectSeparator(lines[h]);
    std::vector<Cell> cells;
    QString why;
    int whyColumn = 0;
    if (!splitLine(lines[h], sep, &cells, &why, &whyColumn))
        return fail(h + 1, whyColumn, why);
    NumericColumns r;
    for (const Cell& c : cells)
        r.available << c.text;
    std::vector<int> index;
    for (const QString& w : wanted) {
        const int k = int(r.available.indexOf(w));
        if (k < 0)
            return fail(h + 1, 0, QStringLiteral("no column '%1'; the columns are: %2")
                                             .arg(io::quoteInput(w), io::quoteInput(r.available.join(QLatin1String(", ")), 200)));
        index.push_back(k);
        r.names << w;
    }
    const int width = int(cells.size());
    std::vector<double> values;
    values.reserve(size_t(lines.size()) * index.size());
    int kept = 0;
    for (int l = h + 1; l < lines.size(); ++l) {
        if (lines[l].trimmed().isEmpty())
            continue;
        if (!splitLine(lines[l], sep, &cells, &why, &whyColumn))
            return fail(l + 1, whyColumn, why);
        if (int(cells.size()) != width)
            return fail(l + 1, 0, QStringLiteral("%1 cells, the header has %2").arg(cells.size()).arg(width));
        ++r.rowsRead;
        std::vector<double> row;
        bool missing = false;
        for (size_t j = 0; j < index.size(); ++j) {
            const Cell& c = cells[size_t(index[j])];
            if (isMissing(c.text)) {
                missing = true;
                break;
            }
            bool ok = false;
            const double v = c.text.toDouble(&ok);
            if (!ok || !std::isfinite(v))
                return fail(l + 1, c.column, QStringLiteral("column '%1' (%2): '%3' is not a number")
                                                 .arg(r.names[qsizetype(j)]).arg(index[j] + 1).arg(io::quoteInput(c.text)));
            if (std::abs(v) > kMaxTableMagnitude)
                return fail(l + 1, c.column, QStringLiteral("column '%1' (%2): %3 is beyond +-%4, the largest magnitude "
                                                            "a fit takes (give the column in a larger unit)")
                                                 .arg(r.names[qsizetype(j)]).arg(index[j] + 1).arg(io::quoteInput(c.text))
                                                 .arg(kMaxTableMagnitude, 0, 'g', 3));
            row.push_back(v);
        }
        if (missing) {
            if (r.skippedRows++ == 0)
                r.firstSkippedLine = l + 1;
            continue;
        }
        values.insert(values.end(), row.begin(), row.end());
        ++kept;
    }
    r.values.resize(kept, Eigen::Index(index.size()));
    for (int i = 0; i < kept; ++i)
        for (size_t j = 0; j < index.size(); ++j)
            r.values(i, Eigen::Index(j)) = values[size_t(i) * index.size() + j];
    *out = std::move(r);
    return true;
}

bool readNumericColumns(const QString& path, const QStringList& wanted, NumericColumns* out, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Recording, &bytes, error))
        return false;
    return parseNumericColumns(bytes, path, wanted, out, error);
}

} // namespace kg::fitting
