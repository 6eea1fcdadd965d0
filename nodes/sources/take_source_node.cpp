// source.take: plays a take file (take/take.h) frame by frame.
//
// The take is loaded in configure() (compile thread), through the ResourceCache: an
// edit that re-configures the node does not read the file again, and `file` may name
// a take a runner put in memory ("memory:..."). At frame time t the node
// outputs, for each tracker port, the last sample whose take time is <= start + t
// (a forward cursor: playing on costs O(1) a frame, offline runs are exact and
// allocation-free; a jump -- time going back, a loop, or forward by kScanFrames
// frames or more, as a transport's seek does -- finds the frame by binary search,
// O(log n), with the same result a fresh run at that time gives). Past the end it
// holds the last frame (or loops with `loop`) and `finished` is 1. The method's three
// trackers (shoulder, waist, tool) are required when their port is connected: a take
// without one fails the compile naming the take file, the port and the trackers the
// take has (a renamed or missing tracker would otherwise feed the pipeline invalid
// samples all take long). The joint trackers (elbows ... hips: evaluation, fitting,
// the viewport's ghost) are optional: a take from three real trackers has none, and
// their ports output invalid samples (body.truth_pose then draws no ghost). The
// cursor is carried across plan swaps.
#include "nodes/body/body_nodes.h"

#include "io/bounded_file.h"
#include "take/take.h"
#include "graph/node_spec.h"
#include "graph/resource_cache.h"

#include <algorithm>
#include <cmath>

namespace kg::nodes {
namespace {

// Outputs: the tracker ports 0 .. kPortCount - 1 in this order, then kTakeFrame, kFinished.
const char* kPorts[] = {"shoulder",      "waist",          "tool",      "left_elbow", "right_elbow",
                        "left_knee",     "right_knee",     "left_wrist", "right_wrist", "left_ankle",
                        "right_ankle",   "left_shoulder",  "right_shoulder", "left_hip", "right_hip"};
constexpr int kPortCount = 15;
constexpr int kRequiredPorts = 3;   // shoulder, waist, tool: the method's trackers
constexpr int kTakeFrame = kPortCount, kFinished = kPortCount + 1;
// The cursor steps forward fewer than this many frames; a longer jump is a search.
constexpr int kScanFrames = 4;

struct CursorState {
    int cursor = 0;
};

class TakeSourceNode final : public SpecNode<TakeSourceNode, CursorState> {
public:
    static NodeSpec<TakeSourceNode> spec();

    double sourceDuration() const override
    {
        const double span = take_->times.back() - take_->times.front();
        return std::max(0.0, span - start_) + 1.0 / take_->rate;
    }
    void process(const FrameContext& f, const PortIO& io) override
    {
        int& cursor = state_.cursor;
        const int n = take_->frameCount();
        const double t0 = take_->times.front();
        const double span = take_->times.back() - t0 + 1.0 / take_->rate;
        double t = start_ + f.time;
        bool finished = false;
        if (loop_ && span > 0)
            t = std::fmod(t, span);
        else if (t0 + t > take_->times.back())
            finished = true;
        const double want = t0 + t + 1e-9;
        const std::vector<double>& times = take_->times;
        if (cursor < 0 || cursor >= n || times[size_t(cursor)] > want
            || (cursor + kScanFrames < n && times[size_t(cursor + kScanFrames)] <= want)) {
            // Looped, or a seek: the last frame at or before `want` (frame 0 if none).
            const auto after = std::upper_bound(times.begin(), times.end(), want);
            cursor = std::max(0, int(after - times.begin()) - 1);
        }
        while (cursor + 1 < n && times[size_t(cursor + 1)] <= want)
            ++cursor;
        for (int i = 0; i < kPortCount; ++i) {
            TrackerSample& out = io.output<TrackerSample>(i);
            if (column_[size_t(i)] < 0) {
                out = TrackerSample{};
                continue;
            }
            out = take_->samples[size_t(column_[size_t(i)])][size_t(cursor)];
        }
        io.output<Scalar>(kTakeFrame) = double(cursor);
        io.output<Scalar>(kFinished) = finished ? 1.0 : 0.0;
    }

    QString unservedOutput(int output) const override
    {
        if (output >= kRequiredPorts || column_[size_t(output)] >= 0)
            return {};
        return QStringLiteral("the take %1 has no tracker '%2' (it has %3)")
            .arg(path_, QLatin1String(kPorts[output]), io::quoteInput(take_->trackers.join(QStringLiteral(", ")), 160));
    }

private:
    bool configured(QString* error) override
    {
        QString why;
        take_ = ResourceCache::global().load<take::Take>(path_, take::loadTake, &why);
        if (!take_) {
            *error = QStringLiteral("file: %1").arg(why);
            return false;
        }
        if (take_->frameCount() == 0) {
            *error = QStringLiteral("file: %1: the take has no frames").arg(path_);
            return false;
        }
        for (int i = 0; i < kPortCount; ++i)
            column_[size_t(i)] = take_->trackerIndex(kPorts[i]);
        return true;
    }

    QString path_;
    std::shared_ptr<const take::Take> take_;   // shared read-only with every instance playing the file
    std::array<int, kPortCount> column_{};
    bool loop_ = false;
    double start_ = 0;
};

NodeSpec<TakeSourceNode> TakeSourceNode::spec()
{
    using N = TakeSourceNode;
    NodeSpec<N> s("source.take", "Take Player", "Sources",
                  "Plays a take CSV: the tracker samples at each frame time (shoulder, waist, tool; elbow, knee, "
                  "wrist, ankle, shoulder-joint and hip-joint trackers when the take has them: fitting and "
                  "evaluation takes made from mocap do).");
    for (int i = 0; i < kPortCount; ++i)
        s.out<TrackerSample>(i, kPorts[i], "World, metres. Connected, the take must have this tracker (else the compile fails); unconnected, invalid when it lacks it.");
    return s.out<Scalar>(kTakeFrame, "take_frame", "Index of the take frame played.")
        .out<Scalar>(kFinished, "finished", "1 once past the take's end (without loop).")
        .file("file", &N::path_, "Take CSV (paths relative to the working directory).")
        .boolean("loop", &N::loop_, false, "Start again at the end.")
        .scalar("start", &N::start_, 0.0, {0.0, 1e6}, "s", "Take time that frame 0 plays.");
}

} // namespace

NodeTypeInfo takeSourceNodeType() { return TakeSourceNode::spec().info(); }

} // namespace kg::nodes
