#include "strd_file.h"

#include "io/bounded_file.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>

namespace kg::fitting {

namespace {

struct Reader {
    QString path;
    QStringList lines;       // 0-based; line k is lines[k - 1]
    QString* error;

    bool fail(int line, const QString& what) const
    {
        *error = line > 0 ? QStringLiteral("%1:%2: %3").arg(path).arg(line).arg(what) : QStringLiteral("%1: %2").arg(path, what);
        return false;
    }

    // The first line matching `re` (1-based; 0 if none) within [from, to].
    int find(const QRegularExpression& re, int from, int to, QRegularExpressionMatch* m) const
    {
        for (int k = std::max(from, 1); k <= std::min<int>(to, int(lines.size())); ++k) {
            *m = re.match(lines[k - 1]);
            if (m->hasMatch())
                return k;
        }
        return 0;
    }
};

bool number(const QString& text, double* out)
{
    bool ok = false;
    *out = text.toDouble(&ok);
    return ok;
}

// The B-lines, the residual standard deviation and R-squared of lines [from, to].
bool readCertifiedValues(const Reader& r, int certFrom, int certTo, StrdDataset& d)
{
    QRegularExpressionMatch m;
    static const QRegularExpression bRe(QStringLiteral("^\\s*B(\\d+)\\s+(\\S+)\\s+(\\S+)\\s*$"));
    static const QRegularExpression sdRe(QStringLiteral("^\\s*Standard Deviation\\s+(\\S+)\\s*$"));
    static const QRegularExpression r2Re(QStringLiteral("^\\s*R-Squared\\s+(\\S+)\\s*$"));
    bool haveSd = false, haveR2 = false;
    for (int k = certFrom; k <= certTo; ++k) {
        const QString& line = r.lines[k - 1];
        double a = 0, b = 0;
        if ((m = bRe.match(line)).hasMatch()) {
            if (!number(m.captured(2), &a) || !number(m.captured(3), &b))
                return r.fail(k, QStringLiteral("B-line estimate '%1' or standard deviation '%2' is not a number")
                                     .arg(m.captured(2), m.captured(3)));
            const int index = m.captured(1).toInt();
            if (!d.parameterIndex.empty() && index != d.parameterIndex.back() + 1)
                return r.fail(k, QStringLiteral("B%1 follows B%2").arg(index).arg(d.parameterIndex.back()));
            d.parameterIndex.push_back(index);
            d.estimates.push_back(a);
            d.standardDeviations.push_back(b);
        } else if ((m = sdRe.match(line)).hasMatch()) {
            if (!number(m.captured(1), &d.residualSd))
                return r.fail(k, QStringLiteral("residual standard deviation '%1' is not a number").arg(m.captured(1)));
            haveSd = true;
        } else if ((m = r2Re.match(line)).hasMatch()) {
            if (!number(m.captured(1), &d.r2))
                return r.fail(k, QStringLiteral("R-squared '%1' is not a number").arg(m.captured(1)));
            haveR2 = true;
        }
    }
    if (d.parameterIndex.empty())
        return r.fail(certFrom, QStringLiteral("no B-lines (parameter estimates) in lines %1-%2").arg(certFrom).arg(certTo));
    if (!haveSd || !haveR2)
        return r.fail(certFrom, QStringLiteral("no residual standard deviation or R-squared in lines %1-%2").arg(certFrom).arg(certTo));
    return true;
}

// d.observations rows of y and d.predictors values from line `dataFrom` on.
bool readDataRows(const Reader& r, int dataFrom, StrdDataset& d)
{
    const int rows = d.observations;
    d.y.resize(rows);
    d.x.resize(rows, d.predictors);
    for (int i = 0; i < rows; ++i) {
        const int k = dataFrom + i;
        const QStringList cells = r.lines[k - 1].split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
        if (cells.size() != d.predictors + 1)
            return r.fail(k, QStringLiteral("%1 values, expected %2 (y and %3 predictors)").arg(cells.size()).arg(d.predictors + 1).arg(d.predictors));
        for (int j = 0; j <= d.predictors; ++j) {
            double v = 0;
            if (!number(cells[j], &v))
                return r.fail(k, QStringLiteral("value %1 '%2' is not a number").arg(j + 1).arg(cells[j]));
            if (j == 0)
                d.y(i) = v;
            else
                d.x(i, j - 1) = v;
        }
    }
    return true;
}

} // namespace

int StrdDataset::polynomialDegree() const
{
    if (predictors != 1 || parameterIndex.empty())
        return 0;
    return *std::max_element(parameterIndex.begin(), parameterIndex.end());
}

bool readStrdFile(const QString& path, StrdDataset* out, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Reference, &bytes, error))
        return false;
    QString text = QString::fromLatin1(bytes);
    text.remove(QLatin1Char('\r'));
    Reader r{path, text.split(QLatin1Char('\n')), error};
    const int last = int(r.lines.size());
    StrdDataset d;
    d.name = QFileInfo(path).completeBaseName();
    QRegularExpressionMatch m;

    static const QRegularExpression certRe(QStringLiteral("Certified Values\\s*\\(lines\\s+(\\d+)\\s+to\\s+(\\d+)\\)"));
    static const QRegularExpression dataRe(QStringLiteral("^\\s*Data\\s*\\(lines\\s+(\\d+)\\s+to\\s+(\\d+)\\)"));
    const int certLine = r.find(certRe, 1, 20, &m);
    if (certLine == 0)
        return r.fail(0, QStringLiteral("no 'Certified Values (lines A to B)' in the File Format header"));
    const int certFrom = m.captured(1).toInt(), certTo = m.captured(2).toInt();
    const int dataLine = r.find(dataRe, certLine + 1, certLine + 3, &m);
    if (dataLine == 0)
        return r.fail(certLine + 1, QStringLiteral("no 'Data (lines A to B)' after the certified values' line range"));
    const int dataFrom = m.captured(1).toInt(), dataTo = m.captured(2).toInt();
    if (certFrom < 1 || certTo < certFrom || dataFrom <= certTo || dataTo < dataFrom || dataTo > last)
        return r.fail(dataLine, QStringLiteral("line ranges %1-%2 and %3-%4 do not fit a file of %5 lines")
                                    .arg(certFrom).arg(certTo).arg(dataFrom).arg(dataTo).arg(last));

    static const QRegularExpression predRe(QStringLiteral("^\\s*(?:Data:)?\\s*(\\d+)\\s+Predictor Variables?"));
    static const QRegularExpression obsRe(QStringLiteral("^\\s*(\\d+)\\s+Observations"));
    static const QRegularExpression parRe(QStringLiteral("^\\s*(\\d+)\\s+Parameters?\\b"));
    const int predLine = r.find(predRe, 1, certFrom - 1, &m);
    if (predLine == 0)
        return r.fail(0, QStringLiteral("no 'N Predictor Variable' line before the certified values"));
    d.predictors = m.captured(1).toInt();
    const int obsLine = r.find(obsRe, 1, certFrom - 1, &m);
    if (obsLine == 0)
        return r.fail(0, QStringLiteral("no 'N Observations' line before the certified values"));
    d.observations = m.captured(1).toInt();
    const int parLine = r.find(parRe, 1, certFrom - 1, &m);
    if (parLine == 0)
        return r.fail(0, QStringLiteral("no 'N Parameters' line before the certified values"));
    const int parameters = m.captured(1).toInt();

    if (!readCertifiedValues(r, certFrom, certTo, d))
        return false;
    if (int(d.estimates.size()) != parameters)
        return r.fail(parLine, QStringLiteral("%1 parameters stated, %2 B-lines certified").arg(parameters).arg(d.estimates.size()));
    d.intercept = d.parameterIndex.front() == 0;

    // Column names: the "Data:" line just above the rows.
    if (dataFrom >= 2) {
        QString header = r.lines[dataFrom - 2].trimmed();
        if (header.startsWith(QLatin1String("Data:")))
            d.columns = header.mid(5).split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
    }
    if (d.columns.size() != d.predictors + 1) {
        d.columns = QStringList{QStringLiteral("y")};
        for (int j = 1; j <= d.predictors; ++j)
            d.columns << (d.predictors == 1 ? QStringLiteral("x") : QStringLiteral("x%1").arg(j));
    }

    const int rows = dataTo - dataFrom + 1;
    if (rows != d.observations)
        return r.fail(obsLine, QStringLiteral("%1 observations stated, lines %2-%3 hold %4").arg(d.observations).arg(dataFrom).arg(dataTo).arg(rows));
    if (!readDataRows(r, dataFrom, d))
        return false;
    for (int k = dataTo + 1; k <= last; ++k)
        if (!r.lines[k - 1].trimmed().isEmpty())
            return r.fail(k, QStringLiteral("text after the data rows (lines %1-%2)").arg(dataFrom).arg(dataTo));
    *out = std::move(d);
    return true;
}

} // namespace kg::fitting
