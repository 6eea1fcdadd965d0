// Draws a SkeletonScene with Qt's RHI: the floor grid, the opaque solids (instanced
// cylinders and spheres, lit), the translucent ghost, then the HUD image. The same
// renderer serves the live window (a swapchain) and offscreen images (a texture
// render target): the caller owns the QRhi, the frame and the render target.
//
// Resources are made in initialize() (for one render pass layout and sample count)
// and kept: render() only updates the instance, uniform and (when it changed) HUD
// buffers, so a frame allocates nothing on the CPU side beyond the RHI's own batch.
// The instance buffer holds SkeletonScene's capacity; instances past it are not drawn.
// Thread: the thread that owns the QRhi (the GUI thread).
#pragma once

#include "rhi_includes.h"

#include <QImage>
#include <QString>

#include <memory>

namespace kg::ui {

class OrbitCamera;
class SkeletonScene;

class SkeletonRenderer {
public:
    SkeletonRenderer();
    ~SkeletonRenderer();

    // False with *error (the shader or resource that failed) on failure.
    bool initialize(QRhi* rhi, QRhiRenderPassDescriptor* pass, int sampleCount, QString* error);
    void release();
    bool isInitialized() const { return rhi_ != nullptr; }

    // Records the pass into `cb` (a frame begun on the renderer's QRhi). `hud` may be
    // null or empty (no HUD); it is uploaded only when its cacheKey changes.
    // `afterPass` (may be null) is submitted with the end of the pass (a readback).
    void render(QRhiCommandBuffer* cb, QRhiRenderTarget* target, const SkeletonScene& scene, const OrbitCamera& camera,
                const QImage* hud, QRhiResourceUpdateBatch* afterPass = nullptr);

    static QColor background() { return QColor(44, 47, 53); }

    // The RHI resources of one initialize(); opaque (defined in the .cpp).
    struct Resources;

private:
    std::unique_ptr<Resources> r_;
    QRhi* rhi_ = nullptr;
};

} // namespace kg::ui
