// kinegraph-bench-editor: what the canvas costs on a big graph (offscreen platform).
//
// A generated 500-node graph (50 chains of 10 nodes mixing math, vector and
// transform types, each node wired to the previous one of its chain and every third
// to a node of the chain beside it, on a 240 x 130 grid) is shown in a 1600 x 1000
// GraphView. Printed, as medians over kTrials:
//   editor_scene_build_ms_500   GraphScene built from the loaded document (items,
//                               wires, placement);
//   editor_repaint_ms_500       one full repaint of the view with every node on
//                               screen (frame all), node pixels cached as in use;
//   editor_repaint_cold_ms_500  the same right after a zoom change, when every
//                               node's cached pixels are redrawn;
//   editor_drag_frame_ms_500    one mouse-drag step of 10 selected nodes: the
//                               items move, their wires follow, the view repaints.
// One "name: value unit" line per number; '#' lines are notes.
#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/node_item.h"

#include <QApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

#ifndef KG_BENCH_BUILD_TYPE
#define KG_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using namespace kg;
constexpr int kChains = 50;
constexpr int kLength = 10;
constexpr int kTrials = 21;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Types cycled along a chain: each drives the next through a port of the same type.
struct Step {
    const char* type;
    const char* in;
    const char* out;
};
constexpr Step kSteps[] = {{"math.muladd", "a", "out"}, {"math.scalar", "a", "out"}, {"math.unary", "x", "out"}};

void buildGraph(GraphDocument& doc)
{
    std::vector<std::vector<NodeId>> chains(kChains);
    for (int c = 0; c < kChains; ++c)
        for (int i = 0; i < kLength; ++i) {
            const Step& s = kSteps[(c + i) % 3];
            const NodeId id = doc.addNode(QString::fromLatin1(s.type));
            doc.moveNodes({{id, QPointF(i * 240.0, c * 130.0)}});
            if (i > 0) {
                const Step& prev = kSteps[(c + i - 1) % 3];
                doc.connectPorts({chains[size_t(c)].back(), prev.out, id, s.in});
            }
            if (c > 0 && i % 3 == 1 && i > 0) {
                const NodeId other = chains[size_t(c - 1)][size_t(i - 1)];
                const Step& o = kSteps[(c - 1 + i - 1) % 3];
                const QString in = QString::fromLatin1(s.type) == "math.unary" ? QString() : QStringLiteral("b");
                if (!in.isEmpty())
                    doc.connectPorts({other, o.out, id, in});
            }
            chains[size_t(c)].push_back(id);
        }
}

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen") : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    GraphDocument doc(registry);
    buildGraph(doc);
    std::printf("# kinegraph-bench-editor (%s build, platform %s): %d nodes, %d links, %d trials\n", KG_BENCH_BUILD_TYPE,
                qPrintable(QGuiApplication::platformName()), int(doc.nodeIds().size()), int(doc.links().size()), kTrials);

    std::vector<double> build;
    for (int t = 0; t < kTrials; ++t) {
        QElapsedTimer timer;
        timer.start();
        ui::GraphScene scene(doc);
        build.push_back(timer.nsecsElapsed() / 1e6);
    }

    ui::GraphScene scene(doc);
    ui::GraphView view(&scene);
    view.resize(1600, 1000);
    view.show();
    view.frameAll();
    QApplication::processEvents();
    std::vector<double> warm, cold, drag;
    for (int t = 0; t < kTrials; ++t) {
        view.viewport()->repaint();   // fill the caches
        QElapsedTimer timer;
        timer.start();
        view.viewport()->repaint();
        warm.push_back(timer.nsecsElapsed() / 1e6);
        view.zoomBy(t % 2 ? 1.02 : 1.0 / 1.02, view.viewport()->rect().center());
        timer.start();
        view.viewport()->repaint();
        cold.push_back(timer.nsecsElapsed() / 1e6);
    }
    // Drag: move 10 selected nodes one step and repaint, as a mouse move does.
    QList<NodeId> selected = doc.nodeIds().mid(200, 10);
    scene.selectNodes(selected);
    for (int t = 0; t < kTrials; ++t) {
        QElapsedTimer timer;
        timer.start();
        for (NodeId id : selected)
            scene.nodeItem(id)->moveBy(3.0, 1.0);
        view.viewport()->repaint();
        drag.push_back(timer.nsecsElapsed() / 1e6);
    }
    std::printf("editor_scene_build_ms_500: %.2f ms\n", median(build));
    std::printf("editor_repaint_ms_500: %.2f ms\n", median(warm));
    std::printf("editor_repaint_cold_ms_500: %.2f ms\n", median(cold));
    std::printf("editor_drag_frame_ms_500: %.2f ms\n", median(drag));
    std::printf("# target: a repaint under 16 ms (one 60 Hz display frame)\n");
    return 0;
}
