// parseTake / loadTake: the take CSV reader (format and rules in take.h).
#include "take.h"

#include "io/bounded_file.h"
#include "io/input_bounds.h"
#include "io/text_lines.h"

#include <charconv>
#include <cmath>

namespace kg::take {

namespace {

const char* kSuffixes[] = {"px", "py", "pz", "qw", "qx", "qy", "qz", "valid"};
constexpr int kColumnsPerTracker = 8;
constexpr int kQw = 3, kValid = 7;

struct TakeError {
    QString message;   // without the "FILE:LINE: " prefix
};

QString q(std::string_view s) { return io::quoteInput(QByteArray::fromRawData(s.data(), qsizetype(s.size()))); }
QString num(double v) { return QString::number(v, 'g', 6); }

bool validTrackerName(std::string_view n)
{
    if (n.empty() || !((n[0] >= 'a' && n[0] <= 'z') || n[0] == '_'))
        return false;
    for (char c : n)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
            return false;
    return true;
}

// Splits at ',' and trims each cell (views into `line`).
void splitCells(std::string_view line, std::vector<std::string_view>& out)
{
    out.clear();
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        out.push_back(io::trimmed(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
        if (comma == std::string_view::npos)
            return;
        start = comma + 1;
    }
}

class TakeParser {
public:
    explicit TakeParser(Take& take) : t_(take) {}

    // One line (trimmed, not blank). Throws TakeError.
    void line(std::string_view l)
    {
        if (!sawHeader_ && l.front() == '#')
            meta(io::trimmed(l.substr(1)));
        else if (!sawHeader_)
            header(l);
        else
            row(l);
    }

    // After the last line; throws TakeError naming what is missing.
    void finish() const
    {
        if (!sawMagic_)
            throw TakeError{QStringLiteral("not a Kinegraph take (expected '# kinegraph-take 1' first)")};
        if (!sawHeader_)
            throw TakeError{QStringLiteral("no header line")};
    }

    // True when `l`, a data row, is what a write cut off mid-line leaves: fewer cells
    // than the header (or an empty last cell), every cell but the last a number and
    // the last the start of one (digits, '.', 'e', signs). parseTake asks for the
    // last line of a file without a final line end only; anything else there is
    // parsed as a row (and its error reported).
    bool incompleteRow(std::string_view l)
    {
        if (!sawHeader_)
            return false;
        splitCells(l, cells_);
        if (!(cells_.size() < values_.size() || (cells_.size() == values_.size() && cells_.back().empty())))
            return false;
        for (std::size_t c = 0; c + 1 < cells_.size(); ++c) {
            double v = 0;
            const std::string_view cell = cells_[c];
            const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
            if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
                return false;
        }
        for (char ch : cells_.back())
            if (!((ch >= '0' && ch <= '9') || ch == '.' || ch == 'e' || ch == 'E' || ch == '+' || ch == '-'))
                return false;
        return true;
    }
    std::size_t columnCount() const { return values_.size(); }
    std::size_t lastCellCount() const { return cells_.size(); }

private:
    void meta(std::string_view m)
    {
        const std::size_t space = m.find_first_of(" \t");
        const std::string_view key = m.substr(0, space);
        const std::string_view value = space == m.npos ? std::string_view() : io::trimmed(m.substr(space));
        if (!sawMagic_ && key != "kinegraph-take")
            throw TakeError{QStringLiteral("not a Kinegraph take (expected '# kinegraph-take 1' first)")};
        if (key == "kinegraph-take") {
            int version = 0;
            const auto r = std::from_chars(value.data(), value.data() + value.size(), version);
            if (r.ec != std::errc() || r.ptr != value.data() + value.size() || version < 1 || version > kTakeFormatVersion)
                throw TakeError{QStringLiteral("take format version '%1' is not one this build reads (1..%2)")
                                    .arg(q(value)).arg(kTakeFormatVersion)};
            sawMagic_ = true;
        } else if (key == "rate") {
            if (sawRate_)
                throw TakeError{QStringLiteral("a second '# rate' line")};
            double rate = 0.0;
            const auto r = std::from_chars(value.data(), value.data() + value.size(), rate);
            if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(rate)
                || rate < io::kMinRateHz || rate > io::kMaxRateHz)
                throw TakeError{QStringLiteral("rate '%1' is not a number of Hz from %2 to %3")
                                    .arg(q(value), num(io::kMinRateHz), num(io::kMaxRateHz))};
            t_.rate = rate;
            sawRate_ = true;
        } else if (key == "source") {
            t_.source = QString::fromUtf8(value.data(), qsizetype(value.size()));
        }
    }

    void header(std::string_view l)
    {
        if (!sawMagic_)
            throw TakeError{QStringLiteral("not a Kinegraph take (expected '# kinegraph-take 1' first)")};
        if (!sawRate_)
            throw TakeError{QStringLiteral("no '# rate HZ' line before the header (the take's frame rate, %1 to %2 Hz)")
                                .arg(num(io::kMinRateHz), num(io::kMaxRateHz))};
        splitCells(l, cells_);
        const int n = int(cells_.size());
        if (cells_[0] != "time" || (n - 1) % kColumnsPerTracker != 0)
            throw TakeError{QStringLiteral("header must be 'time' then 8 columns per tracker (%1 columns given)").arg(n)};
        for (int t = 0; t < (n - 1) / kColumnsPerTracker; ++t) {
            const int first = 1 + t * kColumnsPerTracker;
            const std::string_view cell = cells_[size_t(first)];
            const std::string_view name = cell.substr(0, cell.find('.'));
            const QString qname = QString::fromUtf8(name.data(), qsizetype(name.size()));
            if (!validTrackerName(name) || t_.trackers.contains(qname))
                throw TakeError{QStringLiteral("column %1: bad or duplicate tracker name '%2'").arg(first + 1).arg(q(name))};
            for (int k = 0; k < kColumnsPerTracker; ++k) {
                const QString want = qname + '.' + kSuffixes[k];
                const std::string_view have = cells_[size_t(first + k)];
                if (QByteArray::fromRawData(have.data(), qsizetype(have.size())) != want.toUtf8())
                    throw TakeError{QStringLiteral("column %1: expected '%2', found '%3'").arg(first + k + 1).arg(io::quoteInput(want), q(have))};
            }
            t_.addTracker(qname);
        }
        sawHeader_ = true;
        values_.resize(size_t(n));
    }

    QString column(int c) const
    {
        const QString name = c == 0 ? QStringLiteral("time")
                                    : t_.trackers[(c - 1) / kColumnsPerTracker] + '.' + kSuffixes[(c - 1) % kColumnsPerTracker];
        return QStringLiteral("column %1 (%2)").arg(c + 1).arg(name);
    }

    void row(std::string_view l)
    {
        splitCells(l, cells_);
        const int expected = int(values_.size());
        if (int(cells_.size()) != expected)
            throw TakeError{QStringLiteral("%1 values, expected %2").arg(cells_.size()).arg(expected)};
        for (int c = 0; c < expected; ++c) {
            const std::string_view cell = cells_[size_t(c)];
            double& v = values_[size_t(c)];
            const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
            if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
                throw TakeError{QStringLiteral("%1: '%2' is not a number").arg(column(c), q(cell))};
        }
        const double time = values_[0];
        if (!std::isfinite(time) || std::abs(time) > io::kMaxAbsTimeS)
            throw TakeError{QStringLiteral("%1: '%2' is not a time within +-%3 s").arg(column(0), q(cells_[0]), num(io::kMaxAbsTimeS))};
        // Times increase, by at most kMaxTakeGapS: a repeated time (a take whose times are
        // all 0) or a jump (a time of 1e6 s) would freeze the pose, not play it.
        if (!t_.times.empty()) {
            const double previous = t_.times.back();
            if (time < previous)
                throw TakeError{QStringLiteral("%1: '%2' goes back from the previous frame's %3 s (times must increase)")
                                    .arg(column(0), q(cells_[0]), num(previous))};
            if (time == previous)
                throw TakeError{QStringLiteral("%1: '%2' repeats the previous frame's time (times must increase)")
                                    .arg(column(0), q(cells_[0]))};
            if (time - previous > io::kMaxTakeGapS)
                throw TakeError{QStringLiteral("%1: '%2' is %3 s after the previous frame's %4 s: a gap above %5 s "
                                               "(a take's frames come at its rate; split the take there)")
                                    .arg(column(0), q(cells_[0]), num(time - previous), num(previous), num(io::kMaxTakeGapS))};
        }
        t_.addFrame(time);
        for (int t = 0; t < int(t_.trackers.size()); ++t)
            sample(t, time);
    }

    // The last frame's sample of tracker t from values_.
    void sample(int t, double time)
    {
        const int c0 = 1 + t * kColumnsPerTracker;
        const double* p = values_.data() + c0;
        TrackerSample& s = t_.samples[size_t(t)].back();
        s.timestamp = time;
        if (p[kValid] != 0.0 && p[kValid] != 1.0)
            throw TakeError{QStringLiteral("%1: '%2' is not 0 or 1").arg(column(c0 + kValid), q(cells_[size_t(c0 + kValid)]))};
        s.valid = p[kValid] == 1.0;
        s.quality = s.valid ? 1.0f : 0.0f;
        if (!s.valid)
            return;   // an invalid sample's pose is ignored (it may hold anything)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(p[k]) || std::abs(p[k]) > io::kMaxAbsPositionM)
                throw TakeError{QStringLiteral("%1: '%2' is not a position within +-%3 m")
                                    .arg(column(c0 + k), q(cells_[size_t(c0 + k)]), num(io::kMaxAbsPositionM))};
        const Quat rot(p[kQw], p[kQw + 1], p[kQw + 2], p[kQw + 3]);
        const double norm = rot.coeffs().allFinite() ? rot.coeffs().stableNorm() : NAN;
        if (!(std::abs(norm - 1.0) <= io::kUnitQuatTolerance))
            throw TakeError{QStringLiteral("columns %1-%2 (%3.qw..qz): quaternion ('%4', '%5', '%6', '%7') has "
                                           "length %8, not 1 within %9")
                                .arg(c0 + kQw + 1).arg(c0 + kQw + 4).arg(t_.trackers[t])
                                .arg(q(cells_[size_t(c0 + kQw)]), q(cells_[size_t(c0 + kQw + 1)]),
                                     q(cells_[size_t(c0 + kQw + 2)]), q(cells_[size_t(c0 + kQw + 3)]), num(norm),
                                     num(io::kUnitQuatTolerance))};
        // Renormalise only what is off unit length, so a load-save cycle is exact.
        s.pose = Transform{Vec3(p[0], p[1], p[2]), std::abs(rot.norm() - 1.0) > 1e-12 ? rot.normalized() : rot};
    }

    Take& t_;
    bool sawMagic_ = false, sawRate_ = false, sawHeader_ = false;
    std::vector<std::string_view> cells_;
    std::vector<double> values_;   // one row, every column
};

} // namespace

bool parseTake(const QByteArray& text, const QString& fileName, Take* out, QString* error)
{
    Take take;
    TakeParser parser(take);
    const std::vector<std::string_view> lines = io::splitLines(text);
    // The last line of a file without a final line end may be a cut-off write.
    qsizetype end = text.size();
    while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\t'))
        --end;   // blanks after the last line end are a blank line
    const bool endsWithLineEnd = end == 0 || text[end - 1] == '\n' || text[end - 1] == '\r';
    std::size_t lastLine = lines.size();
    for (std::size_t k = lines.size(); k-- > 0;)
        if (!io::trimmed(lines[k]).empty()) {
            lastLine = k;
            break;
        }
    std::size_t i = 0;
    try {
        for (; i < lines.size(); ++i) {
            const std::string_view l = io::trimmed(lines[i]);
            if (l.empty())
                continue;
            if (i == lastLine && !endsWithLineEnd && parser.incompleteRow(l)) {
                take.warning = QStringLiteral("%1:%2: the last line is incomplete (%3 of %4 values, no line end: a recording "
                                              "cut off?); read %5 complete frames")
                                   .arg(fileName).arg(i + 1).arg(parser.lastCellCount()).arg(parser.columnCount())
                                   .arg(take.frameCount());
                break;
            }
            parser.line(l);
        }
        parser.finish();
    } catch (const TakeError& e) {
        if (error)
            *error = QStringLiteral("%1:%2: %3").arg(fileName).arg(std::max<std::size_t>(1, std::min(i + 1, lines.size()))).arg(e.message);
        return false;
    }
    *out = std::move(take);
    return true;
}

bool loadTake(const QString& path, Take* out, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Recording, &bytes, error))
        return false;
    return parseTake(bytes, path, out, error);
}

} // namespace kg::take
