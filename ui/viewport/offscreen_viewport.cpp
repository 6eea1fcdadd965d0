#include "offscreen_viewport.h"

#include "viewport_hud.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>

namespace kg::ui {

OffscreenViewport::OffscreenViewport() = default;

OffscreenViewport::~OffscreenViewport()
{
    renderer_.release();   // RHI resources before the QRhi
    target_.reset();
    pass_.reset();
    depth_.reset();
    colorMsaa_.reset();
    texture_.reset();
    rhi_.reset();
}

QString OffscreenViewport::backendName() const { return rhi_ ? QString::fromLatin1(rhi_->backendName()) : QString(); }

bool OffscreenViewport::initialize(Backend backend, QSize size, int sampleCount, QString* error)
{
    if (backend == Backend::OpenGL) {
        surface_.reset(QRhiGles2InitParams::newFallbackSurface(viewportSurfaceFormat()));
        QRhiGles2InitParams params;
        params.format = viewportSurfaceFormat();
        params.fallbackSurface = surface_.get();
        rhi_.reset(QRhi::create(QRhi::OpenGLES2, &params));
        if (!rhi_) {
            *error = QStringLiteral("OpenGL is not available (no GL context could be made%1)")
                         .arg(qEnvironmentVariableIsEmpty("DISPLAY") ? QStringLiteral("; there is no X display: run under xvfb-run")
                                                                     : QString());
            return false;
        }
    } else {
        QRhiNullInitParams params;
        rhi_.reset(QRhi::create(QRhi::Null, &params));
        if (!rhi_) {
            *error = QStringLiteral("the RHI Null backend could not be created");
            return false;
        }
    }
    if (!rhi_->supportedSampleCounts().contains(sampleCount))
        sampleCount = 1;
    texture_.reset(rhi_->newTexture(QRhiTexture::RGBA8, size, 1, QRhiTexture::RenderTarget | QRhiTexture::UsedAsTransferSource));
    depth_.reset(rhi_->newRenderBuffer(QRhiRenderBuffer::DepthStencil, size, sampleCount));
    if (!texture_->create() || !depth_->create()) {
        *error = QStringLiteral("could not create a %1x%2 render target").arg(size.width()).arg(size.height());
        return false;
    }
    QRhiColorAttachment color;
    if (sampleCount > 1) {
        colorMsaa_.reset(rhi_->newRenderBuffer(QRhiRenderBuffer::Color, size, sampleCount));
        if (!colorMsaa_->create()) {
            *error = QStringLiteral("could not create a multisampled render target");
            return false;
        }
        color.setRenderBuffer(colorMsaa_.get());
        color.setResolveTexture(texture_.get());
    } else {
        color.setTexture(texture_.get());
    }
    QRhiTextureRenderTargetDescription desc(color);
    desc.setDepthStencilBuffer(depth_.get());
    target_.reset(rhi_->newTextureRenderTarget(desc));
    pass_.reset(target_->newCompatibleRenderPassDescriptor());
    target_->setRenderPassDescriptor(pass_.get());
    if (!target_->create()) {
        *error = QStringLiteral("could not create the render target");
        return false;
    }
    return renderer_.initialize(rhi_.get(), pass_.get(), sampleCount, error);
}

bool OffscreenViewport::renderFrame(const nodes::ViewFrame& frame, QRhiReadbackResult* readback)
{
    scene_.build(frame, options_);
    if (hudEnabled_)
        hud_ = paintHud(hudLines(frame, scene_, hudChannel_));
    QRhiCommandBuffer* cb = nullptr;
    if (rhi_->beginOffscreenFrame(&cb) != QRhi::FrameOpSuccess)
        return false;
    QRhiResourceUpdateBatch* after = nullptr;
    if (readback) {
        after = rhi_->nextResourceUpdateBatch();
        after->readBackTexture(QRhiReadbackDescription(texture_.get()), readback);
    }
    renderer_.render(cb, target_.get(), scene_, camera_, hudEnabled_ ? &hud_ : nullptr, after);
    return rhi_->endOffscreenFrame() == QRhi::FrameOpSuccess;
}

bool OffscreenViewport::renderWithoutReadback(const nodes::ViewFrame& frame) { return renderFrame(frame, nullptr); }

QImage OffscreenViewport::render(const nodes::ViewFrame& frame, QString* error)
{
    QRhiReadbackResult result;
    if (!renderFrame(frame, &result)) {
        *error = QStringLiteral("the %1 backend failed to render a frame").arg(backendName());
        return {};
    }
    const QSize size = result.pixelSize;
    if (result.data.size() < size.width() * size.height() * 4) {
        *error = QStringLiteral("the %1 backend read back %2 bytes for a %3x%4 image")
                     .arg(backendName()).arg(result.data.size()).arg(size.width()).arg(size.height());
        return {};
    }
    QImage image(reinterpret_cast<const uchar*>(result.data.constData()), size.width(), size.height(),
                 QImage::Format_RGBA8888_Premultiplied);
    image = image.copy();   // own the pixels (result.data goes away)
    if (rhi_->isYUpInFramebuffer())
        image = image.mirrored();
    return image.convertToFormat(QImage::Format_RGB32);
}

} // namespace kg::ui
