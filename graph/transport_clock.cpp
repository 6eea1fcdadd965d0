#include "transport_clock.h"

#include "graph_rate.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <thread>

namespace kg {

static_assert(std::atomic<double>::is_always_lock_free, "TransportClock's controls must be lock-free");

TransportClock::TransportClock(double rate, bool playing)
    : rate_(rate > 0 && std::isfinite(rate) ? rate : 60.0), wantRate_(rate_.load()), playing_(playing)
{
}

void TransportClock::setRate(double hz)
{
    if (!isGraphRate(hz))
        return;
    if (wantRate_.exchange(hz, std::memory_order_acq_rel) != hz)
        notify(true);
}

void TransportClock::notify(bool restartsSchedule)
{
    if (restartsSchedule)
        scheduleEpoch_.fetch_add(1, std::memory_order_release);
    events_.fetch_add(1, std::memory_order_release);
    events_.notify_all();
}

void TransportClock::wake() { notify(false); }

void TransportClock::play()
{
    if (!playing_.exchange(true, std::memory_order_acq_rel))
        notify(true);
}

void TransportClock::pause()
{
    if (playing_.exchange(false, std::memory_order_acq_rel))
        notify(true);
}

void TransportClock::step()
{
    playing_.store(false, std::memory_order_release);
    steps_.fetch_add(1, std::memory_order_acq_rel);
    notify(true);
}

void TransportClock::seek(double seconds)
{
    if (!std::isfinite(seconds))
        return;
    seekBits_.store(std::bit_cast<std::uint64_t>(seconds), std::memory_order_release);
    notify(true);
}

void TransportClock::setSpeed(double speed)
{
    if (!(speed > 0) || !std::isfinite(speed))
        return;
    if (speed_.exchange(speed, std::memory_order_acq_rel) != speed)
        notify(true);
}

void TransportClock::setLoop(bool loop, double lengthSeconds)
{
    loopLength_.store(std::isfinite(lengthSeconds) ? lengthSeconds : 0.0, std::memory_order_release);
    loop_.store(loop, std::memory_order_release);
    notify(false);
}

void TransportClock::restartSchedule(Clock::time_point now)
{
    anchor_ = now;
    scheduled_ = 0;
}

double TransportClock::advance()
{
    ++count_;
    double t = base_ + double(count_) / rate_.load(std::memory_order_relaxed);
    const double length = loopLength_.load(std::memory_order_acquire);
    if (loop_.load(std::memory_order_acquire) && length > 0 && t >= length - 1e-9) {
        base_ = 0.0;   // the playhead wraps to the start
        count_ = 0;
        t = 0.0;
    }
    return t;
}

bool TransportClock::cook(FrameContext& frame, double t)
{
    frame.time = t;
    time_.store(t, std::memory_order_relaxed);
    frames_.fetch_add(1, std::memory_order_relaxed);
    return true;
}

bool TransportClock::waitForFrame(FrameContext& frame, const std::atomic<bool>& stop)
{
    using namespace std::chrono;
    for (;;) {
        const double want = wantRate_.load(std::memory_order_acquire);
        if (want != rate_.load(std::memory_order_relaxed)) {
            // Counted on from the last cooked frame: its time becomes the base.
            base_ = base_ + double(count_) / rate_.load(std::memory_order_relaxed);
            count_ = 0;
            rate_.store(want, std::memory_order_relaxed);
        }
        const double rate = rate_.load(std::memory_order_relaxed);
        frame.rate = rate;
        frame.dt = 1.0 / rate;
        // Loaded first: a control call after this load makes the paused wait return.
        const std::uint32_t events = events_.load(std::memory_order_acquire);
        if (stop.load(std::memory_order_relaxed))
            return false;
        const std::uint32_t epoch = scheduleEpoch_.load(std::memory_order_acquire);
        const std::uint64_t seek = seekBits_.exchange(kNoSeek, std::memory_order_acq_rel);
        if (seek != kNoSeek || !started_) {
            started_ = true;
            base_ = seek != kNoSeek ? std::bit_cast<double>(seek) : 0.0;
            count_ = 0;
            seenEpoch_ = epoch;
            restartSchedule(Clock::now());
            return cook(frame, base_);
        }
        int steps = steps_.load(std::memory_order_acquire);
        while (steps > 0 && !steps_.compare_exchange_weak(steps, steps - 1, std::memory_order_acq_rel))
            ;
        if (steps > 0) {
            seenEpoch_ = epoch;
            restartSchedule(Clock::now());
            return cook(frame, advance());
        }
        if (!playing_.load(std::memory_order_acquire)) {
            events_.wait(events, std::memory_order_acquire);   // until a control call, wake() or stop
            continue;
        }
        const auto now = Clock::now();
        if (epoch != seenEpoch_) {   // play, a speed change: the schedule starts from now
            seenEpoch_ = epoch;
            restartSchedule(now);
        }
        const duration<double> period(1.0 / (rate * speed_.load(std::memory_order_acquire)));
        const auto due = anchor_ + duration_cast<Clock::duration>(period * double(scheduled_ + 1));
        if (now >= due) {
            if (now - due > period) {
                late_.fetch_add(1, std::memory_order_relaxed);
                restartSchedule(now);   // counted once; no burst to catch up
            } else {
                ++scheduled_;
            }
            return cook(frame, advance());
        }
        // Short slices, so a pause, seek or stop during the wait is taken promptly.
        std::this_thread::sleep_for(std::min<Clock::duration>(due - now, milliseconds(2)));
    }
}

} // namespace kg
