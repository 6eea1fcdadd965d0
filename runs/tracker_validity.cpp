#include "tracker_validity.h"

#include "nodes/sources/take_playback.h"

#include <QSet>

#include <cmath>

namespace kg::runs {

TrackerValidity::TrackerValidity(const GraphDocument& doc, ProbeSet& probes, std::size_t capacity)
{
    QSet<QString> tapped;
    for (const Link& l : doc.links()) {
        const NodeTypeInfo* t = doc.typeOf(l.fromNode);
        if (!t || !nodes::isTrackerSourceType(t->typeName) || doc.node(l.fromNode)->bypassed)
            continue;
        const int index = t->outputIndex(l.fromPort);
        if (index < 0 || t->outputs[size_t(index)].type != typeId<TrackerSample>())
            continue;
        const QString label = doc.describePort(l.fromNode, l.fromPort);
        if (tapped.contains(label))
            continue;
        tapped.insert(label);
        const bool required = QStringList{"shoulder", "waist", "tool"}.contains(l.fromPort);
        taps_.push_back({label, required, probes.add(l.fromNode, l.fromPort, typeId<TrackerSample>(), capacity)});
    }
}

void TrackerValidity::drain()
{
    for (ValidityTap& tap : taps_)
        tap.ring->drain([&](std::int64_t, double, const void* v) {
            ++tap.frames;
            if (static_cast<const TrackerSample*>(v)->valid)
                ++tap.valid;
        });
}

QString TrackerValidity::summary() const
{
    QStringList parts;
    for (const ValidityTap& tap : taps_)
        parts << QStringLiteral("%1 %2%").arg(tap.label).arg(std::floor(100.0 * tap.fraction() * 10.0 + 0.5) / 10.0);
    return parts.join(QLatin1String(", "));
}

const ValidityTap* TrackerValidity::requiredNeverValid() const
{
    for (const ValidityTap& tap : taps_)
        if (tap.required && tap.frames > 0 && tap.valid == 0)
            return &tap;
    return nullptr;
}

} // namespace kg::runs
