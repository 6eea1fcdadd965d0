// kinegraph-bench-pipeline: the golf pipeline graph per frame, and a 1-hour 120 Hz
// take processed end to end offline (the bundled synthetic swing looped: the take
// player replays it), through the real path (Scheduler::runOffline).
// Also the sword pipeline per frame with its swivel estimators side by side, in the
// same process: the recommended graph (body.learned_swivel) against the paper's
// (body.regression_swivel, Table 3) and the fitted set's.
// Prints `name: value unit` lines; medians over trials. Configure Release.
#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "graph/scheduler.h"
#include "nodes/builtin_library.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <vector>

using namespace kg;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    GraphDocument doc(registry);
    const QString path = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/golf.kgraph");
    const GraphLoadResult r = loadGraph(path, doc);
    if (!r.ok) {
        std::fprintf(stderr, "%s\n", qPrintable(r.errorText()));
        return 1;
    }
    QString why;
    if (!doc.setParam(doc.findNode("take"), "loop", true, &why)) {
        std::fprintf(stderr, "%s\n", qPrintable(why));
        return 1;
    }
    constexpr double kRate = 120.0;
    Compiler compiler;
    // The sword graphs, interleaved trials so drift hits each alike.
    const char* swords[] = {"sword.kgraph", "sword-paper.kgraph", "sword-fitted.kgraph"};
    std::vector<std::unique_ptr<GraphDocument>> docs;
    for (const char* name : swords) {
        docs.push_back(std::make_unique<GraphDocument>(registry));
        const QString p = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/") + QLatin1String(name);
        const GraphLoadResult lr = loadGraph(p, *docs.back());
        if (!lr.ok || !docs.back()->setParam(docs.back()->findNode("take"), "loop", true, &why)) {
            std::fprintf(stderr, "%s: %s\n", name, qPrintable(lr.ok ? why : lr.errorText()));
            return 1;
        }
    }
    auto runDoc = [&](GraphDocument& d, std::int64_t frames) {
        CompileResult c = compiler.compile(d, nullptr, PrepareContext{kRate});
        if (!c.ok()) {
            std::fprintf(stderr, "%s\n", qPrintable(c.errorText()));
            std::exit(1);
        }
        Scheduler s;
        s.submit(std::move(c.plan));
        const auto t0 = std::chrono::steady_clock::now();
        s.runOffline(frames, kRate);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    runDoc(doc, 2000);   // warm-up
    std::vector<double> perFrame;
    for (int trial = 0; trial < 9; ++trial)
        perFrame.push_back(runDoc(doc, 24000) / 24000.0 * 1e9);
    std::vector<double> hour;
    for (int trial = 0; trial < 3; ++trial)
        hour.push_back(runDoc(doc, std::int64_t(3600 * kRate)));
    std::vector<std::vector<double>> swordNs(3);
    for (int trial = 0; trial < 9; ++trial)
        for (size_t g = 0; g < 3; ++g)
            swordNs[g].push_back(runDoc(*docs[g], 12000) / 12000.0 * 1e9);

    std::printf("build_type: %s\n", KG_BENCH_BUILD_TYPE);
    for (size_t g = 0; g < 3; ++g)
        std::printf("%s_ns_per_frame: %.0f ns\n", swords[g], median(swordNs[g]));
    std::printf("learned_over_paper_ratio: %.3f\n", median(swordNs[0]) / median(swordNs[1]));
    std::printf("golf_graph_nodes: %d\n", int(doc.nodeIds().size()));
    std::printf("golf_graph_ns_per_frame: %.0f ns\n", median(perFrame));
    std::printf("take_1h_offline_s: %.3f s\n", median(hour));
    return 0;
}
