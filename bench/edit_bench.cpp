// kinegraph-bench-edit: what an edit costs, from the edit to the new plan running.
//
// A 1000-node chain of math.muladd (n0.out -> n1.a -> ...) runs under a
// GraphRuntime. Each trial makes one edit through the document's undoable API and
// times, on the control thread:
//   edit -> GraphRuntime::sync() (snapshot, compare, compile with instance reuse,
//   submit) -> one offline frame (the scheduler picks the plan up at the frame
//   boundary and runs it)
// minus a plain frame without a plan change, measured in the same trial. Edits:
//   param: setParam(n500.b), alternating two values: configures one node;
//   link:  connect n10.out -> n500.c, then disconnect it: configures none.
// The same edits are timed through the worker thread (requestCompile, then the
// event loop until the plan is submitted) as *_async: that path also pays two
// thread hand-offs. Medians over kTrials; one "name: value unit" line per number,
// '#' lines are notes. The compile of the same graph by a fresh compiler (every node
// configured) is printed alongside as the baseline the reuse is measured against.
#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#ifndef KG_BENCH_BUILD_TYPE
#define KG_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using namespace kg;
using Clock = std::chrono::steady_clock;
constexpr int kNodes = 1000;
constexpr int kTrials = 41;
constexpr double kRate = 120.0;

volatile bool gSame = false;   // keeps the comparison from being optimised away

double usSince(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

[[noreturn]] void die(const char* what, const QString& why)
{
    std::fprintf(stderr, "%s: %s\n", what, qPrintable(why));
    std::exit(1);
}

void buildChain(GraphDocument& doc)
{
    NodeId previous = kInvalidNode;
    for (int i = 0; i < kNodes; ++i) {
        QString why;
        const NodeId id = doc.addNode("math.muladd", QStringLiteral("n%1").arg(i), &why);
        if (id == kInvalidNode)
            die("addNode", why);
        if (previous != kInvalidNode) {
            const LinkCheck c = doc.connectPorts({previous, "out", id, "a"});
            if (!c.ok())
                die("connect", c.message);
        }
        previous = id;
    }
}

struct Timing {
    std::vector<double> editToPlan, configured;
};

// One synchronous trial: edit, sync, the swap frame, minus a plain frame.
void syncTrial(GraphRuntime& rt, const std::function<void()>& edit, Timing& out)
{
    rt.scheduler().runOffline(1, kRate);
    auto t0 = Clock::now();
    rt.scheduler().runOffline(1, kRate);
    const double plain = usSince(t0);
    const std::uint64_t swaps = rt.scheduler().planSwaps();
    t0 = Clock::now();
    edit();
    if (!rt.sync())
        die("compile", rt.lastErrors().first().message);
    rt.scheduler().runOffline(1, kRate);
    const double total = usSince(t0);
    if (rt.scheduler().planSwaps() != swaps + 1)
        die("bench", "the edit did not swap the plan");
    out.editToPlan.push_back(total - plain);
    out.configured.push_back(double(rt.lastConfigured()));
}

// The same through the worker thread and the event loop.
void asyncTrial(GraphRuntime& rt, const std::function<void()>& edit, Timing& out)
{
    const int compiles = rt.compiles();
    const auto t0 = Clock::now();
    edit();
    rt.requestCompile();
    QElapsedTimer guard;
    guard.start();
    while (rt.compiles() == compiles) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        if (guard.elapsed() > 5000)
            die("bench", "no plan from the worker in 5 s");
    }
    rt.scheduler().runOffline(1, kRate);
    out.editToPlan.push_back(usSince(t0));
    out.configured.push_back(double(rt.lastConfigured()));
}

void print(const char* name, double value, const char* unit) { std::printf("%s: %.1f %s\n", name, value, unit); }

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    GraphDocument doc(registry);
    buildChain(doc);
    std::printf("# build type %s; %d-node math.muladd chain; %d trials; medians\n", KG_BENCH_BUILD_TYPE, kNodes, kTrials);

    std::vector<double> fullUs;
    for (int t = 0; t < 11; ++t) {
        Compiler fresh;
        const auto t0 = Clock::now();
        CompileResult r = fresh.compile(doc, nullptr, PrepareContext{kRate});
        fullUs.push_back(usSince(t0));
        if (!r.ok())
            die("compile", r.errorText());
    }

    GraphRuntime rt(doc, kRate);
    if (!rt.sync())
        die("compile", rt.lastErrors().first().message);
    const NodeId target = doc.findNode("n500");
    const NodeId source = doc.findNode("n10");
    int flip = 0;
    auto paramEdit = [&] {
        if (!doc.setParam(target, "b", (flip++ % 2) ? 2.0 : 3.0))
            die("setParam", "refused");
    };
    bool linked = false;
    auto linkEdit = [&] {
        const Link l{source, "out", target, "c"};
        if (linked) {
            if (!doc.disconnectPorts(l))
                die("disconnect", "refused");
        } else if (const LinkCheck c = doc.connectPorts(l); !c.ok()) {
            die("connect", c.message);
        }
        linked = !linked;
    };

    Timing param, link, paramAsync, linkAsync;
    for (int t = 0; t < kTrials; ++t) {
        syncTrial(rt, paramEdit, param);
        syncTrial(rt, linkEdit, link);
        asyncTrial(rt, paramEdit, paramAsync);
        asyncTrial(rt, linkEdit, linkAsync);
    }
    // Where a parameter edit's time goes, each part alone on the same graph.
    std::vector<double> editUs, snapshotUs, compareUs, compileUs;
    {
        Compiler compiler;
        std::unique_ptr<Plan> held = compiler.compile(doc, nullptr, PrepareContext{kRate}).plan;
        for (int t = 0; t < kTrials; ++t) {
            auto t0 = Clock::now();
            paramEdit();
            editUs.push_back(usSince(t0));
            t0 = Clock::now();
            const GraphSnapshot a = GraphSnapshot::of(doc, nullptr, PrepareContext{kRate});
            snapshotUs.push_back(usSince(t0));
            const GraphSnapshot b = GraphSnapshot::of(doc, nullptr, PrepareContext{kRate});
            t0 = Clock::now();
            gSame = a.samePlanAs(b);
            compareUs.push_back(usSince(t0));
            t0 = Clock::now();
            CompileResult r = compiler.compile(a);
            compileUs.push_back(usSince(t0));
            held = std::move(r.plan);   // the previous one freed here, outside the timing
        }
    }
    print("edit_param_set_us_1000", median(editUs), "us");
    print("edit_snapshot_us_1000", median(snapshotUs), "us");
    print("edit_snapshot_compare_us_1000", median(compareUs), "us");
    print("edit_compile_reusing_us_1000", median(compileUs), "us");
    print("edit_to_plan_us_1000", median(param.editToPlan), "us");
    print("edit_to_plan_link_us_1000", median(link.editToPlan), "us");
    print("edit_to_plan_async_us_1000", median(paramAsync.editToPlan), "us");
    print("edit_to_plan_link_async_us_1000", median(linkAsync.editToPlan), "us");
    print("full_compile_us_1000", median(fullUs), "us");
    print("configured_nodes_param_edit", median(param.configured), "nodes");
    print("configured_nodes_link_edit", median(link.configured), "nodes");
    std::printf("# edit_to_plan_us_1000: a parameter edit (setParam, undoable) to the first frame of the new plan, "
                "compiled by GraphRuntime::sync on this thread, minus a plain frame; _link_: connect or disconnect one "
                "wire; _async_: compiled on the runtime's worker thread, waited for through the event loop "
                "(includes two thread hand-offs); full_compile_us_1000: the same graph by a fresh compiler; edit_*: the parts of a "
                "parameter edit alone (the undoable setParam, one snapshot, one comparison, one compile reusing 999 "
                "instances)\n");
    return 0;
}
