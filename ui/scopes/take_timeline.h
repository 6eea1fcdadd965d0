// Frames to take time, for a scope's time axis. A scope keys its samples by frame
// (the scheduler's frame count since the run began: it only goes forward); what the
// user reads on the axis is the take time each frame was cooked at (FrameContext::
// time, the time the transport showed), which jumps back when the transport loops
// or seeks and changes step when the rate changes. The timeline keeps the samples'
// recorded (frame, time) pairs as segments of constant step, so a frame's take time
// is exact for every recorded frame, whatever the rate is now or was then.
//
// A segment: frames [frame, last], time(f) = time + (f - frame) * dt. A sample
// continues the last segment when its time is the one the segment's step predicts
// (within 1e-6 s); otherwise it starts a new one (a loop, a seek, a new rate).
// Thread: GUI thread (the scope's). Allocates only when a segment starts.
#pragma once

#include <cstdint>
#include <vector>

namespace kg::ui {

class TakeTimeline {
public:
    struct Segment {
        std::int64_t frame = 0;   // first frame
        double time = 0;          // its take time (s)
        double dt = 0;            // s per frame, > 0
        std::int64_t last = 0;    // last frame recorded in it
    };

    void clear() { segments_.clear(); }
    bool empty() const { return segments_.empty(); }
    // A recorded sample, frames strictly increasing (an older frame is ignored).
    // dtHint (> 0): the step a new segment assumes until its second sample (1/rate).
    void append(std::int64_t frame, double time, double dtHint);
    // Forgets segments that end before `frame` (the history discarded them).
    void dropBefore(std::int64_t frame);

    // The take time at `frame` (fractional frames between samples): the segment's
    // whose extent holds it. A segment extends to the next one's first frame; the
    // first also extends back, the last forward. 0 when empty.
    double timeAt(double frame) const;
    // Index of the segment whose extent holds `frame`; -1 when empty.
    int segmentAt(double frame) const;
    const std::vector<Segment>& segments() const { return segments_; }

private:
    std::vector<Segment> segments_;
};

} // namespace kg::ui
