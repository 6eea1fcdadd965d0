// The live 3D viewport: a QWindow drawing a pose channel with Qt's RHI (OpenGL) at
// display rate, independent of the graph's rate (requestUpdate() paces it; the
// swapchain's present waits for vsync where the platform has it). Embed it with
// QWidget::createWindowContainer (ViewportPanel does).
//
// Each display frame: poll the channel (ChannelReader, shared with other viewports
// of the channel), rebuild the scene when a new frame came, follow the performer if
// asked, repaint the HUD image when its text changed (at most 10 times a second),
// record and present.
// Mouse: left drag orbits, middle drag (or Shift + left) pans, wheel zooms, double
// click frames the performer; hovering a joint reports its error against the ghost.
// Keys: F frame, 1 front, 3 side, 7 top (Blender's numpad views), L follow.
//
// Failure: when no GL context can be made, initFailed() is emitted once with the
// reason and the window draws nothing (the panel shows the message); RHI resources
// are released when the native surface goes away.
// Thread: GUI thread.
#pragma once

#include "orbit_camera.h"
#include "skeleton_renderer.h"
#include "skeleton_scene.h"

#include <QElapsedTimer>
#include <QImage>
#include <QStringList>
#include <QWindow>

#include <memory>

class QOffscreenSurface;

namespace kg::ui {

class ChannelReader;

class ViewportWindow : public QWindow {
    Q_OBJECT
public:
    explicit ViewportWindow(QWindow* parent = nullptr);
    ~ViewportWindow() override;

    void setChannel(const QString& name);
    QString channel() const;
    // Another graph was opened: the channel's last frame is forgotten (the view is
    // empty until the new graph's first frame, which is framed as a first one is).
    void forgetFrame();
    void setPreset(OrbitCamera::Preset preset);
    void frameAll();
    void setFollow(bool on);
    bool follow() const { return follow_; }
    void setGhostVisible(bool on);
    void setTrackersVisible(bool on);
    const OrbitCamera& camera() const { return camera_; }
    const SkeletonScene& scene() const { return scene_; }

    bool isReady() const { return rhi_ != nullptr; }
    QString initError() const { return initError_; }
    QString backendName() const;
    std::uint64_t framesDrawn() const { return framesDrawn_; }
    // The last presented frame, read back from the swapchain (empty before the first).
    QImage grabFrame();

signals:
    void initFailed(const QString& reason);
    // Text for a tooltip at a global position; empty text: hide it.
    void hoverText(const QString& text, const QPoint& globalPos);
    void frameDrawn();

protected:
    void exposeEvent(QExposeEvent* e) override;
    bool event(QEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    bool initRhi();
    void releaseRhi();
    void resizeSwapChain();
    void renderFrame(QRhiResourceUpdateBatch* afterPass = nullptr);
    void updateHover(const QPointF& pos, const QPoint& global);

    std::unique_ptr<QOffscreenSurface> fallback_;
    std::unique_ptr<QRhi> rhi_;
    std::unique_ptr<QRhiSwapChain> swapChain_;
    std::unique_ptr<QRhiRenderBuffer> depth_;
    std::unique_ptr<QRhiRenderPassDescriptor> pass_;
    SkeletonRenderer renderer_;
    SkeletonScene scene_;
    SceneOptions options_;
    OrbitCamera camera_;
    std::shared_ptr<ChannelReader> reader_;
    std::uint64_t sceneSequence_ = ~std::uint64_t(0);
    static constexpr int kHudIntervalMs = 100;
    QStringList hudLines_;          // shown
    QStringList pendingHud_;        // of the latest frame
    QElapsedTimer hudClock_;
    QImage hud_;
    QString initError_;
    bool initTried_ = false;
    bool hasSwapChain_ = false;
    bool dirty_ = true;             // camera or options changed: draw even without a new frame
    bool follow_ = false;
    // The camera frames the first pose; when no tracker of it was valid (a live source
    // still connecting: a pose at rest somewhere), it frames again on the first frame
    // with a valid tracker, unless the user moved the camera meanwhile.
    enum class AutoFrame { First, UntilTracked, Off } autoFrame_ = AutoFrame::First;
    void userMovesCamera();
    QVector3D followAnchor_;
    bool followAnchored_ = false;
    Qt::MouseButton dragButton_ = Qt::NoButton;
    bool panDrag_ = false;
    QPointF lastMouse_;
    std::uint64_t framesDrawn_ = 0;
};

} // namespace kg::ui
