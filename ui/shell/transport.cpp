#include "transport.h"

#include "graph/graph_rate.h"

#include "recording.h"
#include "transport_icons.h"

#include "graph/graph_runtime.h"
#include "graph/playback.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <cmath>

namespace kg::ui {

Transport::Transport(QObject* parent) : QObject(parent), recording_(new Recording(this))
{
    QObject::connect(recording_, &Recording::changed, this, &Transport::stateChanged);
}

Transport::~Transport() { setRuntime(nullptr); }

void Transport::setRuntime(GraphRuntime* runtime)
{
    stop();
    for (const auto& c : connections_)
        QObject::disconnect(c);
    connections_.clear();
    runtime_ = runtime;
    if (runtime_) {
        Playback* p = &runtime_->playback();
        connections_.push_back(QObject::connect(p, &Playback::stateChanged, this, &Transport::stateChanged));
        connections_.push_back(QObject::connect(p, &Playback::runEnding, this, [this] { stopRecording(); }));
        // The runtime going while its run is recorded: the recording ends first.
        connections_.push_back(QObject::connect(runtime_, &QObject::destroyed, this, [this] {
            stopRecording();
            runtime_ = nullptr;
            connections_.clear();
        }));
    }
    emit stateChanged();
}

Playback* Transport::playback() const { return runtime_ ? &runtime_->playback() : nullptr; }

bool Transport::running() const { return playback() && playback()->running(); }
bool Transport::live() const { return playback() && playback()->live(); }
bool Transport::playing() const { return playback() && playback()->playing(); }
double Transport::speed() const { return playback() ? playback()->speed() : 1.0; }
bool Transport::loop() const { return playback() ? playback()->loop() : true; }
double Transport::time() const { return playback() ? playback()->time() : 0.0; }
double Transport::duration() const { return playback() ? playback()->duration() : -1.0; }
double Transport::frameRate() const { return playback() ? playback()->frameRate() : 0.0; }
std::uint64_t Transport::lateFrames() const { return playback() ? playback()->lateFrames() : 0; }

void Transport::play()
{
    if (Playback* p = playback())
        p->play();
}

void Transport::pause()
{
    if (Playback* p = playback())
        p->pause();
}

void Transport::togglePlay()
{
    if (playing()) {
        pause();
        return;
    }
    if (userStart_)
        userStart_();
    play();
}

void Transport::stop()
{
    stopRecording();   // the run ends: so does its recording
    if (Playback* p = playback())
        p->stop();
    emit stateChanged();
}

void Transport::step()
{
    if (Playback* p = playback())
        p->step();
}

void Transport::seek(double seconds)
{
    if (Playback* p = playback())
        p->seek(seconds);
}

void Transport::setSpeed(double speed)
{
    if (Playback* p = playback())
        p->setSpeed(speed);
}

void Transport::setLoop(bool loop)
{
    if (Playback* p = playback())
        p->setLoop(loop);
}

bool Transport::recording() const { return recording_->active(); }

void Transport::toggleRecord()
{
    if (recording()) {
        stopRecording();
        return;
    }
    if (userStart_)
        userStart_();
    startRecording();
}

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
    const double rate = transport_.frameRate();
    const QString state = !transport_.running() ? tr("stopped") : transport_.playing() ? tr("playing") : tr("paused");
    time_->setText(QStringLiteral("%1 / %2 s  f %3  %4")
                       .arg(t, 0, 'f', 2)
                       .arg(duration > 0 ? QString::number(duration, 'f', 2) : QStringLiteral("–"))
                       .arg(qint64(frameAt(t, rate)))
                       .arg(state));
}

} // namespace kg::ui
