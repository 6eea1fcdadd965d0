// The transport: the controls of one GraphRuntime's run and its recording.
//
// Transport (the controller) owns no clock and starts nothing: play / pause / stop /
// step / seek / speed / loop ask the runtime's Playback (graph/playback.h, which owns
// the clock, the loop, the live device's clock and the scheduler's start and stop),
// and its state is read back from there. What the transport adds is Record
// (recording.h): a recording ends with the run, whoever ends it (Stop, a switch to a
// live source's clock, another runtime).
//
// Thread: GUI thread.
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
class GraphRuntime;
class Playback;
} // namespace kg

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
    // The user's Play / Pause (the toolbar, Run > Play, its shortcut): before it starts
    // playing it calls the user-start hook; play() from code does not.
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
    // The user's Record; before it starts recording it calls the user-start hook.
    void toggleRecord();
    bool startRecording();
    bool stopRecording();
    bool recording() const;
    Recording* recordingInfo() const { return recording_; }
    // Where Record writes (default: Recording::defaultFolder of no graph file).
    void setRecordFolder(std::function<QString()> folder) { recordFolder_ = std::move(folder); }
    // Called when the user starts the run (togglePlay, toggleRecord): the editor arms
    // the graph's outputs there (nodes/io/output_files.h), so a graph opened and
    // played at once by the program writes nothing until the user asks.
    void setUserStartHook(std::function<void()> hook) { userStart_ = std::move(hook); }

    // The runtime's Playback state (playback.h); with no runtime: stopped, speed 1,
    // loop on, time 0, duration -1.
    bool running() const;
    bool live() const;
    bool playing() const;
    double speed() const;
    bool loop() const;
    double time() const;
    double duration() const;
    double frameRate() const;   // Playback::frameRate; 0 with no runtime
    std::uint64_t lateFrames() const;

signals:
    void stateChanged();
    void recordingFailed(const QString& message);

private:
    Playback* playback() const;   // the runtime's, or nullptr

    GraphRuntime* runtime_ = nullptr;
    std::vector<QMetaObject::Connection> connections_;   // to the runtime's Playback
    Recording* recording_ = nullptr;   // child QObject
    std::function<QString()> recordFolder_;
    std::function<void()> userStart_;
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
