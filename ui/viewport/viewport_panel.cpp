#include "viewport_panel.h"

#include "ui/viewport/viewport_window.h"

#include "graph/graph_document.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>

namespace kg::ui {

bool ViewportPanel::openGlAvailable(QString* why)
{
    static int available = -1;   // GUI thread
    static QString reason;
    if (available < 0) {
        QOffscreenSurface surface;
        surface.create();
        QOpenGLContext context;
        available = context.create() && context.makeCurrent(&surface) ? 1 : 0;
        if (available)
            context.doneCurrent();
        else
            reason = qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")
                         ? tr("OpenGL is not available: there is no display. The 3D viewport needs one (under a headless "
                              "system, xvfb-run); the rest of the editor works.")
                         : tr("OpenGL is not available: no GL context could be made. The rest of the editor works.");
    }
    if (why)
        *why = reason;
    return available == 1;
}

ViewportPanel::ViewportPanel(const GraphDocument& doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 2, 4, 2);
    bar->setSpacing(2);
    layout->addLayout(bar);

    channelBox_ = new QComboBox(this);
    channelBox_->setObjectName(QStringLiteral("channelBox"));
    channelBox_->setToolTip(tr("Pose channel: the channel parameter of a Skeleton Render node"));
    bar->addWidget(new QLabel(tr("Channel"), this));
    bar->addWidget(channelBox_);
    bar->addSpacing(8);

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("viewportMessage"));
    message_->setWordWrap(true);
    message_->setAlignment(Qt::AlignCenter);
    message_->setMargin(24);

    auto button = [&](const QString& text, const QString& tip, bool checkable = false) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setToolTip(tip);
        b->setCheckable(checkable);
        b->setAutoRaise(true);
        bar->addWidget(b);
        return b;
    };
    QToolButton* front = button(tr("Front"), tr("Look at the performer from the front (1)"));
    QToolButton* side = button(tr("Side"), tr("Look from the performer's left (3)"));
    QToolButton* top = button(tr("Top"), tr("Look down from above (7)"));
    QToolButton* frame = button(tr("Frame"), tr("Frame the performer (F, or double click)"));
    bar->addSpacing(8);
    QToolButton* follow = button(tr("Follow"), tr("Keep the performer in view as they move (L)"), true);
    QToolButton* ghost = button(tr("Ghost"), tr("Show the mocap truth translucent beside the reconstruction"), true);
    QToolButton* trackers = button(tr("Trackers"), tr("Show a triad on each tracker"), true);
    ghost->setChecked(true);
    trackers->setChecked(true);
    bar->addStretch(1);

    QString why;
    if (openGlAvailable(&why)) {
        window_ = new ViewportWindow;
        container_ = QWidget::createWindowContainer(window_, this);
        container_->setObjectName(QStringLiteral("viewportContainer"));
        container_->setMinimumSize(240, 180);
        container_->setFocusPolicy(Qt::StrongFocus);
        layout->addWidget(container_, 1);
        message_->hide();
        layout->addWidget(message_);
        QObject::connect(window_, &ViewportWindow::initFailed, this, [this](const QString& reason) {
            message_->setText(reason);
            message_->show();
            container_->hide();
        });
        QObject::connect(window_, &ViewportWindow::hoverText, this, [this](const QString& text, const QPoint& global) {
            if (text.isEmpty())
                QToolTip::hideText();
            else
                QToolTip::showText(global, text, container_);
        });
        QObject::connect(front, &QToolButton::clicked, this, [this] { window_->setPreset(OrbitCamera::Preset::Front); });
        QObject::connect(side, &QToolButton::clicked, this, [this] { window_->setPreset(OrbitCamera::Preset::Side); });
        QObject::connect(top, &QToolButton::clicked, this, [this] { window_->setPreset(OrbitCamera::Preset::Top); });
        QObject::connect(frame, &QToolButton::clicked, this, [this] { window_->frameAll(); });
        QObject::connect(follow, &QToolButton::toggled, this, [this](bool on) { window_->setFollow(on); });
        QObject::connect(ghost, &QToolButton::toggled, this, [this](bool on) { window_->setGhostVisible(on); });
        QObject::connect(trackers, &QToolButton::toggled, this, [this](bool on) { window_->setTrackersVisible(on); });
        QObject::connect(channelBox_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
            if (!name.isEmpty())
                window_->setChannel(name);
        });
    } else {
        message_->setText(why);
        layout->addWidget(message_, 1);
        for (QToolButton* b : {front, side, top, frame, follow, ghost, trackers})
            b->setEnabled(false);
    }
    QObject::connect(&doc_, &GraphDocument::changed, this, &ViewportPanel::refreshChannels);
    refreshChannels();
}

QImage ViewportPanel::snapshot()
{
    QImage image = grab().toImage();
    if (window_ && container_->isVisible()) {
        const QImage frame = window_->grabFrame();
        QPainter p(&image);
        p.drawImage(QRect(container_->mapTo(this, QPoint(0, 0)), container_->size()), frame);
    }
    return image;
}

QString ViewportPanel::message() const { return message_->isVisible() || !window_ ? message_->text() : QString(); }

QStringList ViewportPanel::channels() const
{
    QStringList names;
    for (NodeId id : doc_.nodeIds()) {
        const NodeRecord* n = doc_.node(id);
        if (n->type == QLatin1String("body.skeleton_render")) {
            const QString c = n->params.value(QStringLiteral("channel"), QStringLiteral("main")).toString();
            if (!names.contains(c))
                names << c;
        }
    }
    return names;
}

QString ViewportPanel::channel() const { return channelBox_->currentText(); }

void ViewportPanel::setChannel(const QString& name)
{
    if (channelBox_->findText(name) < 0)
        channelBox_->addItem(name);
    channelBox_->setCurrentText(name);
}

void ViewportPanel::refreshChannels()
{
    const QString current = channelBox_->currentText();
    QStringList names = channels();
    if (names.isEmpty())
        names << QStringLiteral("main");
    if (!current.isEmpty() && !names.contains(current))
        names << current;   // a channel the user picked stays until they pick another
    QStringList had;
    for (int i = 0; i < channelBox_->count(); ++i)
        had << channelBox_->itemText(i);
    if (had == names)
        return;
    const QSignalBlocker block(channelBox_);
    channelBox_->clear();
    channelBox_->addItems(names);
    channelBox_->setCurrentText(current.isEmpty() ? names.first() : current);
    channelBox_->setEnabled(names.size() > 1 || window_);
    if (window_)
        window_->setChannel(channelBox_->currentText());
}

void ViewportPanel::forgetFrame()
{
    if (window_)
        window_->forgetFrame();
}

} // namespace kg::ui
