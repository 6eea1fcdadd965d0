// Renders ViewFrames into images with the viewport's renderer, without a window:
// for `kinegraph-cli render`, documentation images, tests and benches. The OpenGL
// backend needs a GL context (an X display: run under xvfb-run where there is none);
// the Null backend always initialises but its images are placeholders (tests of the
// code path only, never of pixels).
// Thread: the thread that made it (the GUI thread of a QGuiApplication).
#pragma once

#include "orbit_camera.h"
#include "skeleton_renderer.h"
#include "skeleton_scene.h"

#include <QImage>
#include <QSize>
#include <QString>

#include <memory>

class QOffscreenSurface;

namespace kg::ui {

class OffscreenViewport {
public:
    enum class Backend { OpenGL, Null };

    OffscreenViewport();
    ~OffscreenViewport();

    // Makes the QRhi and a render target of `size` pixels (sampleCount 1 or 4).
    // False with *error saying what is missing ("OpenGL is not available ...").
    bool initialize(Backend backend, QSize size, int sampleCount, QString* error);
    bool isInitialized() const { return rhi_ != nullptr; }
    QRhi* rhi() const { return rhi_.get(); }
    QString backendName() const;

    OrbitCamera& camera() { return camera_; }
    SkeletonScene& scene() { return scene_; }
    SceneOptions& options() { return options_; }
    void setHudChannel(const QString& channel) { hudChannel_ = channel; }
    void setHudEnabled(bool on) { hudEnabled_ = on; }

    // Builds the scene from `frame` and renders it; returns the image (top row first),
    // or a null image with *error when the frame failed.
    QImage render(const nodes::ViewFrame& frame, QString* error);
    // Records and submits one frame without reading it back (for the CPU-time bench).
    bool renderWithoutReadback(const nodes::ViewFrame& frame);

private:
    bool renderFrame(const nodes::ViewFrame& frame, QRhiReadbackResult* readback);

    std::unique_ptr<QOffscreenSurface> surface_;
    std::unique_ptr<QRhi> rhi_;
    std::unique_ptr<QRhiTexture> texture_;
    std::unique_ptr<QRhiRenderBuffer> colorMsaa_;
    std::unique_ptr<QRhiRenderBuffer> depth_;
    std::unique_ptr<QRhiTextureRenderTarget> target_;
    std::unique_ptr<QRhiRenderPassDescriptor> pass_;
    SkeletonRenderer renderer_;
    SkeletonScene scene_;
    OrbitCamera camera_;
    SceneOptions options_;
    QString hudChannel_ = QStringLiteral("main");
    bool hudEnabled_ = true;
    QImage hud_;
};

} // namespace kg::ui
