// kinegraph-bench-scopes: what the probe scopes cost (offscreen platform).
//
// Printed, as medians (one "name: value unit" line per number; '#' lines are notes):
//   scope_repaint_ms_8x2400         one full redraw of a ScopeWidget (1200 x 400)
//                                   with 8 Scalar traces of 2400 samples (10 s at
//                                   240 Hz) into a QImage: QCustomPlot's replot of
//                                   its layers and the widget's paint;
//   scope_append_repaint_ms_8x2400  what one status tick of the editor costs the GUI
//                                   thread: 24 new samples per trace (100 ms at
//                                   240 Hz) drained from the rings into the
//                                   histories, copied into the plot, the window
//                                   moved, the redraw;
//   probe_overhead_8                the sword-fitted pipeline (looped take, 240 Hz)
//                                   run as fast as the scheduler goes (runOffline,
//                                   24000 frames) with the sword scope's 8 probes (4
//                                   UA scalars, 2 yaw states, 2 yaw angles) against
//                                   none: the taps on the frame path, and every 24
//                                   frames on the same thread the rings drained into
//                                   the histories and the scope models pointed at
//                                   them, as the GUI does at each status tick;
//   probe_taps_overhead_8           the taps alone (rings emptied, nothing kept):
//                                   the graph thread's share in the editor;
//   probe_overhead_8_with_plot_copy also the new samples copied into the scopes'
//                                   plots (in the editor the GUI thread's work, with
//                                   the redraw of the second line);
//   probe_overhead_8_with_transforms_plot_copy  the same with the two yaw angles
//                                   replaced by the two segment transforms (6
//                                   traces each, Rx..Rz decomposed per sample).
//                                   Each: median over paired trials of (time with /
//                                   time without - 1); the rings are once round
//                                   before timing and the plots' storage grown in a
//                                   warm-up (a session pays both once).
// The comparison with Qt Charts that chose QCustomPlot is in docs/architecture.md
// ("Scopes") and in the history of this file.
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/scopes/scope_widget.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#ifndef KG_BENCH_BUILD_TYPE
#define KG_BENCH_BUILD_TYPE "unknown"
#endif

using namespace kg;

namespace {

constexpr int kTraces = 8;
constexpr int kPoints = 2400;   // 10 s at 240 Hz
constexpr double kRate = 240.0;
constexpr int kTick = 24;       // frames per status tick (100 ms at 240 Hz)
constexpr int kTrials = 41;
constexpr int kWidth = 1200, kHeight = 400;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double timeMs(const std::function<void()>& f)
{
    QElapsedTimer t;
    t.start();
    f();
    return double(t.nsecsElapsed()) / 1e6;
}

double sample(int trace, long frame) { return std::sin(double(frame) / kRate * (1.0 + trace) * 2.0) + 0.3 * trace; }

// ---- drawing ------------------------------------------------------------------------------

struct Feed {
    std::vector<std::unique_ptr<ProbeRing>> rings;
    std::vector<std::unique_ptr<ProbeHistory>> histories;
    long next = 0;

    void push(int frames)
    {
        for (long f = next; f < next + frames; ++f)
            for (int t = 0; t < kTraces; ++t) {
                const double v = sample(t, f);
                rings[size_t(t)]->push(f, double(f) / kRate, &v);
            }
        next += frames;
        for (int t = 0; t < kTraces; ++t)
            histories[size_t(t)]->drainFrom(*rings[size_t(t)]);
    }
};

void benchDrawing()
{
    Feed feed;
    ui::ScopeWidget scope;
    for (int t = 0; t < kTraces; ++t) {
        feed.rings.push_back(std::make_unique<ProbeRing>(typeId<Scalar>(), 4096));
        feed.histories.push_back(std::make_unique<ProbeHistory>(typeId<Scalar>(), 1 << 16));
        scope.model().addProbe({NodeId(t + 1), "out"}, QStringLiteral("trace%1.out").arg(t), typeId<Scalar>());
    }
    scope.probesChanged();
    for (int t = 0; t < kTraces; ++t)
        scope.model().setSource({NodeId(t + 1), "out"}, feed.histories[size_t(t)].get());
    scope.resize(kWidth, kHeight);
    scope.show();
    QApplication::processEvents();
    for (int k = 0; k < kPoints / kTick; ++k)
        feed.push(kTick);
    scope.refresh();
    QImage image(scope.size(), QImage::Format_ARGB32_Premultiplied);
    auto paint = [&] {
        QPainter p(&image);
        scope.render(&p);
    };
    paint();
    std::vector<double> repaint, append;
    for (int i = 0; i < kTrials; ++i)
        repaint.push_back(timeMs([&] {
            scope.plot()->replot();
            paint();
        }));
    for (int i = 0; i < kTrials; ++i)
        append.push_back(timeMs([&] {
            feed.push(kTick);
            scope.refresh();
            paint();
        }));
    std::printf("scope_traces_plotted: %d x %d samples\n", kTraces, scope.plottedSamples(0));
    std::printf("scope_repaint_ms_8x2400: %.2f ms\n", median(repaint));
    std::printf("scope_append_repaint_ms_8x2400: %.2f ms\n", median(append));
}

// ---- probe overhead -------------------------------------------------------------------------

// The sword scope: the four UA traces with the two yaw states and their yaw angles.
const QStringList kScopeProbes{"swivel.left_arm",   "swivel.right_arm",  "swivel.left_leg", "swivel.right_leg",
                               "upper_state.state", "lower_state.state", "upper_state.yaw", "lower_state.yaw"};
// The same with the two segment transforms (Tx..Rz, 6 traces each) for the yaw angles.
const QStringList kTransformProbes{"swivel.left_arm",   "swivel.right_arm",  "swivel.left_leg", "swivel.right_leg",
                                   "upper_state.state", "lower_state.state", "shoulder.segment", "waist.segment"};

bool load(GraphDocument& doc, const QStringList& probes)
{
    const GraphLoadResult r = loadGraph(QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph"), doc);
    QString why;
    if (!r.ok || !doc.setParam(doc.findNode("take"), "loop", true, &why)) {
        std::fprintf(stderr, "%s%s\n", qPrintable(r.errorText()), qPrintable(why));
        return false;
    }
    for (const QString& p : probes) {
        const QStringList parts = p.split('.');
        if (!doc.addProbe(doc.findNode(parts[0]), parts[1], &why)) {
            std::fprintf(stderr, "%s\n", qPrintable(why));
            return false;
        }
    }
    return true;
}

enum class Drain { None, TapsOnly, Histories, Plots };

struct Setup {
    GraphDocument doc;
    Drain drain;
    std::vector<std::unique_ptr<ui::ScopeWidget>> scopes;   // Histories, Plots

    Setup(const NodeRegistry& registry, Drain d) : doc(registry), drain(d) {}
    // Two scopes as a user would set them up: scalars and states, and transforms.
    void makeScopes()
    {
        scopes.push_back(std::make_unique<ui::ScopeWidget>());
        scopes.push_back(std::make_unique<ui::ScopeWidget>());
        for (const ProbeRef& p : doc.probes()) {
            const NodeTypeInfo* t = doc.typeOf(p.node);
            const TypeId type = t->outputs[size_t(t->outputIndex(p.port))].type;
            scopes[type == typeId<Transform>() ? 1 : 0]->model().addProbe(p, doc.describePort(p.node, p.port), type);
        }
        for (auto& s : scopes)
            s->probesChanged();
    }
};

// Seconds for `frames` frames of a fresh runtime (fresh histories) of the setup's
// graph. Every kTick frames, on this thread: TapsOnly empties the rings; Histories
// drains them into the histories and points the scope models at them (what the
// models read: their extent); Plots also copies the new samples into the scopes'
// plots, as the GUI does at each status tick before it redraws.
double runPipeline(Setup& s, std::int64_t frames)
{
    GraphRuntime runtime(s.doc, kRate);
    if (!runtime.sync())
        std::exit(1);
    std::vector<std::shared_ptr<ProbeRing>> rings;
    for (const ProbeRef& p : s.doc.probes())
        rings.push_back(runtime.ring(p.node, p.port));
    auto emptyRings = [&](std::int64_t f) {
        if ((f + 1) % kTick == 0)
            for (auto& r : rings)
                r->drain([](std::int64_t, double, const void*) {});
    };
    // Untimed: once round the rings (their pages touched, as in an editor session
    // after the first seconds), the samples thrown away so the histories start empty.
    runtime.scheduler().runOffline(4096 + kTick, kRate, emptyRings);
    for (auto& scope : s.scopes)
        scope->resetData();   // the plots keep their storage
    std::function<void(std::int64_t)> tick;
    if (s.drain == Drain::TapsOnly)
        tick = emptyRings;
    else if (s.drain != Drain::None)
        tick = [&](std::int64_t f) {
            if ((f + 1) % kTick != 0)
                return;
            runtime.drainProbes();
            for (auto& scope : s.scopes) {
                for (const ui::ScopeProbe& p : scope->model().probes())
                    scope->model().setSource(p.ref, runtime.history(p.ref.node, p.ref.port));
                if (s.drain == Drain::Plots)
                    scope->takeNewSamples();
                else
                    (void)scope->model().extent();
            }
        };
    QElapsedTimer t;
    t.start();
    runtime.scheduler().runOffline(frames, kRate, tick);
    return double(t.nsecsElapsed()) / 1e9;
}

bool benchProbeOverhead()
{
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    Setup bare(registry, Drain::None), taps(registry, Drain::TapsOnly), histories(registry, Drain::Histories),
        plots(registry, Drain::Plots), transforms(registry, Drain::Plots);
    if (!load(bare.doc, {}) || !load(taps.doc, kScopeProbes) || !load(histories.doc, kScopeProbes)
        || !load(plots.doc, kScopeProbes) || !load(transforms.doc, kTransformProbes))
        return false;
    histories.makeScopes();
    plots.makeScopes();
    transforms.makeScopes();
    constexpr std::int64_t kFrames = 24000;   // 100 s of signal
    constexpr int kSetups = 5;
    Setup* setups[kSetups] = {&bare, &taps, &histories, &plots, &transforms};
    for (Setup* s : setups)
        runPipeline(*s, kFrames);   // warm-up: code, and the plots' storage grown once
    std::vector<double> fps[kSetups], overhead[kSetups];
    for (int trial = 0; trial < 9; ++trial) {
        double seconds[kSetups];
        for (int i = 0; i < kSetups; ++i)
            seconds[i] = runPipeline(*setups[i], kFrames);
        for (int i = 0; i < kSetups; ++i) {
            fps[i].push_back(double(kFrames) / seconds[i]);
            overhead[i].push_back((seconds[i] / seconds[0] - 1.0) * 100.0);
        }
    }
    std::printf("sword_fitted_fps_no_probes: %.0f frames/s\n", median(fps[0]));
    std::printf("sword_fitted_fps_8_probes: %.0f frames/s\n", median(fps[2]));
    std::printf("probe_taps_overhead_8: %.1f %%\n", median(overhead[1]));
    std::printf("probe_overhead_8: %.1f %%\n", median(overhead[2]));
    std::printf("probe_overhead_8_with_plot_copy: %.1f %%\n", median(overhead[3]));
    std::printf("probe_overhead_8_with_transforms_plot_copy: %.1f %%\n", median(overhead[4]));
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    std::printf("build_type: %s\n", KG_BENCH_BUILD_TYPE);
    benchDrawing();
    return benchProbeOverhead() ? 0 : 1;
}
