// Playback: play / pause / stop / step / seek / speed / loop of one GraphRuntime's
// run. The runtime owns it (GraphRuntime::playback()); it is the only thing that
// starts and stops the runtime's Scheduler, so a view (ui/shell/transport.h, a test,
// a script) only asks it.
//
// A run on the transport's clock: Playback starts the scheduler's real-time thread
// with a TransportClock and then only talks to that clock (atomics: it never blocks
// the scheduler and never waits for it). Graph time advances exactly 1/rate per
// frame; speed scales the wall-clock pacing only. Stop ends the run: every node
// completes its output (Node::finishOutput, so a BVH writer's file is whole on Stop,
// not when the window closes), and the next play starts at time 0 with every node
// reset, as a fresh run. Pause keeps the run and
// its node state. A seek is taken at the next frame boundary (source.take follows the
// frame time), and while paused one frame is cooked at the new time so views update.
// Loop wraps at the running plan's source length (NodeStatusSnapshot::sourceDuration),
// re-read on every status tick, since a run started from stopped knows it only after
// its first status and an edit may change it.
//
// A graph with a live source (graph/live_source.h: source.tracker on a device,
// source.vmc_in) runs on the device's clock instead, as kinegraph-cli run does: an
// ExternalClock the source ticks, one frame per device cycle, so a record goes out
// (io.vmc_out) on the frame it arrives; while the device is silent an idle frame runs
// every 0.1 s, so its problems still show. Found on the status ticks after a run
// starts (the run then starts again on that clock, nodes reset) and followed across
// edits (a new instance of the source is attached; a graph that gains or loses its
// live source switches clocks). On a live run pause detaches the clock (the pose
// holds), play attaches it again; step, seek, speed and loop do nothing.
//
// The rate is the runtime's (GraphRuntime::rate): a change while playing goes on at
// the new rate from the current time (TransportClock::setRate); probes and scope
// histories are kept.
//
// Thread: the runtime's (control / GUI) thread. The TransportClock pointer is valid
// while the scheduler runs (the scheduler owns it) and is dropped whenever Playback
// stops it. The live clocks are shared with the scheduler and kept after their run,
// since a source may still hold one for a moment (a device shared with the next plan).
// Failure: play/step/seek on a graph that has never compiled start nothing (running()
// stays false; the runtime's lastErrors() say why).
#pragma once

#include <QObject>

#include <cstdint>
#include <memory>
#include <vector>

namespace kg {

class ExternalClock;
class GraphRuntime;
class LiveSource;
class TransportClock;

class Playback : public QObject {
    Q_OBJECT
public:
    explicit Playback(GraphRuntime& runtime);   // made by GraphRuntime
    ~Playback() override;                       // stops the run

    void play();
    void pause();
    void togglePlay();
    void stop();
    void step();
    void seek(double seconds);
    void setSpeed(double speed);   // > 0; anything else is 1
    void setLoop(bool loop);

    bool running() const;    // the scheduler thread runs (playing or paused)
    bool live() const { return liveClock_ != nullptr; }   // running on a device's clock
    bool playing() const;
    double speed() const { return speed_; }
    bool loop() const { return loop_; }
    double time() const;     // graph time of the last cooked frame (s); 0 when stopped
    // Frames per second of the run now: the live device's cycle rate on its clock,
    // else the runtime's rate (the graph's), also while stopped.
    double frameRate() const;
    // Length of the sources' material (s), from the runtime's status; -1 unknown.
    double duration() const;
    std::uint64_t lateFrames() const;

signals:
    void stateChanged();
    // The run is about to end (Stop, a switch of clocks, the runtime going): whatever
    // records the run (ui/shell/recording.h) closes its files now.
    void runEnding();
    // The run has ended and every node of the running plan completed its output
    // (Node::finishOutput: a BVH writer's FILE.part renamed to FILE): `errors` holds
    // "node: reason" for each that could not; empty when all were written.
    void outputsFinished(const QStringList& errors);

private:
    bool ensureRunning(bool startPaused);
    void applyLoop();
    void followLiveSource();
    void onStatus();
    void onRate(double hz);
    LiveSource* currentLiveSource() const;
    bool startLive(LiveSource* source);
    void detachLive();
    void finishOutputs();

    GraphRuntime& runtime_;
    TransportClock* clock_ = nullptr;   // owned by the running scheduler
    std::shared_ptr<ExternalClock> liveClock_;                 // the live run's clock
    std::vector<std::shared_ptr<ExternalClock>> pastClocks_;   // see above
    LiveSource* attached_ = nullptr;    // in the running plan, ticking liveClock_
    double speed_ = 1.0;
    bool loop_ = true;
    double loopLength_ = -1.0;          // the length applyLoop() gave the clock
};

} // namespace kg
