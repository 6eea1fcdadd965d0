// TransportClock: the editor's playback clock -- play, pause, step, seek, speed, loop
// -- pacing a real-time Scheduler (Scheduler::start).
//
// Time: graph time is the frame count. Each cooked frame is 1/rate seconds after the
// one before (FrameContext::dt = 1/rate), counted from the last seek: the k-th frame
// after seek(t) has time t + k / rate exactly, so what a run computes does not
// depend on the wall clock. Speed paces only the wall clock: at speed s a frame is
// due every 1 / (rate * s) wall seconds (speed 0.5: every 2 / rate).
//
// Threads: the control methods (play .. setLoop) and the queries may be called from
// any thread; they use atomics only (no lock, no allocation) and wake the scheduler
// thread, which takes each at its next frame boundary. waitForFrame() runs on the
// scheduler thread (FrameClock). The clock must outlive the run (the Scheduler owns
// it from start() to stop(): keep a plain pointer for the controls until stop()).
//
// Behaviour:
//  - The first frame of a run is cooked at once, at time 0 (or at a seek made before
//    the run started), playing or not, so a viewer shows something.
//  - Paused, waitForFrame() blocks on an atomic wait (no spinning, no polling) until
//    play, step, seek or stop.
//  - step(): pauses, then cooks exactly one frame, 1/rate after the last one.
//  - seek(t) (t finite; else ignored): the next frame cooked has time t and is cooked
//    at once, paused or playing (paused: the user sees the frame; seek(time())
//    re-cooks the current one). Playback, if on, goes on from there.
//  - setSpeed(s) (s > 0 and finite; else ignored): wall pacing only, as above.
//  - setRate(hz) (a graph rate; else ignored): from the next frame on, frames are
//    1/hz apart, counted on from the last cooked frame's time (the playhead does not
//    jump), and the schedule restarts from now.
//  - setLoop(on, length): while on with length > 0, a frame whose time would be at or
//    past `length` plays at time 0 instead, and counting starts again from 0.
//  - Late ("dropped") frames, lateFrames(): while playing, a frame that begins more
//    than one period (at the current speed) after it was due is counted, and the
//    schedule restarts from it (a hiccup counts once and is not followed by a burst
//    of catch-up frames). A pause, step, seek or speed change restarts the schedule
//    from now, so time spent paused is never late.
#pragma once

#include "frame_clock.h"

#include <atomic>
#include <chrono>
#include <cstdint>

namespace kg {

class TransportClock : public FrameClock {
public:
    // rate: frames per second of graph time (> 0; else 60). playing: whether playback
    // runs from the start (else the run shows its first frame and waits).
    explicit TransportClock(double rate, bool playing = false);

    // ---- FrameClock (scheduler thread, except wake and lateFrames) ----------------
    double rate() const override { return rate_.load(std::memory_order_relaxed); }
    bool waitForFrame(FrameContext& frame, const std::atomic<bool>& stop) override;
    void wake() override;
    std::uint64_t lateFrames() const override { return late_.load(std::memory_order_relaxed); }

    // ---- controls: any thread ------------------------------------------------------
    void play();
    void pause();
    void step();
    void seek(double seconds);
    void setSpeed(double speed);
    void setRate(double hz);
    void setLoop(bool loop, double lengthSeconds);

    // ---- queries: any thread -------------------------------------------------------
    bool playing() const { return playing_.load(std::memory_order_relaxed); }
    double speed() const { return speed_.load(std::memory_order_relaxed); }
    bool looping() const { return loop_.load(std::memory_order_relaxed); }
    double loopLength() const { return loopLength_.load(std::memory_order_relaxed); }
    double time() const { return time_.load(std::memory_order_relaxed); }   // of the last cooked frame (0 before any)
    std::int64_t framesCooked() const { return frames_.load(std::memory_order_relaxed); }

private:
    using Clock = std::chrono::steady_clock;
    static constexpr std::uint64_t kNoSeek = ~std::uint64_t(0);   // a NaN's bits: never a seek time

    void notify(bool restartsSchedule);        // any thread
    bool cook(FrameContext& frame, double t);  // scheduler thread
    double advance();                          // scheduler thread: the next frame's time
    void restartSchedule(Clock::time_point now);

    std::atomic<double> rate_;          // written by the scheduler thread (from wantRate_)
    std::atomic<double> wantRate_;      // setRate
    // Controls (written by any thread).
    std::atomic<bool> playing_;
    std::atomic<int> steps_{0};                  // step() calls not yet cooked
    std::atomic<std::uint64_t> seekBits_{kNoSeek};   // pending seek time's bits, kNoSeek: none
    std::atomic<double> speed_{1.0};
    std::atomic<bool> loop_{false};
    std::atomic<double> loopLength_{0.0};
    std::atomic<std::uint32_t> events_{0};       // bumped by every control call and wake(): what a paused wait waits on
    std::atomic<std::uint32_t> scheduleEpoch_{0};   // bumped by what restarts the schedule
    // Read by any thread, written by the scheduler thread.
    std::atomic<double> time_{0.0};
    std::atomic<std::int64_t> frames_{0};
    std::atomic<std::uint64_t> late_{0};
    // Scheduler thread only.
    bool started_ = false;
    double base_ = 0.0;          // time of the frame the count starts from (a seek, a loop wrap)
    std::int64_t count_ = 0;     // frames since base_
    Clock::time_point anchor_{}; // when the schedule (re)started
    std::int64_t scheduled_ = 0; // frames cooked on schedule since anchor_
    std::uint32_t seenEpoch_ = 0;
};

} // namespace kg
