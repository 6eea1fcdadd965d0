#include "offline_run.h"

#include "graph/compiler.h"
#include "graph/scheduler.h"

#include <QElapsedTimer>

namespace kg::cli {

std::unique_ptr<Plan> compileForRun(const GraphDocument& doc, const ProbeSet* probes, double rate, const QString& label)
{
    Compiler compiler;
    CompileResult compiled = compiler.compile(doc, probes, PrepareContext{rate});
    if (!compiled.ok()) {
        QString msg = QStringLiteral("%1: %2").arg(label, compiled.errors.first().message);
        if (compiled.errors.size() > 1)
            msg += QStringLiteral(" (and %1 more errors)").arg(compiled.errors.size() - 1);
        throw CliError{msg};
    }
    return std::move(compiled.plan);
}

OfflineRunResult runPlanOffline(std::unique_ptr<Plan> plan, const OfflineRunOptions& o)
{
    OfflineRunResult result;
    Scheduler scheduler;
    scheduler.submit(std::move(plan));
    const std::int64_t every = o.drainEvery > 0 ? o.drainEvery : 256;
    QElapsedTimer timer;
    timer.start();
    result.frames = scheduler.runOffline(o.frames, o.rate, [&](std::int64_t f) {
        if ((f + 1) % every != 0)
            return;
        if (o.drain)
            o.drain();
        if (o.progress && (f + 1) % (every * 16) == 0 && f + 1 < o.frames)
            o.progress(f + 1, o.frames);
    });
    if (o.drain)
        o.drain();
    result.wallSeconds = double(timer.nsecsElapsed()) * 1e-9;
    if (o.progress)
        o.progress(o.frames, o.frames);
    QStringList outputErrors;
    if (const Plan* p = scheduler.currentPlan())
        for (std::size_t i = 0; i < p->opCount(); ++i) {
            NodeRunReport r{p->opInfo(i).name, p->opInfo(i).type, p->opStats(i).meanNs.load(), {}};
            QString why;
            if (!p->node(i).finishOutput(&why))
                outputErrors << QStringLiteral("%1: %2").arg(r.name, why);
            if (const char* problem = p->node(i).problem()) {
                r.problem = QString::fromUtf8(problem);
                result.problems << QStringLiteral("%1: %2").arg(r.name, r.problem);
            }
            result.nodes.push_back(std::move(r));
        }
    if (!outputErrors.isEmpty())
        throw CliError{o.label.isEmpty() ? outputErrors.first() : QStringLiteral("%1: %2").arg(o.label, outputErrors.first())};
    return result;
}

} // namespace kg::cli
