#include "graph_runtime.h"

#include "playback.h"

#include "graph_document.h"
#include "graph_rate.h"

#include <algorithm>

namespace kg {

GraphRuntime::GraphRuntime(GraphDocument& doc, double rateOverride, QObject* parent)
    : QObject(parent), doc_(doc), status_(std::make_shared<NodeStatusSnapshot>())
{
    Q_ASSERT(rateOverride == 0 || isGraphRate(rateOverride));
    rateOverride_ = isGraphRate(rateOverride) ? rateOverride : 0.0;
    lastRate_ = rate();
    connect(&doc_, &GraphDocument::rateChanged, this, &GraphRuntime::rateMayHaveChanged);
    connect(&doc_, &GraphDocument::documentReset, this, &GraphRuntime::documentReset);
    playback_ = std::make_unique<Playback>(*this);
    worker_ = std::make_unique<CompileWorker>([this](std::uint64_t generation, CompileResult result) {
        // Worker thread: hand the result to this object's thread.
        auto shared = std::make_shared<CompileResult>(std::move(result));
        QMetaObject::invokeMethod(
            this, [this, generation, shared] { takeResult(generation, std::move(*shared)); }, Qt::QueuedConnection);
    });
    connect(&doc_, &GraphDocument::changed, this, &GraphRuntime::scheduleCompile);
    connect(&doc_, &GraphDocument::probeAdded, this, &GraphRuntime::syncProbes);
    // A removal is taken a moment later (queued; before any compile): an edit that
    // removes and re-adds a probe in one step (replacing the node, undo of a removal)
    // keeps its ring and history, so a scope's trace goes on through the swap.
    connect(&doc_, &GraphDocument::probeRemoved, this, [this] {
        if (probeSyncQueued_)
            return;
        probeSyncQueued_ = true;
        QMetaObject::invokeMethod(this, [this] { flushProbeSync(); }, Qt::QueuedConnection);
    });
    syncProbes();
    connect(&statusTimer_, &QTimer::timeout, this, [this] {
        drainProbes();
        refreshStatus();
    });
}

double GraphRuntime::rate() const { return rateOverride_ > 0 ? rateOverride_ : doc_.rate(); }

bool GraphRuntime::setRate(double hz, QString* error)
{
    if (!isGraphRate(hz))
        return doc_.setRate(hz, error);   // refused there, with the reason
    rateOverride_ = 0;
    doc_.setRate(hz);
    rateMayHaveChanged();   // the document's rate may have been hz already (the override dropped)
    return true;
}

void GraphRuntime::rateMayHaveChanged()
{
    const double now = rate();
    if (now == lastRate_)
        return;
    lastRate_ = now;
    scheduleCompile();
    emit rateChanged(now);
}

void GraphRuntime::documentReset()
{
    ++generation_;            // a compile of the previous graph on its way must not land
    inFlight_ = false;
    latestSubmitted_ = nullptr;
    haveSubmitted_ = false;   // the same graph opened again compiles again
    // Ids are reused by the next graph: an instance of the previous one with the same
    // id, type and parameters must not be taken over with its state and problems.
    worker_->invalidate();
    awaitingPlan_ = true;
    status_ = std::make_shared<NodeStatusSnapshot>();
    errors_.clear();
    emit statusChanged();
}

const Plan* GraphRuntime::statusPlan()
{
    const Plan* current = scheduler_.currentPlan();
    if (awaitingPlan_ && current && current == latestSubmitted_)
        awaitingPlan_ = false;   // the new graph's plan runs
    if (awaitingPlan_ || !scheduler_.running())
        return latestSubmitted_;
    return current;
}

GraphRuntime::~GraphRuntime()
{
    playback_.reset();   // ends the run (its recording closes on runEnding)
    worker_.reset();   // joins the worker: no result is posted after this
    scheduler_.stop();
}

std::shared_ptr<ProbeRing> GraphRuntime::addProbe(NodeId node, const QString& port, std::size_t capacity, QString* error)
{
    // The document checks the port (and names it in *error); its probeAdded signal
    // makes the ring, sized by nextRingCapacity_.
    nextRingCapacity_ = capacity;
    const bool added = doc_.addProbe(node, port, error);
    nextRingCapacity_ = 0;
    if (!added)
        return nullptr;
    std::shared_ptr<ProbeRing> r = ring(node, port);
    if (!r && error)
        *error = QStringLiteral("%1: kept, but not tapped: the node's type is not registered (is its plugin loaded?)")
                     .arg(doc_.describePort(node, port));
    return r;
}

bool GraphRuntime::removeProbe(const std::shared_ptr<ProbeRing>& r)
{
    for (const Tap& t : taps_)
        if (t.ring == r)
            return doc_.removeProbe(t.node, t.port);
    return false;
}

const GraphRuntime::Tap* GraphRuntime::findTap(NodeId node, const QString& port) const
{
    if (probeSyncQueued_ && !doc_.hasProbe(node, port))
        return nullptr;   // removed; its tap goes at the queued sync
    for (const Tap& t : taps_)
        if (t.node == node && t.port == port)
            return &t;
    return nullptr;
}

std::shared_ptr<ProbeRing> GraphRuntime::ring(NodeId node, const QString& port) const
{
    const Tap* t = findTap(node, port);
    return t ? t->ring : nullptr;
}

const ProbeHistory* GraphRuntime::history(NodeId node, const QString& port) const
{
    const Tap* t = findTap(node, port);
    return t ? t->history.get() : nullptr;
}

void GraphRuntime::drainProbes()
{
    for (Tap& t : taps_)
        t.history->drainFrom(*t.ring);
}

void GraphRuntime::flushProbeSync()
{
    if (probeSyncQueued_) {
        probeSyncQueued_ = false;
        syncProbes();
    }
}

void GraphRuntime::syncProbes()
{
    probeSyncQueued_ = false;
    std::vector<Tap> next;
    for (const ProbeRef& p : doc_.probes()) {
        const NodeTypeInfo* type = doc_.typeOf(p.node);
        const int out = type ? type->outputIndex(p.port) : -1;
        if (out < 0)
            continue;   // a plugin's port while the plugin is not loaded: kept in the file, not tapped
        const TypeId valueType = type->outputs[size_t(out)].type;
        auto same = std::find_if(taps_.begin(), taps_.end(), [&](const Tap& t) {
            return t.node == p.node && t.port == p.port && t.ring && t.ring->type() == valueType;
        });
        if (same != taps_.end()) {
            next.push_back(std::move(*same));
            continue;
        }
        Tap t;
        t.node = p.node;
        t.port = p.port;
        t.ring = std::make_shared<ProbeRing>(valueType, nextRingCapacity_ ? nextRingCapacity_ : 4096);
        // At most 32 MiB a history: a Pose probe keeps fewer samples than a Scalar one.
        const TypeInfo* info = TypeTable::instance().find(valueType);
        const std::size_t bytesPerSample = 8 * (2 + (info ? std::size_t(info->columns.size()) : 0));
        t.history = std::make_unique<ProbeHistory>(valueType, std::min(historyCapacity_, (std::size_t(32) << 20) / bytesPerSample));
        next.push_back(std::move(t));
    }
    taps_ = std::move(next);
    probes_ = ProbeSet();
    for (const Tap& t : taps_)
        probes_.adopt(t.node, t.port, t.ring);
    for (const ProbeEntry& e : extraTaps_)
        probes_.adopt(e.node, e.port, e.ring);
}

void GraphRuntime::setExtraTaps(std::vector<ProbeEntry> taps)
{
    extraTaps_ = std::move(taps);
    syncProbes();
    scheduleCompile();
}

std::uint64_t GraphRuntime::servedOutputs(NodeId node) const
{
    for (const auto& [id, bits] : served_)
        if (id == node)
            return bits;
    return 0;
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
    flushProbeSync();
    scheduler_.collectRetired();
    GraphSnapshot now = GraphSnapshot::of(doc_, &probes_, PrepareContext{rate()});
    if (haveSubmitted_ && now.samePlanAs(submitted_)) {
        ++generation_;     // a compile in flight (of an edit since undone) must not land
        inFlight_ = false;
        if (!errors_.isEmpty()) {
            errors_.clear();   // what runs is what the document says: nothing is wrong
            emit upToDate();
        }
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
    flushProbeSync();
    scheduler_.collectRetired();
    ++generation_;     // a worker compile in flight is overtaken
    inFlight_ = false;
    requested_ = GraphSnapshot::of(doc_, &probes_, PrepareContext{rate()});
    if (haveSubmitted_ && requested_.samePlanAs(submitted_)) {
        if (!errors_.isEmpty()) {
            errors_.clear();
            emit upToDate();
        }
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
    submitted_ = std::move(requested_);   // requested_ is not needed once it runs
    haveSubmitted_ = true;
    // What each node's outputs carry (Node::servesOutput), read here, before the plan
    // is handed over: servedOutputs() answers whether or not the scheduler runs.
    served_.clear();
    const Plan& plan = *result.plan;
    for (std::size_t i = 0; i < plan.opCount(); ++i) {
        std::uint64_t bits = 0;
        const int outputs = plan.opInfo(i).typeInfo ? int(plan.opInfo(i).typeInfo->outputs.size()) : 0;
        for (int o = 0; o < outputs && o < 64; ++o)
            if (plan.node(i).servesOutput(o))
                bits |= std::uint64_t(1) << o;
        served_.emplace_back(plan.opInfo(i).id, bits);
    }
    latestSubmitted_ = result.plan.get();
    scheduler_.submit(std::move(result.plan));
    emit compiled();
}

void GraphRuntime::refreshStatus()
{
    auto s = std::make_shared<NodeStatusSnapshot>();
    s->planSwaps = scheduler_.planSwaps();
    s->framesCooked = scheduler_.framesCooked();
    s->lastFrameNs = scheduler_.lastFrameNs();
    s->maxFrameNs = scheduler_.maxFrameNs();
    s->lateFrames = scheduler_.lateFrames();
    // Both the current plan and the latest submitted one stay alive until this
    // thread's next submit() or collectRetired().
    if (const Plan* plan = statusPlan()) {
        readPlanStatus(*plan, *s);
        std::vector<NodeId> bypassed;
        if (haveSubmitted_)
            for (const NodeSnapshot& n : submitted_.nodes)
                if (n.bypassed)
                    bypassed.push_back(n.id);
        addBypassedStatus(bypassed, *s);
    }
    for (const Tap& t : taps_) {
        NodeStatus* n = nullptr;
        for (NodeStatus& candidate : s->nodes)
            if (candidate.id == t.node)
                n = &candidate;
        if (!n)
            continue;
        ProbedValue v;
        v.port = t.port;
        if (const std::size_t size = t.history->size()) {
            v.frame = t.history->frame(size - 1);
            v.time = t.history->time(size - 1);
            v.components.assign(t.history->values(size - 1), t.history->values(size - 1) + t.history->columns());
        }
        n->probes.push_back(std::move(v));
    }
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
