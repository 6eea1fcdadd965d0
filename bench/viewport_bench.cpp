// kinegraph-bench-viewport: what one viewport frame costs the GUI thread's CPU.
//
// The sword example (examples/graphs/sword-fitted.kgraph: pose, ghost, three tracker
// triads, planted feet, IK flags, states) is run offline for 600 frames and each
// frame's ViewFrame kept; then each is drawn into a 960 x 720 offscreen target with
// the viewport's renderer, as the live window does per display frame. Printed, as
// medians over the 600 frames (thread CPU time, CLOCK_THREAD_CPUTIME_ID, so the GPU
// driver's own threads -- llvmpipe's rasterisers -- are not counted):
//   viewport_frame_cpu_us   scene build + HUD text and image + record + submit
//                           (endOffscreenFrame waits for the GPU; waiting is not CPU)
//   viewport_scene_build_us the scene (instances) from a ViewFrame alone
//   viewport_hud_us         the HUD lines and their image alone (the live window
//                           repaints it only when the text changes: every frame while
//                           playing, since it shows the frame number)
// Backend: OpenGL when a context can be made (run under xvfb-run on a headless
// machine), else Null (the recording cost without a driver), said in a '#' line.
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "runs/offline_run.h"
#include "runs/run_error.h"
#include "graph/graph_document.h"
#include "nodes/body/pose_channel.h"
#include "ui/viewport/offscreen_viewport.h"
#include "ui/viewport/viewport_hud.h"

#include <QGuiApplication>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

#ifndef KG_BENCH_BUILD_TYPE
#define KG_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using namespace kg;

double threadMicros()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e6 + double(t.tv_nsec) * 1e-3;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::vector<nodes::ViewFrame> swordFrames(int count)
{
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    GraphDocument doc(registry);
    if (const GraphLoadResult load = loadGraph(QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph"), doc); !load.ok)
        throw runs::RunError{load.errorText()};
    auto channel = nodes::poseChannel(QStringLiteral("main"));
    std::vector<nodes::ViewFrame> frames;
    frames.reserve(size_t(count));
    runs::OfflineRunOptions options;
    options.frames = count;
    options.rate = 60.0;
    options.drainEvery = 1;
    nodes::ViewFrame v;
    options.drain = [&] {
        if (channel->readLatest(&v))
            frames.push_back(v);
    };
    runs::runPlanOffline(runs::compileForRun(doc, nullptr, 60.0, QStringLiteral("sword-fitted"), runs::Mismatches::Refuse), options);
    return frames;
}

} // namespace

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    std::printf("# kinegraph-bench-viewport (%s build)\n", KG_BENCH_BUILD_TYPE);
    std::vector<nodes::ViewFrame> frames;
    try {
        frames = swordFrames(600);
    } catch (const runs::RunError& e) {
        std::fprintf(stderr, "kinegraph-bench-viewport: %s\n", qPrintable(e.message));
        return 1;
    }

    struct Run {
        const char* suffix;
        ui::OffscreenViewport::Backend backend;
        int samples;
    };
    bool anyGl = false;
    for (const Run& run : {Run{"", ui::OffscreenViewport::Backend::OpenGL, 4}, Run{"_1x", ui::OffscreenViewport::Backend::OpenGL, 1},
                           Run{"_null", ui::OffscreenViewport::Backend::Null, 1}}) {
        ui::OffscreenViewport vp;
        QString why;
        if (!vp.initialize(run.backend, QSize(960, 720), run.samples, &why)) {
            std::printf("# %s\n", qPrintable(why));
            continue;
        }
        anyGl |= run.backend == ui::OffscreenViewport::Backend::OpenGL;
        vp.scene().build(frames.front(), vp.options());
        QVector3D centre;
        float radius = 0;
        vp.scene().bounds(&centre, &radius);
        vp.camera().frame(centre, radius);
        for (int warm = 0; warm < 20; ++warm)
            vp.renderWithoutReadback(frames[size_t(warm) % frames.size()]);
        std::vector<double> frame;
        for (const nodes::ViewFrame& f : frames) {
            const double t0 = threadMicros();
            if (!vp.renderWithoutReadback(f)) {
                std::fprintf(stderr, "kinegraph-bench-viewport: a frame failed\n");
                return 1;
            }
            frame.push_back(threadMicros() - t0);
        }
        std::printf("# %s, %dx MSAA, 960x720, %zu frames of the sword take, %d instances in the first\n",
                    qPrintable(vp.backendName()), run.samples, frames.size(), vp.scene().instanceCount());
        std::printf("viewport_frame_cpu_us%s: %.0f us\n", run.suffix, median(frame));
    }
    if (!anyGl)
        std::printf("# no OpenGL here: only the Null backend was measured\n");
    ui::SkeletonScene scene;
    std::vector<double> build, hud;
    for (const nodes::ViewFrame& f : frames) {
        double t0 = threadMicros();
        scene.build(f, {});
        build.push_back(threadMicros() - t0);
        t0 = threadMicros();
        const QImage image = ui::paintHud(ui::hudLines(f, scene, QStringLiteral("main")));
        hud.push_back(threadMicros() - t0);
    }
    std::printf("viewport_scene_build_us: %.1f us\n", median(build));
    std::printf("viewport_hud_us: %.0f us\n", median(hud));
    return 0;
}
