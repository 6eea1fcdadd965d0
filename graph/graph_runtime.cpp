#include "graph_runtime.h"

#include "graph_document.h"

namespace kg {

GraphRuntime::GraphRuntime(GraphDocument& doc, double rate, QObject* parent)
    : QObject(parent), doc_(doc), rate_(rate > 0 ? rate : 60.0), status_(std::make_shared<NodeStatusSnapshot>())
{
    worker_ = std::make_unique<CompileWorker>([this](std::uint64_t generation, CompileResult result) {
        // Worker thread: hand the result to this object's thread.
        auto shared = std::make_shared<CompileResult>(std::move(result));
        QMetaObject::invokeMethod(
            this, [this, generation, shared] { takeResult(generation, std::move(*shared)); }, Qt::QueuedConnection);
    });
    connect(&doc_, &GraphDocument::changed, this, &GraphRuntime::scheduleCompile);
    connect(&statusTimer_, &QTimer::timeout, this, &GraphRuntime::refreshStatus);
}

GraphRuntime::~GraphRuntime()
{
    worker_.reset();   // joins the worker: no result is posted after this
    scheduler_.stop();
}

std::shared_ptr<ProbeRing> GraphRuntime::addProbe(NodeId node, const QString& port, std::size_t capacity, QString* error)
{
    const NodeTypeInfo* t = doc_.typeOf(node);
    const int index = t ? t->outputIndex(port) : -1;
    if (index < 0) {
        if (error)
            *error = QStringLiteral("%1: no such output to probe").arg(doc_.describePort(node, port));
        return nullptr;
    }
    auto ring = probes_.add(node, port, t->outputs[size_t(index)].type, capacity);
    scheduleCompile();
    return ring;
}

bool GraphRuntime::removeProbe(const std::shared_ptr<ProbeRing>& ring)
{
    const bool removed = probes_.remove(ring);
    if (removed)
        scheduleCompile();
    return removed;
}

void GraphRuntime::scheduleCompile()
{
    if (compileQueued_)
        return;
    compileQueued_ = true;
    QMetaObject::invokeMethod(this, [this] { requestCompile(); }, Qt::QueuedConnection);
}

void GraphRuntime::requestCompile()
{
    compileQueued_ = false;
    scheduler_.collectRetired();
    GraphSnapshot now = GraphSnapshot::of(doc_, &probes_, PrepareContext{rate_});
    if (haveSubmitted_ && now.samePlanAs(submitted_)) {
        ++generation_;     // a compile in flight (of an edit since undone) must not land
        inFlight_ = false;
        errors_.clear();   // what runs is what the document says: nothing is wrong
        return;
    }
    if (inFlight_ && now.samePlanAs(requested_))
        return;            // the compile on its way is of this very graph
    ++generation_;
    requested_ = std::move(now);
    inFlight_ = true;
    worker_->request(generation_, requested_);
}

bool GraphRuntime::sync()
{
    compileQueued_ = false;
    scheduler_.collectRetired();
    ++generation_;     // a worker compile in flight is overtaken
    inFlight_ = false;
    requested_ = GraphSnapshot::of(doc_, &probes_, PrepareContext{rate_});
    if (haveSubmitted_ && requested_.samePlanAs(submitted_)) {
        errors_.clear();
        return true;
    }
    takeResult(generation_, worker_->compileNow(requested_));
    return errors_.isEmpty();
}

void GraphRuntime::reloadAll()
{
    worker_->invalidate();
    haveSubmitted_ = false;
    scheduleCompile();
}

void GraphRuntime::takeResult(std::uint64_t generation, CompileResult result)
{
    if (generation != generation_) {
        ++dropped_;   // a newer edit is on its way; this plan (freed here) never runs
        return;
    }
    inFlight_ = false;
    errors_ = result.errors;
    if (!result.ok()) {
        emit compileFailed(errors_);
        return;
    }
    ++compiles_;
    lastConfigured_ = result.configured;
    lastReused_ = result.reused;
    submitted_ = requested_;
    haveSubmitted_ = true;
    scheduler_.submit(std::move(result.plan));
    emit compiled();
}

void GraphRuntime::refreshStatus()
{
    auto s = std::make_shared<NodeStatusSnapshot>();
    s->planSwaps = scheduler_.planSwaps();
    s->framesCooked = scheduler_.framesCooked();
    // currentPlan() stays alive until this thread's next collectRetired().
    if (const Plan* plan = scheduler_.currentPlan())
        readPlanStatus(*plan, *s);
    status_ = std::move(s);
    emit statusChanged();
}

void GraphRuntime::setStatusInterval(int ms)
{
    if (ms <= 0) {
        statusTimer_.stop();
        return;
    }
    statusTimer_.start(ms);
}

} // namespace kg
