// Runs a Plan once per frame.
//
// Two modes:
//  - real-time: start() runs frames on the scheduler's own thread, paced by a
//    FrameClock (fixed rate, or a source's clock);
//  - offline: runOffline() runs frames on the caller's thread as fast as possible;
//    frame time = frame / rate, so a run is bit-for-bit deterministic.
//
// Threads and ownership:
//  - The control thread (the one that created the Scheduler) calls submit(), start(),
//    stop(), runOffline(), collectRetired() and reads currentPlan().
//  - submit() hands a plan over with one atomic exchange and never blocks. The
//    scheduler thread picks it up at the next frame boundary, carries node state over
//    by node id (Plan::adoptStateFrom) and hands the old plan back through a
//    lock-free queue; collectRetired() frees it on the control thread. The scheduler
//    thread never allocates, frees, locks or logs.
//  - A plan returned by currentPlan() stays alive until the control thread's next
//    collectRetired() (or submit/stop/destruction, which collect too).
//  - Statistics (frames, swaps, frame times, late frames) are atomics, readable from
//    any thread.
#pragma once

#include "frame_clock.h"
#include "plan.h"
#include "spsc_queue.h"

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

namespace kg {

class Scheduler {
public:
    Scheduler();
    ~Scheduler();
    Scheduler(const Scheduler&) = delete;
    Scheduler& operator=(const Scheduler&) = delete;

    // ---- control thread ----------------------------------------------------------
    void submit(std::unique_ptr<Plan> plan);
    // Starts the real-time thread; false if already running.
    bool start(std::unique_ptr<FrameClock> clock);
    void stop();
    bool running() const { return thread_.joinable(); }
    // The clock pacing the real-time run (e.g. a TransportClock to control), owned by
    // the scheduler from start() to stop(); nullptr when not running. Control thread.
    FrameClock* clock() const { return clock_.get(); }
    // Runs `frames` frames on this thread at `rate` Hz. Refused (returns -1) while
    // real-time runs or when rate is not a graph rate (graph_rate.h).
    // afterFrame(frame), if set, is called after each frame (e.g. to drain probes).
    std::int64_t runOffline(std::int64_t frames, double rate,
                            const std::function<void(std::int64_t)>& afterFrame = {});
    void collectRetired();
    const Plan* currentPlan() const { return currentPublic_.load(std::memory_order_acquire); }
    // Sample per-node cook times every `n` frames (rounded up to a power of two; the
    // last frame of each n, so a cold first frame is not sampled); 0 turns it off.
    // Default 64: the sampled frame costs about two tick reads per node, which
    // averages out to a fraction of a nanosecond per node per frame.
    void setProfileInterval(std::uint32_t n);

    // ---- any thread --------------------------------------------------------------
    std::int64_t framesCooked() const { return framesCooked_.load(std::memory_order_relaxed); }
    std::uint64_t planSwaps() const { return swaps_.load(std::memory_order_relaxed); }
    std::uint32_t lastFrameNs() const { return lastFrameNs_.load(std::memory_order_relaxed); }
    std::uint32_t maxFrameNs() const { return maxFrameNs_.load(std::memory_order_relaxed); }
    // The running clock's late ("dropped") frames (FrameClock::lateFrames), copied by
    // the scheduler thread after each frame it waited for; 0 when not running.
    std::uint64_t lateFrames() const { return lateFrames_.load(std::memory_order_relaxed); }

private:
    void beginRun() noexcept;                           // thread that runs the frames
    void cookFrame(const FrameContext& frame) noexcept; // thread that runs the frames
    void pickUpPlan() noexcept;
    void threadMain(FrameClock* clock);

    std::atomic<Plan*> pending_{nullptr};
    Plan* current_ = nullptr;                  // owned by the thread running frames
    std::atomic<const Plan*> currentPublic_{nullptr};
    SpscQueue<Plan*, 64> retired_;
    std::unique_ptr<FrameClock> clock_;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::uint32_t profileMask_ = 63;
    bool profiling_ = true;
    std::atomic<std::int64_t> framesCooked_{0};
    std::atomic<std::uint64_t> swaps_{0};
    std::atomic<std::uint32_t> lastFrameNs_{0};
    std::atomic<std::uint32_t> maxFrameNs_{0};
    std::atomic<std::uint64_t> lateFrames_{0};   // the clock's, mirrored: readers never touch the clock
};

} // namespace kg
