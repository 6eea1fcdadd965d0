#include "viewport_window.h"

#include <algorithm>

#include "channel_reader.h"
#include "viewport_hud.h"

#include "body/skeleton.h"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QPlatformSurfaceEvent>

namespace kg::ui {

ViewportWindow::ViewportWindow(QWindow* parent) : QWindow(parent)
{
    setSurfaceType(QSurface::OpenGLSurface);
    setFormat(viewportSurfaceFormat());
    reader_ = ChannelReader::forChannel(QStringLiteral("main"));
}

ViewportWindow::~ViewportWindow() { releaseRhi(); }

void ViewportWindow::setChannel(const QString& name)
{
    if (reader_ && reader_->name() == name)
        return;
    reader_ = ChannelReader::forChannel(name);
    sceneSequence_ = ~std::uint64_t(0);
    autoFrame_ = AutoFrame::First;
    dirty_ = true;
    requestUpdate();
}

void ViewportWindow::forgetFrame()
{
    if (reader_)
        reader_->forget();
    autoFrame_ = AutoFrame::First;
    followAnchored_ = false;
    dirty_ = true;
    requestUpdate();
}

QString ViewportWindow::channel() const { return reader_ ? reader_->name() : QString(); }

void ViewportWindow::userMovesCamera()
{
    if (autoFrame_ == AutoFrame::UntilTracked)
        autoFrame_ = AutoFrame::Off;   // the user's camera from now on
}

void ViewportWindow::setPreset(OrbitCamera::Preset preset)
{
    userMovesCamera();
    camera_.setPreset(preset);
    frameAll();
}

void ViewportWindow::frameAll()
{
    QVector3D centre;
    float radius = 0;
    scene_.bounds(&centre, &radius);
    camera_.frame(centre, radius);
    followAnchored_ = false;
    dirty_ = true;
    requestUpdate();
}

void ViewportWindow::setFollow(bool on)
{
    follow_ = on;
    followAnchored_ = false;
    dirty_ = true;
    requestUpdate();
}

void ViewportWindow::setGhostVisible(bool on)
{
    options_.ghost = on;
    sceneSequence_ = ~std::uint64_t(0);   // rebuild
    dirty_ = true;
    requestUpdate();
}

void ViewportWindow::setTrackersVisible(bool on)
{
    options_.trackers = on;
    sceneSequence_ = ~std::uint64_t(0);
    dirty_ = true;
    requestUpdate();
}

QString ViewportWindow::backendName() const { return rhi_ ? QString::fromLatin1(rhi_->backendName()) : QString(); }

bool ViewportWindow::initRhi()
{
    initTried_ = true;
    fallback_.reset(QRhiGles2InitParams::newFallbackSurface(viewportSurfaceFormat()));
    QRhiGles2InitParams params;
    params.format = viewportSurfaceFormat();
    params.fallbackSurface = fallback_.get();
    params.window = this;
    rhi_.reset(QRhi::create(QRhi::OpenGLES2, &params));
    if (!rhi_) {
        initError_ = tr("OpenGL is not available here, so the 3D viewport cannot draw. The rest of the editor works; "
                        "probes and scopes still show the signals.");
        emit initFailed(initError_);
        return false;
    }
    const int samples = rhi_->supportedSampleCounts().contains(4) ? 4 : 1;
    swapChain_.reset(rhi_->newSwapChain());
    depth_.reset(rhi_->newRenderBuffer(QRhiRenderBuffer::DepthStencil, QSize(), samples,
                                       QRhiRenderBuffer::UsedWithSwapChainOnly));
    swapChain_->setWindow(this);
    swapChain_->setDepthStencil(depth_.get());
    swapChain_->setSampleCount(samples);
    swapChain_->setFlags(QRhiSwapChain::UsedAsTransferSource);
    pass_.reset(swapChain_->newCompatibleRenderPassDescriptor());
    swapChain_->setRenderPassDescriptor(pass_.get());
    QString error;
    if (!renderer_.initialize(rhi_.get(), pass_.get(), samples, &error)) {
        initError_ = error;
        emit initFailed(initError_);
        releaseRhi();
        return false;
    }
    return true;
}

void ViewportWindow::releaseRhi()
{
    renderer_.release();
    pass_.reset();
    depth_.reset();
    swapChain_.reset();
    rhi_.reset();
    fallback_.reset();
    hasSwapChain_ = false;
}

void ViewportWindow::resizeSwapChain()
{
    hasSwapChain_ = swapChain_->createOrResize();
    dirty_ = true;
}

void ViewportWindow::exposeEvent(QExposeEvent*)
{
    if (isExposed() && !rhi_ && !initTried_)
        initRhi();
    if (!rhi_)
        return;
    if (isExposed() && (!hasSwapChain_ || swapChain_->currentPixelSize() != swapChain_->surfacePixelSize()))
        resizeSwapChain();
    if (isExposed() && hasSwapChain_)
        renderFrame();
}

bool ViewportWindow::event(QEvent* e)
{
    switch (e->type()) {
    case QEvent::UpdateRequest:
        if (rhi_ && hasSwapChain_ && isExposed())
            renderFrame();
        break;
    case QEvent::PlatformSurface:
        if (static_cast<QPlatformSurfaceEvent*>(e)->surfaceEventType() == QPlatformSurfaceEvent::SurfaceAboutToBeDestroyed) {
            releaseRhi();
            initTried_ = false;
        }
        break;
    default:
        break;
    }
    return QWindow::event(e);
}

void ViewportWindow::renderFrame(QRhiResourceUpdateBatch* afterPass)
{
    const bool fresh = reader_->poll() || reader_->sequence() != sceneSequence_;
    if (fresh) {
        sceneSequence_ = reader_->sequence();
        scene_.build(reader_->latest(), options_);
        if (autoFrame_ != AutoFrame::Off && scene_.hasPose()) {
            const auto& valid = reader_->latest().trackerValid;
            const bool tracked = std::any_of(valid.begin(), valid.end(), [](bool v) { return v; });
            if (autoFrame_ == AutoFrame::First || tracked)
                frameAll();
            autoFrame_ = tracked ? AutoFrame::Off : AutoFrame::UntilTracked;
        }
        if (follow_ && scene_.hasPose()) {
            const QVector3D waist = scene_.joint(body::idx(body::Joint::Waist));
            if (followAnchored_)
                camera_.translate(QVector3D(waist.x() - followAnchor_.x(), 0, waist.z() - followAnchor_.z()));
            followAnchor_ = waist;
            followAnchored_ = true;
        }
        pendingHud_ = hudLines(reader_->latest(), scene_, reader_->name());
    }
    // The HUD image at most every kHudIntervalMs (its text changes every frame while
    // playing, faster than anyone reads it; painting it costs ~70 us); a change still
    // pending shows on a later display frame.
    if (pendingHud_ != hudLines_ && (!hudClock_.isValid() || hudClock_.elapsed() >= kHudIntervalMs)) {
        hudLines_ = pendingHud_;
        hud_ = paintHud(hudLines_, devicePixelRatio());
        hudClock_.start();
        dirty_ = true;
    }
    if (fresh || dirty_ || afterPass) {
        if (swapChain_->currentPixelSize() != swapChain_->surfacePixelSize())
            resizeSwapChain();
        const QRhi::FrameOpResult r = rhi_->beginFrame(swapChain_.get());
        if (r == QRhi::FrameOpSwapChainOutOfDate) {
            resizeSwapChain();
        } else if (r == QRhi::FrameOpSuccess) {
            renderer_.render(swapChain_->currentFrameCommandBuffer(), swapChain_->currentFrameRenderTarget(), scene_, camera_,
                             &hud_, afterPass);
            rhi_->endFrame(swapChain_.get());
            ++framesDrawn_;
            dirty_ = false;
            emit frameDrawn();
        }
    }
    requestUpdate();   // keep polling the channel at display rate
}

QImage ViewportWindow::grabFrame()
{
    if (!rhi_ || !hasSwapChain_)
        return {};
    QRhiReadbackResult result;
    QRhiResourceUpdateBatch* u = rhi_->nextResourceUpdateBatch();
    u->readBackTexture(QRhiReadbackDescription(), &result);   // no texture: the swapchain's back buffer
    dirty_ = true;
    renderFrame(u);
    rhi_->finish();
    if (result.data.isEmpty())
        return {};
    QImage image(reinterpret_cast<const uchar*>(result.data.constData()), result.pixelSize.width(), result.pixelSize.height(),
                 QImage::Format_RGBA8888_Premultiplied);
    image = image.copy();
    if (rhi_->isYUpInFramebuffer())
        image = image.mirrored();
    return image.convertToFormat(QImage::Format_RGB32);
}

// ---- input ------------------------------------------------------------------------------

void ViewportWindow::mousePressEvent(QMouseEvent* e)
{
    dragButton_ = e->button();
    panDrag_ = e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
    lastMouse_ = e->position();
    emit hoverText(QString(), QPoint());
}

void ViewportWindow::mouseMoveEvent(QMouseEvent* e)
{
    const QPointF d = e->position() - lastMouse_;
    lastMouse_ = e->position();
    if (dragButton_ == Qt::NoButton) {
        updateHover(e->position(), e->globalPosition().toPoint());
        return;
    }
    userMovesCamera();
    const QSize pixels = size();
    if (panDrag_) {
        const float m = camera_.metresPerPixel(pixels);
        camera_.pan(-float(d.x()) * m, float(d.y()) * m);
        followAnchored_ = false;
    } else if (dragButton_ == Qt::LeftButton) {
        camera_.orbit(-float(d.x()) * 0.4f, float(d.y()) * 0.4f);
    } else if (dragButton_ == Qt::RightButton) {
        camera_.zoom(std::pow(1.01f, float(d.y())));
    }
    dirty_ = true;
    requestUpdate();
}

void ViewportWindow::mouseReleaseEvent(QMouseEvent*)
{
    dragButton_ = Qt::NoButton;
    panDrag_ = false;
}

void ViewportWindow::mouseDoubleClickEvent(QMouseEvent*)
{
    userMovesCamera();
    frameAll();
}

void ViewportWindow::wheelEvent(QWheelEvent* e)
{
    userMovesCamera();
    camera_.zoom(std::pow(0.9f, float(e->angleDelta().y()) / 120.0f));
    dirty_ = true;
    requestUpdate();
}

void ViewportWindow::keyPressEvent(QKeyEvent* e)
{
    switch (e->key()) {
    case Qt::Key_F:
        userMovesCamera();
        frameAll();
        break;
    case Qt::Key_1: setPreset(OrbitCamera::Preset::Front); break;
    case Qt::Key_3: setPreset(OrbitCamera::Preset::Side); break;
    case Qt::Key_7: setPreset(OrbitCamera::Preset::Top); break;
    case Qt::Key_L: setFollow(!follow_); break;
    default: QWindow::keyPressEvent(e); return;
    }
}

void ViewportWindow::updateHover(const QPointF& pos, const QPoint& global)
{
    const int j = scene_.pick(camera_, size(), pos);
    if (j < 0) {
        emit hoverText(QString(), global);
        return;
    }
    const QString name = QString::fromLatin1(body::jointName(body::Joint(j))).replace('_', ' ');
    const float error = scene_.jointError(j);
    emit hoverText(error >= 0 ? tr("%1: %2 cm from the truth").arg(name).arg(100.0 * error, 0, 'f', 1) : name, global);
}

} // namespace kg::ui
