// kinegraph-bench-engine: what the engine costs on top of the node code it runs.
//
// Two bench-only node types call kernels from bench_kernels.cpp:
//   bench.muladd   in a, b, c; out out = kgBenchMulAdd(a, b, c)
//   bench.work30   in x; out y = kgBenchWork30(x)   (~30 ns, a two-bone IK solve)
// Chains of N nodes (out -> a, y -> x) are built as GraphDocuments, compiled with
// kg::Compiler and run
//   - through kg::Scheduler::runOffline (the real frame path, default profiling
//     interval): the headline numbers;
//   - through the same scheduler with profiling off, through Plan::run alone and
//     through Plan::runProfiled (every frame sampled): the breakdown;
// against the direct baseline, the same kernels called in one loop
// (kgBenchDirectChain*), in the same process. Every trial runs each variant once,
// in an order that rotates from trial to trial, for the same number of frames
// (~kTrialMs of the slowest variant); the numbers are medians over kTrials trials of
// the per-trial values (overheads are per-trial differences, so slow drift of the
// machine cancels).
//
// Output: one "name: value unit" line per number; lines starting with '#' are
// notes. The bench code is compiled with -O2 whatever the build type; the engine
// (kg_graph) is compiled with the build type's flags, printed in the first note.
#include "bench_kernels.h"

#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "graph/plan.h"
#include "graph/scheduler.h"
#include "tests/support/type_builders.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#ifndef KG_BENCH_BUILD_TYPE
#define KG_BENCH_BUILD_TYPE "unknown"
#endif

namespace kg::bench {
namespace {

constexpr int kTrials = 15;
constexpr double kTrialMs = 20.0;   // per variant per trial
constexpr int kRounds = 10;         // interleaved chunks per trial
constexpr double kRate = 60.0;

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

// Keeps a value alive without letting the compiler see through it.
volatile double gSink = 0.0;

// ---- bench node types -----------------------------------------------------------

class MulAddNode final : public Node {
public:
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Scalar>(0) = kgBenchMulAdd(io.input<Scalar>(0), io.input<Scalar>(1), io.input<Scalar>(2));
    }
};

class Work30Node final : public Node {
public:
    void process(const FrameContext&, const PortIO& io) override { io.output<Scalar>(0) = kgBenchWork30(io.input<Scalar>(0)); }
};

void registerBenchNodes(NodeRegistry& registry)
{
    using namespace kg::test;
    NodeTypeInfo ma;
    ma.typeName = "bench.muladd";
    ma.category = "Bench";
    ma.description = "out = a * b + c, through kgBenchMulAdd.";
    ma.inputs = {port("a", typeId<Scalar>()), port("b", typeId<Scalar>()), port("c", typeId<Scalar>())};
    ma.outputs = {port("out", typeId<Scalar>())};
    ma.params = {unboundedScalarParam("a", kChainInput, {}, "a while unconnected."),
                 unboundedScalarParam("b", kMulAddB, {}, "b while unconnected."),
                 unboundedScalarParam("c", kMulAddC, {}, "c while unconnected.")};
    ma.create = factory<MulAddNode>();

    NodeTypeInfo w;
    w.typeName = "bench.work30";
    w.category = "Bench";
    w.description = "y = kgBenchWork30(x), about 30 ns.";
    w.inputs = {port("x", typeId<Scalar>())};
    w.outputs = {port("y", typeId<Scalar>())};
    w.params = {unboundedScalarParam("x", kChainInput, {}, "x while unconnected.")};
    w.create = factory<Work30Node>();

    for (NodeTypeInfo* t : {&ma, &w}) {
        QString why;
        if (!registry.add(*t, &why)) {
            std::fprintf(stderr, "cannot register %s: %s\n", qPrintable(t->typeName), qPrintable(why));
            std::exit(1);
        }
    }
}

// A chain n0 -> n1 -> ... of `n` nodes of `type`, linked `outPort` -> `inPort`.
void buildChain(GraphDocument& doc, const QString& type, int n, const QString& outPort, const QString& inPort)
{
    NodeId previous = kInvalidNode;
    for (int i = 0; i < n; ++i) {
        QString why;
        const NodeId id = doc.addNode(type, QStringLiteral("n%1").arg(i), &why);
        if (id == kInvalidNode) {
            std::fprintf(stderr, "addNode failed: %s\n", qPrintable(why));
            std::exit(1);
        }
        if (previous != kInvalidNode) {
            const LinkCheck c = doc.connectPorts({previous, outPort, id, inPort});
            if (!c.ok()) {
                std::fprintf(stderr, "connect failed: %s\n", qPrintable(c.message));
                std::exit(1);
            }
        }
        previous = id;
    }
}

std::unique_ptr<Plan> compileOrDie(Compiler& compiler, const GraphDocument& doc)
{
    CompileResult r = compiler.compile(doc, nullptr, PrepareContext{kRate});
    if (!r.ok() || !r.plan) {
        std::fprintf(stderr, "compile failed: %s\n", qPrintable(r.errorText()));
        std::exit(1);
    }
    return std::move(r.plan);
}

// The value of the chain's last output after a frame (slot of the last op's output).
double lastOutput(const Plan& plan)
{
    const Plan::OpInfo& last = plan.opInfo(plan.opCount() - 1);
    return *static_cast<const Scalar*>(plan.slotValue(std::size_t(last.outputSlots[0])));
}

// ---- the variants of one case -------------------------------------------------

enum Variant { Direct, DirectThroughMemory, PlanRun, PlanRunProfiled, SchedulerNoProfiling, SchedulerDefault, kVariantCount };

struct Case {
    QString type;
    int n = 0;
    double (*direct)(double, int) = nullptr;          // the direct chain
    double (*directThroughMemory)(double, int) = nullptr;   // the same, values through a memory slot
    std::vector<Variant> variants;
};

struct CaseResult {
    int n = 0;
    std::int64_t frames = 0;                             // per variant per trial
    std::vector<double> nsPerFrame[kVariantCount];       // one per trial
    double medianNsPerFrame(Variant v) const { return median(nsPerFrame[v]); }
    // Median over trials of (a - b) / n, per node.
    double medianDiffPerNode(Variant a, Variant b) const
    {
        std::vector<double> d;
        for (std::size_t i = 0; i < nsPerFrame[a].size(); ++i)
            d.push_back((nsPerFrame[a][i] - nsPerFrame[b][i]) / n);
        return median(d);
    }
    double medianRatio(Variant a, Variant b) const
    {
        std::vector<double> r;
        for (std::size_t i = 0; i < nsPerFrame[a].size(); ++i)
            r.push_back(nsPerFrame[a][i] / nsPerFrame[b][i]);
        return median(r);
    }
};

class CaseRunner {
public:
    CaseRunner(const NodeRegistry& registry, const Case& c) : case_(c), doc_(registry)
    {
        const bool muladd = c.type == QLatin1String("bench.muladd");
        buildChain(doc_, c.type, c.n, muladd ? "out" : "y", muladd ? "a" : "x");
        Compiler compiler;
        plan_ = compileOrDie(compiler, doc_);
        schedDefault_.submit(compileOrDie(compiler, doc_));
        schedNoProfiling_.setProfileInterval(0);
        schedNoProfiling_.submit(compileOrDie(compiler, doc_));
    }

    // ns for `frames` frames of variant v.
    double timeVariant(Variant v, std::int64_t frames)
    {
        const auto t0 = Clock::now();
        switch (v) {
        case Direct: {
            double acc = 0.0;
            for (std::int64_t f = 0; f < frames; ++f)
                acc += case_.direct(kChainInput, case_.n);
            gSink = acc;
            break;
        }
        case DirectThroughMemory: {
            double acc = 0.0;
            for (std::int64_t f = 0; f < frames; ++f)
                acc += case_.directThroughMemory(kChainInput, case_.n);
            gSink = acc;
            break;
        }
        case PlanRun:
        case PlanRunProfiled: {
            FrameContext ctx;
            ctx.rate = kRate;
            ctx.dt = 1.0 / kRate;
            for (std::int64_t f = 0; f < frames; ++f) {
                ctx.frame = f;
                ctx.time = double(f) / kRate;
                if (v == PlanRun)
                    plan_->run(ctx);
                else
                    plan_->runProfiled(ctx);
            }
            gSink = lastOutput(*plan_);
            break;
        }
        case SchedulerNoProfiling:
            schedNoProfiling_.runOffline(frames, kRate);
            break;
        case SchedulerDefault:
            schedDefault_.runOffline(frames, kRate);
            break;
        case kVariantCount:
            break;
        }
        return std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    }

    // The engine must compute what the direct chain computes, bit for bit.
    void checkSameResult()
    {
        timeVariant(PlanRun, 1);
        schedDefault_.runOffline(1, kRate);
        const double engine = lastOutput(*plan_);
        const double scheduled = lastOutput(*schedDefault_.currentPlan());
        const double direct = case_.direct(kChainInput, case_.n);
        const double throughMemory = case_.directThroughMemory(kChainInput, case_.n);
        if (engine != direct || scheduled != direct || throughMemory != direct) {
            std::fprintf(stderr, "%s chain of %d: engine %.17g / %.17g, direct %.17g\n", qPrintable(case_.type),
                         case_.n, engine, scheduled, direct);
            std::exit(1);
        }
    }

    CaseResult run()
    {
        checkSameResult();
        // Frames per trial: enough for kTrialMs of the slowest variant (warms up too).
        std::int64_t frames = 64;
        for (;;) {
            double worst = 0.0;
            for (Variant v : case_.variants)
                worst = std::max(worst, timeVariant(v, frames) * 1e-6);
            if (worst >= kTrialMs / 4) {
                frames = std::int64_t(double(frames) * kTrialMs / worst);
                break;
            }
            frames *= 4;
        }
        // A trial runs each variant in kRounds chunks, interleaved, so that every
        // variant sees the same share of whatever else the machine is doing. A chunk
        // is a multiple of 64 frames, so the default scheduler samples exactly one
        // frame in 64, as in a long run.
        const std::int64_t chunk = std::max<std::int64_t>(64, (frames / kRounds + 63) / 64 * 64);
        CaseResult r;
        r.n = case_.n;
        r.frames = chunk * kRounds;
        const std::size_t k = case_.variants.size();
        for (int t = 0; t < kTrials; ++t) {
            double ns[kVariantCount] = {};
            for (int round = 0; round < kRounds; ++round)
                for (std::size_t i = 0; i < k; ++i) {
                    const Variant v = case_.variants[(i + std::size_t(t * kRounds + round)) % k];
                    ns[v] += timeVariant(v, chunk);
                }
            for (Variant v : case_.variants)
                r.nsPerFrame[v].push_back(ns[v] / double(r.frames));
        }
        return r;
    }

private:
    Case case_;
    GraphDocument doc_;
    std::unique_ptr<Plan> plan_;
    Scheduler schedDefault_;
    Scheduler schedNoProfiling_;
};

void print(const char* name, double value, const char* unit)
{
    std::printf("%s: %.3f %s\n", name, value, unit);
    std::fflush(stdout);
}

void printName(const QString& name, double value, const char* unit) { print(qPrintable(name), value, unit); }

} // namespace
} // namespace kg::bench

int main(int argc, char** argv)
{
    using namespace kg;
    using namespace kg::bench;
    QCoreApplication app(argc, argv);

    std::printf("# kinegraph-bench-engine: build type %s (bench code -O2), %d trials of ~%.0f ms per variant "
                "(%d interleaved chunks), medians\n",
                KG_BENCH_BUILD_TYPE, kTrials, kTrialMs, kRounds);

    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        char line[128] = {};
        if (std::fgets(line, sizeof line, f))
            std::printf("# load average at start (other processes compete for the CPU above ~0): %s", line);
        std::fclose(f);
    }

    NodeRegistry registry;
    registerBenchNodes(registry);

    // ---- the work30 kernel alone: a long direct chain, per call ----------------
    {
        constexpr int kCalls = 500000;   // ~15 ms
        std::vector<double> ns;
        for (int t = 0; t < kTrials; ++t) {
            const auto t0 = Clock::now();
            gSink = kgBenchDirectChainWork30(kChainInput, kCalls);
            ns.push_back(msSince(t0) * 1e6 / kCalls);
        }
        print("work30_kernel_ns", median(ns), "ns");
        std::printf("# work30: %d dependent multiply+add steps per call\n", kWork30Iterations);
    }

    const std::vector<Variant> allVariants{Direct, DirectThroughMemory, PlanRun, PlanRunProfiled, SchedulerNoProfiling, SchedulerDefault};

    // ---- (a) muladd chains: dispatch cost per node --------------------------------
    for (int n : {10, 100, 1000}) {
        CaseRunner runner(registry, Case{"bench.muladd", n, kgBenchDirectChainMulAdd, kgBenchDirectChainMulAddThroughMemory,
                                         allVariants});
        const CaseResult r = runner.run();
        const QString sfx = QStringLiteral("_n%1").arg(n);
        std::printf("# muladd chain n=%d: %lld frames per variant per trial; ns per frame: direct %.1f, direct through memory %.1f, "
                    "Plan::run %.1f, Plan::runProfiled %.1f, runOffline(profiling off) %.1f, runOffline(default) %.1f\n",
                    n, static_cast<long long>(r.frames), r.medianNsPerFrame(Direct),
                    r.medianNsPerFrame(DirectThroughMemory), r.medianNsPerFrame(PlanRun),
                    r.medianNsPerFrame(PlanRunProfiled), r.medianNsPerFrame(SchedulerNoProfiling),
                    r.medianNsPerFrame(SchedulerDefault));
        const double overhead = r.medianDiffPerNode(SchedulerDefault, Direct);
        if (n == 100) {
            print("engine_overhead_ns_per_node", overhead, "ns");
            print("direct_ns_per_node_n100", r.medianNsPerFrame(Direct) / n, "ns");
        } else {
            printName("engine_overhead_ns_per_node" + sfx, overhead, "ns");
            printName("direct_ns_per_node" + sfx, r.medianNsPerFrame(Direct) / n, "ns");
        }
        // Breakdown of the frame path.
        printName("plan_run_overhead_ns_per_node" + sfx, r.medianDiffPerNode(PlanRun, Direct), "ns");
        printName("slot_passing_ns_per_node" + sfx, r.medianDiffPerNode(DirectThroughMemory, Direct), "ns");
        printName("dispatch_ns_per_node" + sfx, r.medianDiffPerNode(PlanRun, DirectThroughMemory), "ns");
        printName("scheduler_frame_fixed_ns" + sfx, r.medianDiffPerNode(SchedulerNoProfiling, PlanRun) * n, "ns");
        printName("profiling_amortized_ns_per_node" + sfx, r.medianDiffPerNode(SchedulerDefault, SchedulerNoProfiling),
                  "ns");
        printName("profiled_frame_extra_ns_per_node" + sfx, r.medianDiffPerNode(PlanRunProfiled, PlanRun), "ns");
    }

    // ---- (b) work30 chain of 100: ratio ---------------------------------------------
    {
        CaseRunner runner(registry, Case{"bench.work30", 100, kgBenchDirectChainWork30, kgBenchDirectChainWork30ThroughMemory,
                                         {Direct, DirectThroughMemory, PlanRun, SchedulerNoProfiling,
                                          SchedulerDefault}});
        const CaseResult r = runner.run();
        std::printf("# work30 chain n=100: %lld frames per variant per trial; ns per frame: direct %.1f, direct through memory %.1f, "
                    "Plan::run %.1f, runOffline(profiling off) %.1f, runOffline(default) %.1f\n",
                    static_cast<long long>(r.frames), r.medianNsPerFrame(Direct),
                    r.medianNsPerFrame(DirectThroughMemory), r.medianNsPerFrame(PlanRun),
                    r.medianNsPerFrame(SchedulerNoProfiling), r.medianNsPerFrame(SchedulerDefault));
        print("engine_overhead_ratio_work_n100", r.medianRatio(SchedulerDefault, Direct), "x");
        print("plan_run_overhead_ratio_work_n100", r.medianRatio(PlanRun, Direct), "x");
        print("engine_overhead_ns_per_node_work_n100", r.medianDiffPerNode(SchedulerDefault, Direct), "ns");
        print("slot_passing_ns_per_node_work_n100", r.medianDiffPerNode(DirectThroughMemory, Direct), "ns");
        print("dispatch_ns_per_node_work_n100", r.medianDiffPerNode(PlanRun, DirectThroughMemory), "ns");
    }

    // ---- plan swap: compiling a 1000-node graph on the control thread -------------
    {
        GraphDocument doc(registry);
        buildChain(doc, "bench.muladd", 1000, "out", "a");
        Compiler compiler;
        Scheduler scheduler;
        scheduler.submit(compileOrDie(compiler, doc));
        scheduler.runOffline(1, kRate);
        std::vector<double> compileUs, signatureUs, pickupUs, frameUs, adoptUs;
        std::unique_ptr<Plan> previous = compileOrDie(compiler, doc);
        for (int t = 0; t < kTrials; ++t) {
            // A fresh compiler: every node configured (no instance reuse), the cost
            // of a first compile or a reload.
            Compiler fresh;
            auto t0 = Clock::now();
            std::unique_ptr<Plan> plan = compileOrDie(fresh, doc);
            compileUs.push_back(msSince(t0) * 1e3);

            t0 = Clock::now();
            const GraphSnapshot a = GraphSnapshot::of(doc, nullptr, PrepareContext{kRate});
            const GraphSnapshot b = GraphSnapshot::of(doc, nullptr, PrepareContext{kRate});
            gSink = a.samePlanAs(b) ? 1.0 : 0.0;
            signatureUs.push_back(msSince(t0) * 1e3 / 2.0);

            // What the scheduler thread does with the new plan at the swap frame.
            t0 = Clock::now();
            plan->adoptStateFrom(*previous);
            adoptUs.push_back(msSince(t0) * 1e3);

            // One offline frame with a plan waiting (pick up, adopt state of 1000
            // nodes, reset, cook, free the retired plan) against one without.
            t0 = Clock::now();
            scheduler.submit(std::move(plan));
            scheduler.runOffline(1, kRate);
            pickupUs.push_back(msSince(t0) * 1e3);
            t0 = Clock::now();
            scheduler.runOffline(1, kRate);
            frameUs.push_back(msSince(t0) * 1e3);
        }
        print("plan_swap_us_n1000", median(compileUs), "us");
        print("compile_signature_us_n1000", median(signatureUs), "us");
        print("plan_pickup_us_n1000", median(pickupUs) - median(frameUs), "us");
        print("plan_adopt_state_us_n1000", median(adoptUs), "us");
        std::printf("# plan_swap_us_n1000 is Compiler::compile of a 1000-node chain by a fresh compiler (every "
                    "node configured); compile_signature_us_n1000 is one GraphSnapshot::of plus half a comparison; plan_pickup_us_n1000 is submit + the swap frame "
                    "(adoptStateFrom, resetNodes, freeing the old plan) minus a plain frame; plan_adopt_state_us_n1000 is "
                    "Plan::adoptStateFrom alone, the scheduler-thread part of the swap\n");
    }
    return 0;
}
