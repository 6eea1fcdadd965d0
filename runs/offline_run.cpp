#include "offline_run.h"

#include "graph/compiler.h"
#include "graph/scheduler.h"
#include "graph/frame_clock.h"
#include "nodes/io/live_io_nodes.h"
#include "graph/live_source.h"

#include <QElapsedTimer>

#include <chrono>
#include <thread>

namespace kg::runs {

std::unique_ptr<Plan> compileForRun(const GraphDocument& doc, const ProbeSet* probes, double rate, const QString& label,
                                    Mismatches mismatches)
{
    Compiler compiler;
    CompileResult compiled = compiler.compile(doc, probes, PrepareContext{rate});
    if (!compiled.ok()) {
        QString msg = QStringLiteral("%1: %2").arg(label, compiled.errors.first().message);
        if (compiled.errors.size() > 1)
            msg += QStringLiteral(" (and %1 more errors)").arg(compiled.errors.size() - 1);
        throw RunError{msg};
    }
    const QStringList found = compiled.plan->mismatches();
    if (mismatches == Mismatches::Refuse && !found.isEmpty()) {
        QString msg = QStringLiteral("%1: %2").arg(label, found.first());
        if (found.size() > 1)
            msg += QStringLiteral(" (and %1 more)").arg(found.size() - 1);
        throw RunError{msg};
    }
    return std::move(compiled.plan);
}

namespace {

// After the last frame: each node's report, its problem, and its output finished.
void finishRun(Scheduler& scheduler, const OfflineRunOptions& o, OfflineRunResult* resultOut)
{
    OfflineRunResult& result = *resultOut;
    const Plan* p = scheduler.currentPlan();
    const QStringList outputErrors = p ? p->finishOutputs() : QStringList{};
    if (p)
        for (std::size_t i = 0; i < p->opCount(); ++i) {
            NodeRunReport r{p->opInfo(i).name, p->opInfo(i).type, p->opStats(i).meanNs.load(), {}};
            if (const char* problem = p->node(i).problem()) {
                r.problem = QString::fromUtf8(problem);
                result.problems << QStringLiteral("%1: %2").arg(r.name, r.problem);
            }
            result.nodes.push_back(std::move(r));
            if (auto* out = dynamic_cast<const nodes::LiveOutput*>(&p->node(i)); out && out->isStreaming())
                result.streams << out->streamStatus();
        }
    if (!outputErrors.isEmpty())
        throw RunError{o.label.isEmpty() ? outputErrors.first() : QStringLiteral("%1: %2").arg(o.label, outputErrors.first())};
}

} // namespace

OfflineRunResult runPlanOffline(std::unique_ptr<Plan> plan, const OfflineRunOptions& o)
{
    if (!isGraphRate(o.rate))
        throw RunError{QStringLiteral("%1 Hz is not a graph rate: expected %2").arg(o.rate).arg(graphRateRule()), RunError::Usage};
    OfflineRunResult result;
    Scheduler scheduler;
    scheduler.submit(std::move(plan));
    const std::int64_t every = o.drainEvery > 0 ? o.drainEvery : 256;
    QElapsedTimer timer;
    timer.start();
    result.frames = scheduler.runOffline(o.frames, o.rate, [&](std::int64_t f) {
        if ((f + 1) % every != 0)
            return;
        if (o.drain)
            o.drain();
        if (o.progress && (f + 1) % (every * 16) == 0 && f + 1 < o.frames)
            o.progress(f + 1, o.frames);
    });
    if (o.drain)
        o.drain();
    result.wallSeconds = double(timer.nsecsElapsed()) * 1e-9;
    if (o.progress)
        o.progress(o.frames, o.frames);
    finishRun(scheduler, o, &result);
    return result;
}

OfflineRunResult runPlanLive(std::unique_ptr<Plan> plan, LiveSource& source, const OfflineRunOptions& o, double stallSeconds)
{
    OfflineRunResult result;
    Scheduler scheduler;
    scheduler.submit(std::move(plan));
    auto clock = std::make_unique<ExternalClock>(source.liveRate());
    source.attachClock(clock.get());
    QElapsedTimer timer;
    timer.start();
    scheduler.start(std::move(clock));
    const std::int64_t every = o.drainEvery > 0 ? o.drainEvery : 256;
    std::int64_t drained = 0, lastFrames = 0;
    QElapsedTimer sinceFrame;
    sinceFrame.start();
    QString stalled;
    while (scheduler.framesCooked() < o.frames) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        const std::int64_t done = scheduler.framesCooked();
        if (done != lastFrames) {
            lastFrames = done;
            sinceFrame.restart();
        } else if (sinceFrame.elapsed() > qint64(stallSeconds * 1000)) {
            stalled = source.liveStatus();
            break;
        }
        if (done - drained >= every / 2) {   // rings hold `every`: drain at half
            drained = done;
            if (o.drain)
                o.drain();
            if (o.progress)
                o.progress(done, o.frames);
        }
    }
    source.attachClock(nullptr);
    scheduler.stop();
    result.liveStatus = source.liveStatus();
    result.frames = scheduler.framesCooked();
    result.wallSeconds = double(timer.nsecsElapsed()) * 1e-9;
    if (o.drain)
        o.drain();
    if (!stalled.isEmpty())
        throw RunError{QStringLiteral("%1: no frame for %2 s after %3 frames: %4").arg(o.label).arg(stallSeconds).arg(result.frames).arg(stalled)};
    if (o.progress)
        o.progress(result.frames, o.frames);
    finishRun(scheduler, o, &result);
    return result;
}

nodes::LiveOutput* findLiveOutput(const Plan& plan)
{
    for (std::size_t i = 0; i < plan.opCount(); ++i)
        if (auto* out = dynamic_cast<nodes::LiveOutput*>(&plan.node(i)); out && out->isStreaming())
            return out;
    return nullptr;
}

namespace {

// Paces frames at the wall clock like FixedRateClock but gives each its nominal
// time, frame / rate, as an offline run does; frames from `limit` on wait for stop.
class NominalPacedClock final : public FrameClock {
public:
    NominalPacedClock(double rate, std::int64_t limit) : inner_(rate), limit_(limit) {}
    double rate() const override { return inner_.rate(); }
    bool waitForFrame(FrameContext& frame, const std::atomic<bool>& stop) override
    {
        while (frame.frame >= limit_ && !stop.load(std::memory_order_relaxed))
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        if (frame.frame >= limit_ || !inner_.waitForFrame(frame, stop))
            return false;
        frame.time = double(frame.frame) / inner_.rate();
        return true;
    }
    std::uint64_t lateFrames() const override { return inner_.lateFrames(); }

private:
    FixedRateClock inner_;
    const std::int64_t limit_;
};

} // namespace

OfflineRunResult runPlanPaced(std::unique_ptr<Plan> plan, const OfflineRunOptions& o)
{
    OfflineRunResult result;
    Scheduler scheduler;
    scheduler.submit(std::move(plan));
    QElapsedTimer timer;
    timer.start();
    scheduler.start(std::make_unique<NominalPacedClock>(o.rate, o.frames));
    const std::int64_t every = o.drainEvery > 0 ? o.drainEvery : 256;
    std::int64_t drained = 0;
    while (scheduler.framesCooked() < o.frames) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        const std::int64_t done = scheduler.framesCooked();
        if (done - drained >= every / 2) {
            drained = done;
            if (o.drain)
                o.drain();
            if (o.progress)
                o.progress(done, o.frames);
        }
    }
    scheduler.stop();
    result.frames = scheduler.framesCooked();
    result.wallSeconds = double(timer.nsecsElapsed()) * 1e-9;
    if (o.drain)
        o.drain();
    if (o.progress)
        o.progress(result.frames, o.frames);
    finishRun(scheduler, o, &result);
    return result;
}

} // namespace kg::runs
