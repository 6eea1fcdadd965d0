#include "take.h"

#include "io/input_bounds.h"

#include <QSaveFile>

#include <charconv>
#include <cmath>

namespace kg::take {

namespace {
const char* kSuffixes[] = {"px", "py", "pz", "qw", "qx", "qy", "qz", "valid"};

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

QString takeProblem(const Take& take)
{
    if (!std::isfinite(take.rate) || take.rate < io::kMinRateHz || take.rate > io::kMaxRateHz)
        return QStringLiteral("rate %1 Hz is not from %2 to %3 Hz").arg(take.rate).arg(io::kMinRateHz).arg(io::kMaxRateHz);
    for (std::size_t f = 0; f < take.times.size(); ++f) {
        const double t = take.times[f];
        auto at = [&] { return QStringLiteral("frame %1 (t = %2 s)").arg(f).arg(t); };
        if (!std::isfinite(t) || std::abs(t) > io::kMaxAbsTimeS || (f > 0 && t < take.times[f - 1]))
            return QStringLiteral("%1: the time is not finite, beyond +-%2 s or before the previous frame's")
                .arg(at()).arg(io::kMaxAbsTimeS);
        for (int k = 0; k < take.trackers.size(); ++k) {
            const TrackerSample& s = take.samples[size_t(k)][f];
            if (!s.valid)
                continue;
            const Vec3& p = s.pose.position;
            if (!p.allFinite() || p.cwiseAbs().maxCoeff() > io::kMaxAbsPositionM)
                return QStringLiteral("%1: tracker '%2': position (%3, %4, %5) is not finite or beyond +-%6 m")
                    .arg(at(), take.trackers[k]).arg(p.x()).arg(p.y()).arg(p.z()).arg(io::kMaxAbsPositionM);
            const double n = s.pose.rotation.coeffs().allFinite() ? s.pose.rotation.coeffs().stableNorm() : NAN;
            if (!(std::abs(n - 1.0) <= io::kUnitQuatTolerance))
                return QStringLiteral("%1: tracker '%2': rotation quaternion of length %3, not 1")
                    .arg(at(), take.trackers[k]).arg(n);
        }
    }
    return {};
}

bool saveTake(const QString& path, const Take& take, QString* error)
{
    if (const QString problem = takeProblem(take); !problem.isEmpty()) {
        *error = QStringLiteral("%1: not written: %2").arg(path, problem);
        return false;
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(takeToCsv(take)) < 0 || !f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace kg::take
