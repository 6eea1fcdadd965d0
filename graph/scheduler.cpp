#include "scheduler.h"

#include "graph_rate.h"

#include "cycle_clock.h"

#include <algorithm>
#include <bit>

namespace kg {

Scheduler::Scheduler()
{
    (void)CycleClock::ticksPerNs();   // calibrate here, never on the frame path
}

Scheduler::~Scheduler()
{
    stop();
    collectRetired();
    delete pending_.exchange(nullptr);
    delete current_;
}

void Scheduler::submit(std::unique_ptr<Plan> plan)
{
    // A plan still pending was never seen by the scheduler thread: freeing it here
    // is safe.
    delete pending_.exchange(plan.release(), std::memory_order_acq_rel);
    collectRetired();
}

bool Scheduler::start(std::unique_ptr<FrameClock> clock)
{
    if (running() || !clock)
        return false;
    clock_ = std::move(clock);
    stop_.store(false);
    lateFrames_.store(clock_->lateFrames(), std::memory_order_relaxed);
    thread_ = std::thread(&Scheduler::threadMain, this, clock_.get());
    return true;
}

void Scheduler::stop()
{
    if (!running())
        return;
    stop_.store(true);
    clock_->wake();
    thread_.join();
    lateFrames_.store(0, std::memory_order_relaxed);
    clock_.reset();
    collectRetired();
}

void Scheduler::setProfileInterval(std::uint32_t n)
{
    profiling_ = n != 0;
    profileMask_ = n == 0 ? 0 : std::bit_ceil(n) - 1;
}

void Scheduler::collectRetired()
{
    while (auto p = retired_.pop())
        delete *p;
}

std::int64_t Scheduler::runOffline(std::int64_t frames, double rate, const std::function<void(std::int64_t)>& afterFrame)
{
    if (running() || !isGraphRate(rate))
        return -1;
    beginRun();
    FrameContext ctx;
    ctx.rate = rate;
    ctx.dt = 1.0 / rate;
    for (std::int64_t f = 0; f < frames; ++f) {
        ctx.frame = f;
        ctx.time = double(f) / rate;
        cookFrame(ctx);
        if (afterFrame)
            afterFrame(f);
        if ((f & 255) == 255)
            collectRetired();
    }
    collectRetired();
    return frames;
}

void Scheduler::threadMain(FrameClock* clock)
{
    beginRun();
    FrameContext ctx;
    ctx.realTime = true;
    for (std::int64_t f = 0;; ++f) {
        ctx.frame = f;
        if (!clock->waitForFrame(ctx, stop_))
            break;
        lateFrames_.store(clock->lateFrames(), std::memory_order_relaxed);
        cookFrame(ctx);
    }
}

void Scheduler::beginRun() noexcept
{
    framesCooked_.store(0, std::memory_order_relaxed);
    maxFrameNs_.store(0, std::memory_order_relaxed);
    pickUpPlan();
    if (current_)
        current_->resetNodes();
}

void Scheduler::pickUpPlan() noexcept
{
    if (!pending_.load(std::memory_order_relaxed))
        return;
    if (current_ && retired_.full())
        return;   // the control thread has not collected yet: keep the old plan a frame longer
    Plan* next = pending_.exchange(nullptr, std::memory_order_acq_rel);
    if (!next)
        return;
    if (current_) {
        next->adoptStateFrom(*current_);
        retired_.push(current_);
    } else {
        next->resetNodes();
    }
    current_ = next;
    currentPublic_.store(next, std::memory_order_release);
    swaps_.fetch_add(1, std::memory_order_relaxed);
}

void Scheduler::cookFrame(const FrameContext& frame) noexcept
{
    pickUpPlan();
    if (!current_) {
        framesCooked_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    static const double nsPerTick = 1.0 / CycleClock::ticksPerNs();
    const std::uint64_t t0 = CycleClock::now();
    if (profiling_ && (std::uint64_t(frame.frame) & profileMask_) == profileMask_)
        current_->runProfiled(frame);
    else
        current_->run(frame);
    const auto ns = static_cast<std::uint32_t>(std::min(double(CycleClock::now() - t0) * nsPerTick, 4.0e9));
    lastFrameNs_.store(ns, std::memory_order_relaxed);
    if (ns > maxFrameNs_.load(std::memory_order_relaxed))
        maxFrameNs_.store(ns, std::memory_order_relaxed);
    framesCooked_.fetch_add(1, std::memory_order_relaxed);
}

} // namespace kg
