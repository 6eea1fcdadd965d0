#include "playback.h"

#include "frame_clock.h"
#include "graph_runtime.h"
#include "live_source.h"
#include "transport_clock.h"

#include <algorithm>

namespace kg {
namespace {

constexpr double kIdleFrameSeconds = 0.1;

// The scheduler owns its clock; a live clock is also Playback's (see playback.h).
class SharedExternalClock final : public FrameClock {
public:
    explicit SharedExternalClock(std::shared_ptr<ExternalClock> c) : c_(std::move(c)) {}
    double rate() const override { return c_->rate(); }
    bool waitForFrame(FrameContext& frame, const std::atomic<bool>& stop) override { return c_->waitForFrame(frame, stop); }
    void wake() override { c_->wake(); }

private:
    std::shared_ptr<ExternalClock> c_;
};

} // namespace

Playback::Playback(GraphRuntime& runtime) : runtime_(runtime)
{
    QObject::connect(&runtime_, &GraphRuntime::statusChanged, this, &Playback::onStatus);
    QObject::connect(&runtime_, &GraphRuntime::rateChanged, this, &Playback::onRate);
}

Playback::~Playback() { stop(); }

bool Playback::running() const { return runtime_.scheduler().running(); }

bool Playback::playing() const { return running() && (live() ? attached_ != nullptr : clock_ && clock_->playing()); }

double Playback::time() const
{
    if (!running())
        return 0.0;
    return live() ? liveClock_->lastFrameTime() : clock_ ? clock_->time() : 0.0;
}

double Playback::frameRate() const { return live() ? liveClock_->rate() : runtime_.rate(); }

double Playback::duration() const
{
    const auto status = runtime_.status();
    return status ? status->sourceDuration : -1.0;
}

std::uint64_t Playback::lateFrames() const { return runtime_.scheduler().lateFrames(); }

LiveSource* Playback::currentLiveSource() const
{
    // The running plan stays alive on this thread until the runtime's next
    // collectRetired(); its nodes' attachClock is safe from here (atomics).
    const Plan* plan = runtime_.scheduler().currentPlan();
    return plan ? findLiveSource(*plan) : nullptr;
}

bool Playback::startLive(LiveSource* source)
{
    auto clock = std::make_shared<ExternalClock>(source->liveRate() > 0 ? source->liveRate() : runtime_.rate());
    clock->setIdleFrames(kIdleFrameSeconds);
    if (!runtime_.scheduler().start(std::make_unique<SharedExternalClock>(clock)))
        return false;
    liveClock_ = clock;
    source->attachClock(liveClock_.get());
    attached_ = source;
    return true;
}

void Playback::detachLive()
{
    // Detach only a source still in the running plan (an instance an edit replaced
    // may be gone; whatever it shared keeps our clock alive in pastClocks_).
    if (attached_ && attached_ == currentLiveSource())
        attached_->attachClock(nullptr);
    attached_ = nullptr;
}

void Playback::followLiveSource()
{
    if (!running())
        return;
    LiveSource* source = currentLiveSource();
    if (live() && source && attached_ && source != attached_) {
        source->attachClock(liveClock_.get());   // an edit made a new instance
        attached_ = source;
        return;
    }
    if (live() == (source != nullptr))
        return;
    const bool wasPlaying = playing();
    if (source && !wasPlaying)
        return;   // paused on the transport's clock (a step, a seek): left so until play
    // The graph needs the other clock: run again on it.
    stop();
    if (source && wasPlaying) {
        if (!startLive(source))
            return;
    } else {
        ensureRunning(!wasPlaying);
    }
    emit stateChanged();
}

bool Playback::ensureRunning(bool startPaused)
{
    if (running())
        return true;
    if (runtime_.compiles() == 0 && !runtime_.sync())
        return false;   // nothing has ever compiled: nothing to run
    if (LiveSource* source = currentLiveSource(); source && !startPaused)
        return startLive(source);
    auto clock = std::make_unique<TransportClock>(runtime_.rate(), !startPaused);
    clock->setSpeed(speed_);
    clock_ = clock.get();
    if (!runtime_.scheduler().start(std::move(clock))) {
        clock_ = nullptr;
        return false;
    }
    applyLoop();
    return true;
}

void Playback::applyLoop()
{
    loopLength_ = duration();
    if (clock_)
        clock_->setLoop(loop_ && loopLength_ > 0, std::max(0.0, loopLength_));
}

void Playback::onStatus()
{
    if (clock_ && duration() != loopLength_)
        applyLoop();
    followLiveSource();
}

void Playback::onRate(double hz)
{
    // The clock takes it at its next frame (a live run is paced by its device,
    // whatever the graph's rate).
    if (clock_)
        clock_->setRate(hz);
    emit stateChanged();
}

void Playback::play()
{
    if (running() && !live() && currentLiveSource()) {
        stop();   // paused on the transport's clock: play runs on the device's
        ensureRunning(false);
    } else if (running() && live()) {
        if (!attached_)
            if (LiveSource* source = currentLiveSource()) {
                source->attachClock(liveClock_.get());
                attached_ = source;
            }
    } else if (running() && clock_) {
        clock_->play();
    } else {
        ensureRunning(false);
    }
    emit stateChanged();
}

void Playback::pause()
{
    if (running() && live())
        detachLive();
    else if (running() && clock_)
        clock_->pause();
    emit stateChanged();
}

void Playback::togglePlay() { playing() ? pause() : play(); }

void Playback::stop()
{
    const bool ran = running();
    if (ran)
        emit runEnding();
    detachLive();
    if (runtime_.scheduler().running())
        runtime_.scheduler().stop();
    if (ran)
        finishOutputs();
    clock_ = nullptr;
    if (liveClock_)
        pastClocks_.push_back(std::move(liveClock_));
    liveClock_.reset();
    emit stateChanged();
}

void Playback::finishOutputs()
{
    if (const Plan* plan = runtime_.scheduler().currentPlan())
        emit outputsFinished(plan->finishOutputs());
}

void Playback::step()
{
    if (!running())
        ensureRunning(true);
    else if (clock_ && clock_->playing())
        clock_->pause();
    if (clock_)
        clock_->step();
    emit stateChanged();
}

void Playback::seek(double seconds)
{
    if (!running())
        ensureRunning(true);
    if (clock_)
        clock_->seek(std::max(0.0, seconds));
    emit stateChanged();
}

void Playback::setSpeed(double speed)
{
    speed_ = speed > 0 ? speed : 1.0;
    if (clock_)
        clock_->setSpeed(speed_);
    emit stateChanged();
}

void Playback::setLoop(bool loop)
{
    loop_ = loop;
    applyLoop();
    emit stateChanged();
}

} // namespace kg
