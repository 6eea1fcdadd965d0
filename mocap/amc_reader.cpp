#include "amc_reader.h"

#include "text_scan.h"

#include "io/input_bounds.h"

#include <QFileInfo>
#include <QHash>

#include <climits>
#include <cmath>
#include <numbers>

namespace kg::mocap {

namespace {

using scan::qs;
using scan::quoted;
using scan::ScanError;

struct Target {
    int joint = -1;
    QString name;
};

void parseAmc(const std::vector<std::string_view>& lines, const AsfSkeleton& skeleton, MotionClip& clip)
{
    // Bone name -> joint of the clip (the root included).
    QHash<QString, int> jointOf;
    for (std::size_t i = 0; i < clip.joints.size(); ++i)
        if (!clip.joints[i].endSite)
            jointOf.insert(clip.joints[i].name, int(i));
    std::vector<int> withDof;
    for (std::size_t i = 0; i < clip.joints.size(); ++i)
        if (!clip.joints[i].channels.empty())
            withDof.push_back(int(i));

    bool degrees = skeleton.anglesInDegrees;
    std::vector<std::string_view> tok;
    std::size_t i = 0;
    // Header.
    for (; i < lines.size(); ++i) {
        scan::splitTokens(lines[i], tok);
        if (tok.empty() || tok[0].front() == '#')
            continue;
        if (tok[0].front() != ':')
            break;
        const QByteArray key = QByteArray(tok[0].data(), qsizetype(tok[0].size())).toUpper();
        if (key == ":DEGREES")
            degrees = true;
        else if (key == ":RADIANS")
            degrees = false;
    }
    const double angleScale = degrees ? 1.0 : 180.0 / std::numbers::pi;
    if (!degrees)
        clip.notes << QStringLiteral("AMC angles in radians, converted to degrees");

    const std::size_t channels = std::size_t(clip.channelCount);
    std::vector<int> seenInFrame(clip.joints.size(), -1);
    long long expectedNumber = -1;
    int frameLine = 0;
    int frames = 0;
    auto closeFrame = [&](int line) {
        for (int j : withDof)
            if (seenInFrame[std::size_t(j)] != frames - 1)
                throw ScanError{line, QStringLiteral("frame %1 (line %2) has no line for bone %3")
                                          .arg(expectedNumber - 1)
                                          .arg(frameLine)
                                          .arg(scan::quotedName(clip.joints[std::size_t(j)].name))};
    };
    for (; i < lines.size(); ++i) {
        scan::splitTokens(lines[i], tok);
        const int line = int(i) + 1;
        if (tok.empty() || tok[0].front() == '#')
            continue;
        if (tok.size() == 1 && scan::parseInteger(tok[0])) {
            const long long number = *scan::parseInteger(tok[0]);
            if (frames > 0)
                closeFrame(line);
            if (expectedNumber >= 0 && number != expectedNumber)
                throw ScanError{line, QStringLiteral("expected frame number %1, found %2").arg(expectedNumber).arg(number)};
            if (number < 0 || number >= LLONG_MAX)
                throw ScanError{line, QStringLiteral("frame number %1 out of range").arg(number)};
            if (frames == 0)
                clip.notes << QStringLiteral("AMC frames numbered from %1").arg(number);
            expectedNumber = number + 1;
            frameLine = line;
            ++frames;
            clip.values.resize(std::size_t(frames) * channels, 0.0);
            continue;
        }
        if (frames == 0)
            throw ScanError{line, QStringLiteral("expected a frame number, found %1").arg(quoted(tok[0]))};
        const QString name = qs(tok[0]);
        const auto it = jointOf.constFind(name);
        if (it == jointOf.constEnd())
            throw ScanError{line, QStringLiteral("unknown bone %1 (not in %2)").arg(quoted(tok[0]), skeleton.sourceFile)};
        const int j = it.value();
        const Joint& joint = clip.joints[std::size_t(j)];
        if (joint.channels.empty())
            throw ScanError{line, QStringLiteral("bone %1 has no dof in the ASF, but the AMC gives it values").arg(quoted(tok[0]))};
        if (seenInFrame[std::size_t(j)] == frames - 1)
            throw ScanError{line, QStringLiteral("second line for bone %1 in frame %2").arg(quoted(tok[0])).arg(expectedNumber - 1)};
        seenInFrame[std::size_t(j)] = frames - 1;
        if (tok.size() - 1 != joint.channels.size())
            throw ScanError{line, QStringLiteral("bone %1 has %2 value(s), expected %3 (its dof in %4)")
                                      .arg(quoted(tok[0]))
                                      .arg(tok.size() - 1)
                                      .arg(joint.channels.size())
                                      .arg(QFileInfo(skeleton.sourceFile).fileName())};
        double* row = clip.values.data() + std::size_t(frames - 1) * channels;
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
            const std::optional<double> v = scan::parseDouble(tok[c + 1]);
            if (!v)
                throw ScanError{line, QStringLiteral("expected a number, found %1 (value %2 of bone %3)")
                                          .arg(quoted(tok[c + 1]), QString::number(c + 1), quoted(tok[0]))};
            const bool rotation = isRotation(joint.channels[c]);
            if (std::abs(*v) > (rotation ? io::kMaxAbsAngleDeg : io::kMaxAbsFileLength))
                throw ScanError{line, QStringLiteral("%1 is beyond %2 (value %3 of bone %4)")
                                          .arg(quoted(tok[c + 1]), scan::boundText(rotation, !degrees), QString::number(c + 1),
                                               quoted(tok[0]))};
            row[std::size_t(joint.firstChannel) + c] = rotation ? *v * angleScale : *v;
        }
    }
    if (frames > 0)
        closeFrame(scan::endLine(lines));
}

} // namespace

std::optional<MotionClip> readAmcText(const QByteArray& text, const QString& fileName, const AsfSkeleton& skeleton,
                                      QString* error, const AmcReadOptions& options)
{
    MotionClip clip = clipFromAsf(skeleton);
    clip.sourceFile = fileName;
    if (!(options.frameTime >= io::kMinFrameTimeS && options.frameTime <= io::kMaxFrameTimeS)) {
        if (error)
            *error = scan::located(fileName, 0, QStringLiteral("frame time %1 s is not %2 to %3 s")
                                                    .arg(options.frameTime).arg(io::kMinFrameTimeS).arg(io::kMaxFrameTimeS));
        return std::nullopt;
    }
    clip.frameTime = options.frameTime;
    clip.notes << QStringLiteral("frame time %1 s: AMC stores none; CMU captures at 120 fps").arg(options.frameTime, 0, 'g', 6);
    const std::vector<std::string_view> lines = scan::splitLines(text);
    try {
        parseAmc(lines, skeleton, clip);
    } catch (const ScanError& e) {
        if (error)
            *error = scan::located(fileName, e.line, e.message);
        return std::nullopt;
    }
    const QString inconsistent = clip.checkConsistency();
    if (!inconsistent.isEmpty()) {
        if (error)
            *error = scan::located(fileName, 0, QStringLiteral("internal error: %1").arg(inconsistent));
        return std::nullopt;
    }
    return clip;
}

std::optional<MotionClip> readAmcFile(const QString& path, const AsfSkeleton& skeleton, QString* error,
                                      const AmcReadOptions& options)
{
    const std::optional<QByteArray> text = scan::readFile(path, io::FileKind::Recording, error);
    if (!text)
        return std::nullopt;
    return readAmcText(*text, path, skeleton, error, options);
}

std::optional<MotionClip> readAsfAmcFiles(const QString& asfPath, const QString& amcPath, QString* error,
                                          const AmcReadOptions& options)
{
    const std::optional<AsfSkeleton> skeleton = readAsfFile(asfPath, error);
    if (!skeleton)
        return std::nullopt;
    return readAmcFile(amcPath, *skeleton, error, options);
}

} // namespace kg::mocap
