// The transport: play / pause / stop / step / seek / speed / loop for one
// GraphRuntime's scheduler, and the bar of controls for it.
//
// Transport (the controller) starts the scheduler's real-time thread with a
// TransportClock and then only talks to that clock (atomics: it never blocks the
// scheduler and never waits for it). Graph time advances exactly 1/rate per frame;
// speed scales the wall-clock pacing only. Stop ends the run (the next play starts
// at time 0 with every node reset, as a fresh run); pause keeps the run and its node
// state. A seek is taken at the next frame boundary (source.take follows the frame
// time), and while paused one frame is cooked at the new time so the views update.
//
// A graph with a live source (nodes::LiveSource::isLive: source.tracker on a
// device, source.vmc_in) runs on the device's clock instead, as kinegraph-cli run
// does: an ExternalClock the source ticks, one frame per device cycle, so a record
// goes out (io.vmc_out) on the frame it arrives; while the device is silent an idle
// frame runs every 0.1 s, so its problems still show. Found on the status ticks after
// a run starts (the run then starts again on that clock, nodes reset) and followed
// across edits (a new instance of the source is attached; a graph that gains or
// loses its live source switches clocks). On a live run pause detaches the clock
// (the pose holds), play attaches it again; step, seek, speed and loop do nothing.
//
// The rate is the runtime's (GraphRuntime::rate, its one owner): a change while
// playing goes on playing at the new rate from the current time (TransportClock::
// setRate); the runtime's probes and scope histories are kept.
//
// Thread: GUI thread. The TransportClock pointer is valid while the scheduler runs
// (the scheduler owns it); Transport drops it whenever it stops the scheduler. The
// live clocks are shared with the scheduler and kept by Transport after their run,
// since a source may still hold one for a moment (a device shared with the next plan).
#pragma once

#include <QIcon>
#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace kg {
class ExternalClock;
class GraphRuntime;
class TransportClock;
} // namespace kg
namespace kg::nodes {
class LiveSource;
}

namespace kg::ui {

class Recording;

class Transport : public QObject {
    Q_OBJECT
public:
    explicit Transport(QObject* parent = nullptr);
    ~Transport() override;

    // Stops the previous runtime's run. nullptr: no runtime (all controls do nothing).
    void setRuntime(GraphRuntime* runtime);
    GraphRuntime* runtime() const { return runtime_; }

    void play();
    void pause();
    void togglePlay();
    void stop();
    void step();
    void seek(double seconds);
    void setSpeed(double speed);
    void setLoop(bool loop);

    // ---- Record (recording.h): the take and the BVH of the run, while it runs ---------
    // Record starts a recording into folder() (and plays, when stopped or paused);
    // pressed again, or Stop, or a new runtime, ends it and closes both files. A
    // recording that cannot start or finish says why with recordingFailed().
    void toggleRecord();
    bool startRecording();
    bool stopRecording();
    bool recording() const;
    Recording* recordingInfo() const { return recording_; }
    // Where Record writes (default: Recording::defaultFolder of no graph file).
    void setRecordFolder(std::function<QString()> folder) { recordFolder_ = std::move(folder); }

    bool running() const;    // the scheduler thread runs (playing or paused)
    bool live() const { return liveClock_ != nullptr; }   // running on a device's clock
    bool playing() const;
    double speed() const { return speed_; }
    bool loop() const { return loop_; }
    double time() const;     // graph time of the last cooked frame (s); 0 when stopped
    // Length of the sources' material (s), from the running plan's status; -1 unknown.
    double duration() const;
    std::uint64_t lateFrames() const;

signals:
    void stateChanged();
    void recordingFailed(const QString& message);

private:
    bool ensureRunning(bool startPaused);
    void applyLoop();
    // Status ticks: the running plan's live source, attached, re-attached, or the
    // run restarted on the clock it needs.
    void followLiveSource();
    void onStatus();   // the runtime's status ticks: the loop's length, the live source
    nodes::LiveSource* currentLiveSource() const;
    bool startLive(nodes::LiveSource* source);
    void detachLive();

    GraphRuntime* runtime_ = nullptr;
    TransportClock* clock_ = nullptr;   // owned by the running scheduler
    std::shared_ptr<ExternalClock> liveClock_;               // the live run's clock
    std::vector<std::shared_ptr<ExternalClock>> pastClocks_;   // see above
    nodes::LiveSource* attached_ = nullptr;                  // in the running plan, ticking liveClock_
    QMetaObject::Connection statusConnection_, rateConnection_;
    double speed_ = 1.0;
    bool loop_ = true;
    double loopLength_ = -1.0;   // the length applyLoop() gave the clock
    Recording* recording_ = nullptr;   // child QObject
    std::function<QString()> recordFolder_;
};

// The controls: play/pause, stop, step, loop, speed, a time slider that scrubs, and
// the time / frame readout. Updated from the runtime's status ticks.
class TransportBar : public QWidget {
    Q_OBJECT
public:
    explicit TransportBar(Transport& transport, QWidget* parent = nullptr);

    void refresh();   // from the transport's state (call on status ticks)
    QToolButton* playButton() const { return play_; }
    QToolButton* loopButton() const { return loop_; }
    QToolButton* recordButton() const { return record_; }
    QSlider* timeSlider() const { return slider_; }

private:
    Transport& transport_;
    QToolButton *play_, *stop_, *step_, *loop_, *record_;
    QComboBox* speed_;
    QIcon playIcon_, pauseIcon_;
    QSlider* slider_;
    QLabel* time_;
    bool scrubbing_ = false;
};

} // namespace kg::ui
