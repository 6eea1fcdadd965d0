#include "probe_csv.h"

#include <algorithm>
#include <charconv>

namespace kg {

QString ProbeCsvWriter::formatNumber(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return QString::fromLatin1(buf, int(r.ptr - buf));
}

bool ProbeCsvWriter::open(const QString& path, const std::vector<Column>& columns, QString* error)
{
    columns_ = columns;
    file_.setFileName(path);
    if (!file_.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, file_.errorString());
        return false;
    }
    out_.setDevice(&file_);
    std::vector<std::pair<QString, TypeId>> probes;
    std::size_t width = 0;
    for (const Column& c : columns_) {
        probes.emplace_back(c.label, c.ring->type());
        width = std::max<std::size_t>(width, std::size_t(TypeTable::instance().find(c.ring->type())->columns.size()));
    }
    buffer_.resize(width);
    out_ << header(probes) << '\n';
    return true;
}

QString ProbeCsvWriter::header(const std::vector<std::pair<QString, TypeId>>& probes)
{
    QStringList cells{"frame", "time"};
    for (const auto& [label, type] : probes)
        if (const TypeInfo* t = TypeTable::instance().find(type))
            for (const QString& suffix : t->columns)
                cells << (suffix.isEmpty() ? label : label + '.' + suffix);
    return cells.join(',');
}

std::size_t ProbeCsvWriter::drain()
{
    if (columns_.empty())
        return 0;
    std::size_t rows = columns_.front().ring->available();
    for (const Column& c : columns_)
        rows = std::min(rows, c.ring->available());
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t i = 0; i < columns_.size(); ++i) {
            const Column& c = columns_[i];
            const TypeInfo* t = TypeTable::instance().find(c.ring->type());
            c.ring->drain(
                [&](std::int64_t frame, double time, const void* value) {
                    if (i == 0)
                        out_ << frame << ',' << formatNumber(time);
                    t->toColumns(value, buffer_.data());
                    for (qsizetype k = 0; k < t->columns.size(); ++k)
                        out_ << ',' << formatNumber(buffer_[size_t(k)]);
                },
                1);
        }
        out_ << '\n';
    }
    return rows;
}

bool ProbeCsvWriter::close(QString* error)
{
    out_.flush();
    const bool ok = file_.error() == QFileDevice::NoError;
    if (!ok && error)
        *error = QStringLiteral("%1: write failed: %2").arg(file_.fileName(), file_.errorString());
    file_.close();
    return ok;
}

} // namespace kg

namespace kg {

bool writeProbeHistoriesCsv(const QString& path, const std::vector<ProbeHistoryColumn>& columns, QString* error,
                            std::size_t* rows)
{
    auto fail = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    std::vector<std::pair<QString, TypeId>> probes;
    for (const ProbeHistoryColumn& c : columns) {
        if (!c.history)
            return fail(QStringLiteral("%1: cannot export %2: no recorded samples (probe not running)").arg(path, c.label));
        probes.emplace_back(c.label, c.history->type());
    }
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        return fail(QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()));
    QTextStream out(&file);
    out << ProbeCsvWriter::header(probes) << '\n';
    // Walk the histories in step: a row where all stand at the same frame; otherwise
    // the ones behind move on.
    std::vector<std::size_t> at(columns.size(), 0);
    std::size_t written = 0;
    auto done = [&] {
        for (std::size_t i = 0; i < columns.size(); ++i)
            if (at[i] >= columns[i].history->size())
                return true;
        return columns.empty();
    };
    while (!done()) {
        std::int64_t frame = columns[0].history->frame(at[0]);
        for (std::size_t i = 1; i < columns.size(); ++i)
            frame = std::max(frame, columns[i].history->frame(at[i]));
        bool aligned = true;
        for (std::size_t i = 0; i < columns.size(); ++i) {
            const ProbeHistory& h = *columns[i].history;
            while (at[i] < h.size() && h.frame(at[i]) < frame)
                ++at[i];
            aligned = aligned && at[i] < h.size() && h.frame(at[i]) == frame;
        }
        if (!aligned)
            continue;
        out << frame << ',' << ProbeCsvWriter::formatNumber(columns[0].history->time(at[0]));
        for (std::size_t i = 0; i < columns.size(); ++i) {
            const ProbeHistory& h = *columns[i].history;
            const double* v = h.values(at[i]);
            for (int k = 0; k < h.columns(); ++k)
                out << ',' << ProbeCsvWriter::formatNumber(v[k]);
            ++at[i];
        }
        out << '\n';
        ++written;
    }
    out.flush();
    if (file.error() != QFileDevice::NoError)
        return fail(QStringLiteral("%1: write failed: %2").arg(path, file.errorString()));
    if (rows)
        *rows = written;
    return true;
}

} // namespace kg
