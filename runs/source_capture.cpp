#include "source_capture.h"

#include "graph/graph_rate.h"

#include "graph/live_source.h"

#include "offline_run.h"

#include <QSet>

#include <cmath>

namespace kg::runs {

NodeId findTrackerSource(const GraphEditor& g, const QString& name, const QString& option)
{
    const GraphDocument& doc = g.doc();
    if (!name.isEmpty()) {
        const NodeId id = doc.findNode(name);
        if (id == kInvalidNode)
            throw RunError{QStringLiteral("%1: %2 '%3': the graph has no node of that name").arg(g.path(), option, name)};
        if (!trackerSourceTypes().contains(doc.node(id)->type))
            throw RunError{QStringLiteral("%1: %2 '%3': a %4 is not a tracker source (%5)")
                               .arg(g.path(), option, name, doc.node(id)->type, trackerSourceTypes().join(", "))};
        return id;
    }
    QList<NodeId> ids;
    for (const QString& type : trackerSourceTypes())
        ids << g.nodesOfType(type);
    if (ids.isEmpty())
        throw RunError{QStringLiteral("%1: the graph has no tracker source (%2)").arg(g.path(), trackerSourceTypes().join(", "))};
    if (ids.size() > 1) {
        QStringList names;
        for (NodeId id : ids)
            names << g.name(id);
        throw RunError{QStringLiteral("%1: the graph has several tracker sources (%2); pick one with %3")
                           .arg(g.path(), names.join(", "), option)};
    }
    return ids.first();
}

TrackerCollector::TrackerCollector(const GraphDocument& doc, NodeId source, ProbeSet& probes, std::size_t capacity)
{
    const NodeTypeInfo* t = doc.typeOf(source);
    if (!t)
        return;
    for (const PortSpec& p : t->outputs) {
        if (p.type == typeId<TrackerSample>())
            taps_.push_back({p.name, probes.add(source, p.name, p.type, capacity), {}});
        else if (p.name == QLatin1String("finished") && p.type == typeId<Scalar>())
            finished_ = probes.add(source, p.name, p.type, capacity);
    }
}

void TrackerCollector::drain(double start, double end)
{
    auto inWindow = [&](double t) { return t >= start && t < end; };
    for (TrackerTap& tap : taps_)
        tap.ring->drain([&](std::int64_t, double time, const void* v) {
            if (inWindow(time))
                tap.samples.push_back(*static_cast<const TrackerSample*>(v));
        });
    if (finished_)
        finished_->drain([&](std::int64_t, double time, const void* v) {
            if (inWindow(time) && finishedAt_ < 0 && *static_cast<const double*>(v) != 0.0)
                finishedAt_ = time;
        });
}

std::uint64_t TrackerCollector::dropped() const
{
    std::uint64_t n = finished_ ? finished_->dropped() : 0;
    for (const TrackerTap& tap : taps_)
        n += tap.ring->dropped();
    return n;
}

SourceCapture captureSource(GraphDocument& doc, NodeId source, const SourceCaptureOptions& optionsIn, const QString& label)
{
    SourceCaptureOptions o = optionsIn;
    if (o.rate == 0)
        o.rate = doc.rate();
    if (!isGraphRate(o.rate))
        throw RunError{QStringLiteral("--rate %1: not a graph rate: expected %2").arg(o.rate).arg(graphRateRule()), RunError::Usage};
    if (!std::isfinite(o.start) || o.start < 0 || o.start > 1e6)
        throw RunError{QStringLiteral("--start %1: not a time in seconds (0 to 1e6)").arg(o.start), RunError::Usage};
    if (!std::isfinite(o.seconds) || o.seconds <= 0 || o.seconds > 3600)
        throw RunError{QStringLiteral("--seconds %1: not a duration in seconds (above 0, at most 3600)").arg(o.seconds), RunError::Usage};
    // Keep the source and what it depends on.
    QSet<NodeId> keep{source};
    for (bool grew = true; grew;) {
        grew = false;
        for (const Link& l : doc.links())
            if (keep.contains(l.toNode) && !keep.contains(l.fromNode)) {
                keep.insert(l.fromNode);
                grew = true;
            }
    }
    for (NodeId id : doc.nodeIds())
        if (!keep.contains(id))
            doc.removeNode(id);   // with its links and saved probes

    SourceCapture out;
    out.sourceName = doc.node(source)->name;
    out.sourceType = doc.node(source)->type;
    constexpr std::int64_t kDrainEvery = 256;
    ProbeSet probes;
    TrackerCollector collector(doc, source, probes, 4 * kDrainEvery);
    if (collector.taps().empty())
        throw RunError{QStringLiteral("%1: %2 has no tracker outputs").arg(label, out.sourceName)};
    std::unique_ptr<Plan> plan = compileForRun(doc, &probes, o.rate, label, Mismatches::Keep);
    // A live source runs in real time at the device's rate (compiled again at it while
    // the first plan holds the device); frame times are then the device's clock.
    LiveSource* live = findLiveSource(*plan);
    if (live && live->liveRate() != o.rate) {
        o.rate = live->liveRate();
        std::unique_ptr<Plan> again = compileForRun(doc, &probes, o.rate, label, Mismatches::Keep);
        plan = std::move(again);
        live = findLiveSource(*plan);
    }
    const std::int64_t first = std::int64_t(std::ceil(o.start * o.rate - 1e-9));
    const std::int64_t windowFrames = std::max<std::int64_t>(1, std::llround(o.seconds * o.rate));
    // Frame times are f / rate: the window [start, start + seconds) holds frames
    // first .. first + windowFrames - 1; the bounds sit half a frame off them.
    const double from = (double(first) - 0.5) / o.rate, to = (double(first + windowFrames) - 0.5) / o.rate;
    OfflineRunOptions options;
    options.frames = first + windowFrames;
    options.rate = o.rate;
    options.drainEvery = kDrainEvery;
    options.label = label;
    options.drain = [&] { collector.drain(from, to); };
    if (live)
        runPlanLive(std::move(plan), *live, options);
    else
        runPlanOffline(std::move(plan), options);
    if (collector.dropped() > 0)
        throw RunError{QStringLiteral("%1: %2: %3 samples lost from the probes").arg(label, out.sourceName).arg(collector.dropped())};
    if (collector.finishedAt() >= 0)
        throw RunError{QStringLiteral("%1: %2 finished at %3 s, inside the window %4 to %5 s (a take too short, or "
                                      "--start too late)")
                           .arg(label, out.sourceName)
                           .arg(collector.finishedAt(), 0, 'f', 3)
                           .arg(o.start, 0, 'f', 3)
                           .arg(o.start + o.seconds, 0, 'f', 3)};
    out.frames = int(windowFrames);
    out.rate = o.rate;
    out.live = live != nullptr;
    for (const TrackerTap& tap : collector.taps())
        out.samples[tap.port] = tap.samples;
    return out;
}

} // namespace kg::runs
