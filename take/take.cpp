#include "take.h"

#include "io/bounded_file.h"

#include <QFile>
#include <QRegularExpression>
#include <QSaveFile>

#include <charconv>
#include <cmath>

namespace kg::take {

namespace {
const char* kSuffixes[] = {"px", "py", "pz", "qw", "qx", "qy", "qz", "valid"};
constexpr int kColumnsPerTracker = 8;

QString number(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return QString::fromLatin1(buf, int(r.ptr - buf));
}
} // namespace

void Take::addFrame(double time)
{
    times.push_back(time);
    for (auto& column : samples)
        column.emplace_back();
}

int Take::addTracker(const QString& name)
{
    trackers << name;
    samples.emplace_back(times.size());
    return int(trackers.size() - 1);
}

bool parseTake(const QByteArray& text, const QString& fileName, Take* out, QString* error)
{
    Take take;
    auto fail = [&](int line, const QString& why) {
        *error = QStringLiteral("%1:%2: %3").arg(fileName).arg(line).arg(why);
        return false;
    };
    const QList<QByteArray> lines = text.split('\n');
    int lineNo = 0;
    bool sawMagic = false, sawHeader = false;
    static const QRegularExpression validName(QStringLiteral("^[a-z_][a-z0-9_]*$"));
    for (const QByteArray& raw : lines) {
        ++lineNo;
        const QByteArray line = raw.trimmed();
        if (line.isEmpty())
            continue;
        if (!sawHeader && line.startsWith('#')) {
            const QString meta = QString::fromUtf8(line.mid(1)).trimmed();
            const QString key = meta.section(' ', 0, 0);
            const QString value = meta.section(' ', 1).trimmed();
            if (key == "kinegraph-take") {
                if (value.toInt() < 1 || value.toInt() > kTakeFormatVersion)
                    return fail(lineNo, QStringLiteral("take format version '%1' is not one this build reads (1..%2)")
                                            .arg(value).arg(kTakeFormatVersion));
                sawMagic = true;
            } else if (key == "rate") {
                bool ok = false;
                take.rate = value.toDouble(&ok);
                if (!ok || !(take.rate > 0))
                    return fail(lineNo, QStringLiteral("rate '%1' is not a positive number of Hz").arg(value));
            } else if (key == "source") {
                take.source = value;
            }
            continue;
        }
        if (!sawHeader) {
            if (!sawMagic)
                return fail(lineNo, QStringLiteral("not a Kinegraph take (expected '# kinegraph-take 1' first)"));
            const QStringList cols = QString::fromUtf8(line).split(',');
            if (cols.isEmpty() || cols[0].trimmed() != "time" || (cols.size() - 1) % kColumnsPerTracker != 0)
                return fail(lineNo, QStringLiteral("header must be 'time' then 8 columns per tracker (%1 columns given)")
                                        .arg(cols.size()));
            for (int t = 0; t < (cols.size() - 1) / kColumnsPerTracker; ++t) {
                const QString name = cols[1 + t * kColumnsPerTracker].trimmed().section('.', 0, 0);
                if (!validName.match(name).hasMatch() || take.trackers.contains(name))
                    return fail(lineNo, QStringLiteral("column %1: bad or duplicate tracker name '%2'")
                                            .arg(2 + t * kColumnsPerTracker).arg(name));
                for (int k = 0; k < kColumnsPerTracker; ++k) {
                    const QString want = name + '.' + kSuffixes[k];
                    if (cols[1 + t * kColumnsPerTracker + k].trimmed() != want)
                        return fail(lineNo, QStringLiteral("column %1: expected '%2', found '%3'")
                                                .arg(2 + t * kColumnsPerTracker + k)
                                                .arg(want, cols[1 + t * kColumnsPerTracker + k].trimmed()));
                }
                take.addTracker(name);
            }
            sawHeader = true;
            continue;
        }
        const QList<QByteArray> cells = line.split(',');
        const int expected = 1 + int(take.trackers.size()) * kColumnsPerTracker;
        if (cells.size() != expected)
            return fail(lineNo, QStringLiteral("%1 values, expected %2").arg(cells.size()).arg(expected));
        std::vector<double> v(static_cast<std::size_t>(expected));
        for (int c = 0; c < expected; ++c) {
            const QByteArray cell = cells[c].trimmed();
            const auto r = std::from_chars(cell.constData(), cell.constData() + cell.size(), v[size_t(c)]);
            if (r.ec != std::errc() || r.ptr != cell.constData() + cell.size()) {
                const QString col = c == 0 ? QStringLiteral("time")
                                           : take.trackers[(c - 1) / kColumnsPerTracker] + '.'
                                                 + kSuffixes[(c - 1) % kColumnsPerTracker];
                return fail(lineNo, QStringLiteral("column %1 (%2): '%3' is not a number")
                                        .arg(c + 1).arg(col, QString::fromUtf8(cell)));
            }
        }
        if (!std::isfinite(v[0]) || (!take.times.empty() && v[0] < take.times.back()))
            return fail(lineNo, QStringLiteral("column 1 (time): %1 is not finite or goes backwards").arg(v[0]));
        take.addFrame(v[0]);
        for (int t = 0; t < take.trackers.size(); ++t) {
            const double* p = v.data() + 1 + t * kColumnsPerTracker;
            TrackerSample& s = take.samples[size_t(t)].back();
            s.timestamp = v[0];
            s.valid = p[7] != 0.0;
            s.quality = s.valid ? 1.0f : 0.0f;
            const Quat q(p[3], p[4], p[5], p[6]);
            const bool finite = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && q.coeffs().allFinite();
            if (s.valid && (!finite || q.norm() < 1e-6))
                return fail(lineNo, QStringLiteral("tracker '%1': a valid sample needs finite values and a non-zero "
                                                   "quaternion").arg(take.trackers[t]));
            // Renormalise only what is off unit length, so a load-save cycle is exact.
            if (s.valid)
                s.pose = Transform{Vec3(p[0], p[1], p[2]), std::abs(q.norm() - 1.0) > 1e-12 ? q.normalized() : q};
        }
    }
    if (!sawHeader)
        return fail(lineNo, QStringLiteral("no header line"));
    *out = std::move(take);
    return true;
}

Take canonicalTake(const Take& take)
{
    Take out = take;
    for (auto& column : out.samples)
        for (std::size_t f = 0; f < column.size(); ++f) {
            TrackerSample& s = column[f];
            const double time = out.times[f];
            if (!s.valid) {
                s = TrackerSample{};
                s.valid = false;
                s.quality = 0.0f;
            } else {
                s.quality = 1.0f;
                const Quat& q = s.pose.rotation;
                if (std::abs(q.norm() - 1.0) > 1e-12)
                    s.pose.rotation = q.normalized();
            }
            s.timestamp = time;
        }
    return out;
}

bool loadTake(const QString& path, Take* out, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Recording, &bytes, error))
        return false;
    return parseTake(bytes, path, out, error);
}

QByteArray takeToCsv(const Take& take)
{
    QString out;
    out += QStringLiteral("# kinegraph-take %1\n# rate %2\n").arg(kTakeFormatVersion).arg(number(take.rate));
    if (!take.source.isEmpty())
        out += QStringLiteral("# source %1\n").arg(QString(take.source).replace('\n', ' '));
    QStringList header{"time"};
    for (const QString& t : take.trackers)
        for (const char* s : kSuffixes)
            header << t + '.' + s;
    out += header.join(',') + '\n';
    for (int f = 0; f < take.frameCount(); ++f) {
        QStringList row{number(take.times[size_t(f)])};
        for (int t = 0; t < take.trackers.size(); ++t) {
            const TrackerSample& s = take.samples[size_t(t)][size_t(f)];
            const Transform& p = s.pose;
            row << number(p.position.x()) << number(p.position.y()) << number(p.position.z()) << number(p.rotation.w())
                << number(p.rotation.x()) << number(p.rotation.y()) << number(p.rotation.z())
                << QString(s.valid ? "1" : "0");
        }
        out += row.join(',') + '\n';
    }
    return out.toUtf8();
}

bool saveTake(const QString& path, const Take& take, QString* error)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(takeToCsv(take)) < 0 || !f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace kg::take
