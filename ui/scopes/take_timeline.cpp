#include "take_timeline.h"

#include <algorithm>
#include <cmath>

namespace kg::ui {
namespace {
constexpr double kSameTime = 1e-6;   // s
}

void TakeTimeline::append(std::int64_t frame, double time, double dtHint)
{
    if (!std::isfinite(time))
        return;
    if (!segments_.empty()) {
        Segment& s = segments_.back();
        if (frame <= s.last)
            return;
        const double expected = s.time + double(frame - s.frame) * s.dt;
        if (std::abs(time - expected) <= kSameTime) {
            s.last = frame;
            return;
        }
        // A segment of one sample learns its step from the next sample forward (the
        // hint may lag a rate change); anything else starts a new segment.
        const double step = (time - s.time) / double(frame - s.frame);
        if (s.last == s.frame && frame == s.frame + 1 && step > 0 && step < 16 * dtHint && step > dtHint / 16) {
            s.dt = step;
            s.last = frame;
            return;
        }
    }
    segments_.push_back({frame, time, dtHint > 0 ? dtHint : 1.0, frame});
}

void TakeTimeline::dropBefore(std::int64_t frame)
{
    auto firstKept = std::find_if(segments_.begin(), segments_.end(), [frame](const Segment& s) { return s.last >= frame; });
    segments_.erase(segments_.begin(), firstKept);
}

int TakeTimeline::segmentAt(double frame) const
{
    if (segments_.empty())
        return -1;
    // The last segment starting at or before `frame`; the first for frames before it.
    auto after = std::upper_bound(segments_.begin(), segments_.end(), frame,
                                  [](double f, const Segment& s) { return f < double(s.frame); });
    return after == segments_.begin() ? 0 : int(after - segments_.begin()) - 1;
}

double TakeTimeline::timeAt(double frame) const
{
    const int i = segmentAt(frame);
    if (i < 0)
        return 0.0;
    const Segment& s = segments_[std::size_t(i)];
    return s.time + (frame - double(s.frame)) * s.dt;
}

} // namespace kg::ui
