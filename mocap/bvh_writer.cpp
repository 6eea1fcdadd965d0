#include "bvh_writer.h"

#include <QSaveFile>

#include <array>
#include <charconv>

namespace kg::mocap {

namespace {

// Shortest fixed-point text that reads back to the same double; "-0" as "0".
void appendNumber(QByteArray& out, double v)
{
    if (v == 0.0)
        v = 0.0;
    char buf[400];   // enough for any finite double in fixed notation
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    if (ec == std::errc())
        out.append(buf, qsizetype(end - buf));
    else
        out.append('0');
}

struct WrittenJointPlan {
    bool positions = false;
    std::array<int, 3> order{2, 1, 0};
    bool copy = false;
};

WrittenJointPlan plan(const MotionClip& clip, const Joint& j)
{
    WrittenJointPlan w;
    std::vector<int> rotationAxes;
    for (Channel c : j.channels) {
        if (isPosition(c))
            w.positions = true;
        else
            rotationAxes.push_back(axisOf(c));
    }
    if (j.parent < 0)
        w.positions = true;
    if (rotationAxes.size() == 3) {
        std::array<int, 3> own{rotationAxes[0], rotationAxes[1], rotationAxes[2]};
        if (clip.eulerConvention == EulerConvention::ExtrinsicAsListed)
            std::swap(own[0], own[2]);   // extrinsic a, b, c == intrinsic c, b, a
        w.order = own;
    }
    // Copy only when the source holds exactly these channels in this order.
    const auto identity = Quat::Identity().coeffs();
    if (j.axis.coeffs() == identity && j.preRotation.coeffs() == identity
        && clip.eulerConvention == EulerConvention::IntrinsicAsListed) {
        std::vector<Channel> written;
        if (w.positions)
            written = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
        for (int a : w.order)
            written.push_back(rotationChannel(a));
        w.copy = written == j.channels;
    }
    return w;
}

bool writableName(const QString& name)
{
    if (name.trimmed().isEmpty() || name.trimmed() != name)
        return false;
    for (QChar c : name)
        if (c == QLatin1Char('{') || c == QLatin1Char('}') || c == QLatin1Char('\n') || c == QLatin1Char('\r'))
            return false;
    return true;
}

} // namespace

bool BvhEncoder::begin(const MotionClip& clip, QString* error, const BvhWriteOptions& options)
{
    auto refuse = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("cannot write %1 as BVH: %2").arg(clip.sourceFile, why);
        return false;
    };
    const QString inconsistent = clip.checkConsistency();
    if (!inconsistent.isEmpty())
        return refuse(inconsistent);
    if (clip.joints.empty())
        return refuse(QStringLiteral("no joints"));
    scale_ = options.metresPerUnit > 0.0 ? clip.metresPerUnit / options.metresPerUnit : 1.0;

    const std::size_t n = clip.joints.size();
    joints_ = clip.joints;
    written_.assign(n, Written{});
    children_.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
        const Joint& j = clip.joints[i];
        if (!j.endSite && !writableName(j.name))
            return refuse(QStringLiteral("joint name '%1' would not read back").arg(j.name));
        if (!j.endSite) {
            const WrittenJointPlan w = plan(clip, j);
            written_[i] = {w.positions, w.order, w.copy};
        }
        if (j.parent >= 0)
            children_[std::size_t(j.parent)].push_back(int(i));
    }
    // File order of the joints with channels: depth-first from each root.
    writeOrder_.clear();
    std::vector<int> stack;
    for (std::size_t root = n; root-- > 0;)
        if (clip.joints[root].parent < 0)
            stack.push_back(int(root));
    while (!stack.empty()) {
        const int ji = stack.back();
        stack.pop_back();
        if (!clip.joints[std::size_t(ji)].endSite)
            writeOrder_.push_back(ji);
        const std::vector<int>& kids = children_[std::size_t(ji)];
        for (auto it = kids.rbegin(); it != kids.rend(); ++it)
            stack.push_back(*it);
    }
    previous_.assign(n, {0.0, 0.0, 0.0});
    return true;
}

void BvhEncoder::appendHierarchy(QByteArray& out) const
{
    out.append("HIERARCHY\n");
    // Depth-first, iteratively: (joint, children written so far).
    std::vector<std::pair<int, std::size_t>> stack;
    auto tabs = [&](std::size_t depth) { out.append(QByteArray(qsizetype(depth), '\t')); };
    for (std::size_t root = 0; root < joints_.size(); ++root) {
        if (joints_[root].parent >= 0)
            continue;
        stack.push_back({int(root), 0});
        bool opened = false;
        while (!stack.empty()) {
            auto& [ji, next] = stack.back();
            const Joint& j = joints_[std::size_t(ji)];
            const std::size_t depth = stack.size() - 1;
            if (!opened) {
                tabs(depth);
                if (j.endSite)
                    out.append("End Site\n");
                else
                    out.append(depth == 0 ? "ROOT " : "JOINT ").append(j.name.toUtf8()).append('\n');
                tabs(depth);
                out.append("{\n");
                tabs(depth + 1);
                out.append("OFFSET");
                // A root with positions carries its whole translation in them (its
                // OFFSET is 0, so readers that add and readers that ignore it agree).
                const bool zeroOffset = j.parent < 0 && !j.endSite && written_[std::size_t(ji)].positions;
                for (int a = 0; a < 3; ++a) {
                    out.append(' ');
                    appendNumber(out, zeroOffset ? 0.0 : j.offset[a] * scale_);
                }
                out.append('\n');
                if (!j.endSite) {
                    const Written& w = written_[std::size_t(ji)];
                    tabs(depth + 1);
                    out.append("CHANNELS ").append(w.positions ? "6" : "3");
                    if (w.positions)
                        out.append(" Xposition Yposition Zposition");
                    for (int a : w.order)
                        out.append(' ').append(bvhChannelName(rotationChannel(a)));
                    out.append('\n');
                }
                opened = true;
            }
            const std::vector<int>& kids = children_[std::size_t(ji)];
            if (next < kids.size()) {
                const int child = kids[next++];
                stack.push_back({child, 0});
                opened = false;
            } else {
                tabs(depth);
                out.append("}\n");
                stack.pop_back();
            }
        }
    }
}

void BvhEncoder::appendFrames(const MotionClip& clip, int first, int last, QByteArray& out)
{
    for (int f = first; f < last; ++f) {
        const std::span<const double> values = clip.frame(f);
        bool firstValue = true;
        auto put = [&](double v) {
            if (!firstValue)
                out.append(' ');
            firstValue = false;
            appendNumber(out, v);
        };
        for (int ji : writeOrder_) {
            const Joint& j = joints_[std::size_t(ji)];
            const Written& w = written_[std::size_t(ji)];
            const Transform local = clip.localTransform(ji, values);
            // Positions: the joint's whole local translation (motion_clip.h: a
            // non-root joint's replace its offset; the root's OFFSET is written 0).
            if (w.positions)
                for (int a = 0; a < 3; ++a)
                    put(local.position[a] * scale_);
            if (w.copy) {
                for (std::size_t c = 0; c < j.channels.size(); ++c)
                    if (!isPosition(j.channels[c]))
                        put(values[std::size_t(j.firstChannel) + c]);
                continue;
            }
            const std::array<double, 3> angles = decomposeIntrinsic(local.rotation, w.order, previous_[std::size_t(ji)]);
            previous_[std::size_t(ji)] = angles;
            for (double a : angles)
                put(a);
        }
        out.append('\n');
    }
}

void appendBvhNumber(QByteArray& out, double value) { appendNumber(out, value); }

std::optional<QByteArray> bvhText(const MotionClip& clip, QString* error, const BvhWriteOptions& options)
{
    BvhEncoder encoder;
    if (!encoder.begin(clip, error, options))
        return std::nullopt;
    QByteArray out;
    out.reserve(qsizetype(64 * clip.joints.size()
                          + std::size_t(clip.frameCount()) * std::size_t(clip.channelCount + 6 * int(clip.joints.size())) * 10));
    encoder.appendHierarchy(out);
    out.append("MOTION\nFrames: ").append(QByteArray::number(clip.frameCount())).append("\nFrame Time: ");
    appendNumber(out, clip.frameTime);
    out.append('\n');
    encoder.appendFrames(clip, 0, clip.frameCount(), out);
    return out;
}

bool writeBvhFile(const MotionClip& clip, const QString& path, QString* error, const BvhWriteOptions& options)
{
    const std::optional<QByteArray> text = bvhText(clip, error, options);
    if (!text)
        return false;
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(*text) != text->size() || !f.commit()) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace kg::mocap
