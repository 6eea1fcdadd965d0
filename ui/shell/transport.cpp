#include "transport.h"

#include "graph/graph_rate.h"

#include "recording.h"
#include "transport_icons.h"

#include "graph/graph_runtime.h"
#include "graph/frame_clock.h"
#include "graph/transport_clock.h"
#include "nodes/sources/live_source.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <cmath>

namespace kg::ui {
namespace {

constexpr double kIdleFrameSeconds = 0.1;

// The scheduler owns its clock; a live clock is also Transport's (see transport.h).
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

Transport::Transport(QObject* parent) : QObject(parent), recording_(new Recording(this))
{
    QObject::connect(recording_, &Recording::changed, this, &Transport::stateChanged);
}

Transport::~Transport() { stop(); }

void Transport::setRuntime(GraphRuntime* runtime)
{
    stop();
    QObject::disconnect(statusConnection_);
    QObject::disconnect(rateConnection_);
    runtime_ = runtime;
    if (runtime_) {
        statusConnection_ = QObject::connect(runtime_, &GraphRuntime::statusChanged, this, &Transport::onStatus);
        // A rate change runs on: the clock takes it at its next frame (a live run is
        // paced by its device, whatever the graph's rate).
        rateConnection_ = QObject::connect(runtime_, &GraphRuntime::rateChanged, this, [this](double hz) {
            if (clock_)
                clock_->setRate(hz);
            emit stateChanged();
        });
    }
    emit stateChanged();
}

bool Transport::running() const { return runtime_ && runtime_->scheduler().running(); }

bool Transport::playing() const { return running() && (live() ? attached_ != nullptr : clock_ && clock_->playing()); }

double Transport::time() const
{
    if (!running())
        return 0.0;
    return live() ? liveClock_->lastFrameTime() : clock_ ? clock_->time() : 0.0;
}

nodes::LiveSource* Transport::currentLiveSource() const
{
    // The running plan stays alive on this thread until the runtime's next
    // collectRetired(); its nodes' attachClock is safe from here (atomics).
    const Plan* plan = runtime_ ? runtime_->scheduler().currentPlan() : nullptr;
    if (!plan)
        return nullptr;
    for (std::size_t i = 0; i < plan->opCount(); ++i)
        if (auto* live = dynamic_cast<nodes::LiveSource*>(const_cast<Node*>(&plan->node(i))); live && live->isLive())
            return live;
    return nullptr;
}

bool Transport::startLive(nodes::LiveSource* source)
{
    auto clock = std::make_shared<ExternalClock>(source->liveRate() > 0 ? source->liveRate() : runtime_->rate());
    clock->setIdleFrames(kIdleFrameSeconds);
    if (!runtime_->scheduler().start(std::make_unique<SharedExternalClock>(clock)))
        return false;
    liveClock_ = clock;
    source->attachClock(liveClock_.get());
    attached_ = source;
    return true;
}

void Transport::detachLive()
{
    // Detach only a source still in the running plan (an instance an edit replaced
    // may be gone; whatever it shared keeps our clock alive in pastClocks_).
    if (attached_ && attached_ == currentLiveSource())
        attached_->attachClock(nullptr);
    attached_ = nullptr;
}

void Transport::followLiveSource()
{
    if (!running())
        return;
    nodes::LiveSource* source = currentLiveSource();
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

double Transport::duration() const
{
    if (!runtime_ || !runtime_->status())
        return -1.0;
    return runtime_->status()->sourceDuration;
}

std::uint64_t Transport::lateFrames() const { return runtime_ ? runtime_->scheduler().lateFrames() : 0; }

bool Transport::ensureRunning(bool startPaused)
{
    if (!runtime_)
        return false;
    if (running())
        return true;
    if (runtime_->compiles() == 0 && !runtime_->sync())
        return false;   // nothing has ever compiled: nothing to run
    if (nodes::LiveSource* source = currentLiveSource(); source && !startPaused)
        return startLive(source);
    auto clock = std::make_unique<TransportClock>(runtime_->rate(), !startPaused);
    clock->setSpeed(speed_);
    clock_ = clock.get();
    if (!runtime_->scheduler().start(std::move(clock))) {
        clock_ = nullptr;
        return false;
    }
    applyLoop();
    return true;
}

void Transport::applyLoop()
{
    loopLength_ = duration();
    if (clock_)
        clock_->setLoop(loop_ && loopLength_ > 0, std::max(0.0, loopLength_));
}

void Transport::onStatus()
{
    // The loop's length is the running plan's length, known only from its status:
    // a run started from stopped has none yet when it starts (it looped only after
    // loop was toggled), and an edit may change it (another take).
    if (clock_ && duration() != loopLength_)
        applyLoop();
    followLiveSource();
}

void Transport::play()
{
    if (running() && !live() && currentLiveSource()) {
        stop();   // paused on the transport's clock: play runs on the device's
        ensureRunning(false);
    } else if (running() && live()) {
        if (!attached_)
            if (nodes::LiveSource* source = currentLiveSource()) {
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

void Transport::pause()
{
    if (running() && live())
        detachLive();
    else if (running() && clock_)
        clock_->pause();
    emit stateChanged();
}

void Transport::togglePlay() { playing() ? pause() : play(); }

void Transport::stop()
{
    stopRecording();   // the run ends: so does its recording
    detachLive();
    if (runtime_ && runtime_->scheduler().running())
        runtime_->scheduler().stop();
    clock_ = nullptr;
    if (liveClock_)
        pastClocks_.push_back(std::move(liveClock_));
    liveClock_.reset();
    emit stateChanged();
}

void Transport::step()
{
    if (!running())
        ensureRunning(true);
    else if (clock_ && clock_->playing())
        clock_->pause();
    if (clock_)
        clock_->step();
    emit stateChanged();
}

void Transport::seek(double seconds)
{
    if (!running())
        ensureRunning(true);
    if (clock_)
        clock_->seek(std::max(0.0, seconds));
    emit stateChanged();
}

void Transport::setSpeed(double speed)
{
    speed_ = speed > 0 ? speed : 1.0;
    if (clock_)
        clock_->setSpeed(speed_);
    emit stateChanged();
}

bool Transport::recording() const { return recording_->active(); }

void Transport::toggleRecord() { recording() ? (void)stopRecording() : (void)startRecording(); }

bool Transport::startRecording()
{
    if (!runtime_ || recording())
        return false;
    if (runtime_->compiles() == 0 && !runtime_->sync()) {
        emit recordingFailed(tr("Cannot record: the graph does not compile"));
        return false;
    }
    const QString folder = recordFolder_ ? recordFolder_() : Recording::defaultFolder({});
    QString why;
    if (!recording_->start(*runtime_, folder, &why)) {
        emit recordingFailed(tr("Cannot record: %1").arg(why));
        emit stateChanged();
        return false;
    }
    if (!playing())
        play();
    emit stateChanged();
    return true;
}

bool Transport::stopRecording()
{
    if (!recording())
        return true;
    QString why;
    const bool ok = recording_->stop(&why);
    if (!ok)
        emit recordingFailed(tr("The recording was not written completely: %1").arg(why));
    emit stateChanged();
    return ok;
}

void Transport::setLoop(bool loop)
{
    loop_ = loop;
    applyLoop();
    emit stateChanged();
}

// ---- the bar -------------------------------------------------------------------------------

TransportBar::TransportBar(Transport& transport, QWidget* parent) : QWidget(parent), transport_(transport)
{
    setObjectName(QStringLiteral("transportBar"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->setSpacing(4);
    const QColor ink = palette().color(QPalette::ButtonText);
    auto button = [this, layout, ink](TransportGlyph glyph, const QString& name, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setObjectName(name);
        b->setIcon(transportIcon(glyph, ink));
        b->setIconSize(QSize(16, 16));
        b->setToolTip(tip);
        b->setAutoRaise(true);
        layout->addWidget(b);
        return b;
    };
    playIcon_ = transportIcon(TransportGlyph::Play, ink);
    pauseIcon_ = transportIcon(TransportGlyph::Pause, ink);
    play_ = button(TransportGlyph::Play, QStringLiteral("playButton"), tr("Play / pause (Ctrl+Space, or Run menu)"));
    stop_ = button(TransportGlyph::Stop, QStringLiteral("stopButton"), tr("Stop: end the run; the next play starts from the beginning"));
    step_ = button(TransportGlyph::Step, QStringLiteral("stepButton"), tr("Step one frame"));
    loop_ = button(TransportGlyph::Loop, QStringLiteral("loopButton"), tr("Loop the take"));
    loop_->setCheckable(true);
    loop_->setChecked(transport_.loop());
    record_ = new QToolButton(this);
    record_->setObjectName(QStringLiteral("recordButton"));
    record_->setText(tr("● Rec"));
    record_->setToolTip(tr("Record the run: the trackers as a take (.csv) and the pose as BVH, in the recordings "
                           "folder beside the graph; press again (or Stop) to close both files"));
    record_->setCheckable(true);
    record_->setAutoRaise(true);
    layout->addWidget(record_);
    speed_ = new QComboBox(this);
    for (double s : {0.1, 0.25, 0.5, 1.0, 2.0})
        speed_->addItem(QStringLiteral("%1×").arg(s), s);
    speed_->setCurrentIndex(3);
    speed_->setToolTip(tr("Playback speed (wall-clock pacing; graph time stays 1/rate per frame)"));
    layout->addWidget(speed_);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName(QStringLiteral("timeSlider"));
    slider_->setRange(0, 0);
    slider_->setToolTip(tr("Scrub the take"));
    layout->addWidget(slider_, 1);
    time_ = new QLabel(this);
    time_->setMinimumWidth(150);
    time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    time_->setTextFormat(Qt::PlainText);
    layout->addWidget(time_);

    QObject::connect(play_, &QToolButton::clicked, &transport_, &Transport::togglePlay);
    QObject::connect(stop_, &QToolButton::clicked, &transport_, &Transport::stop);
    QObject::connect(step_, &QToolButton::clicked, &transport_, &Transport::step);
    QObject::connect(loop_, &QToolButton::toggled, &transport_, &Transport::setLoop);
    QObject::connect(record_, &QToolButton::clicked, &transport_, &Transport::toggleRecord);
    QObject::connect(speed_, &QComboBox::currentIndexChanged, this,
                     [this](int i) { transport_.setSpeed(speed_->itemData(i).toDouble()); });
    QObject::connect(slider_, &QSlider::sliderPressed, this, [this] { scrubbing_ = true; });
    QObject::connect(slider_, &QSlider::sliderReleased, this, [this] { scrubbing_ = false; });
    QObject::connect(slider_, &QSlider::valueChanged, this, [this](int ms) {
        if (scrubbing_ || slider_->hasFocus())
            transport_.seek(ms / 1000.0);
    });
    QObject::connect(&transport_, &Transport::stateChanged, this, &TransportBar::refresh);
    refresh();
}

void TransportBar::refresh()
{
    play_->setIcon(transport_.playing() ? pauseIcon_ : playIcon_);
    record_->setChecked(transport_.recording());   // clicked, not toggled: setting it records nothing
    const double duration = transport_.duration();
    const double t = transport_.time();
    if (!scrubbing_) {
        const QSignalBlocker block(slider_);
        slider_->setRange(0, duration > 0 ? int(std::lround(duration * 1000.0)) : 0);
        slider_->setValue(int(std::lround(t * 1000.0)));
    }
    const double rate = transport_.runtime() ? transport_.runtime()->rate() : 0.0;
    const QString state = !transport_.running() ? tr("stopped") : transport_.playing() ? tr("playing") : tr("paused");
    time_->setText(QStringLiteral("%1 / %2 s  f %3  %4")
                       .arg(t, 0, 'f', 2)
                       .arg(duration > 0 ? QString::number(duration, 'f', 2) : QStringLiteral("–"))
                       .arg(qint64(frameAt(t, rate)))
                       .arg(state));
}

} // namespace kg::ui
