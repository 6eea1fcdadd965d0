#include "scope_channels.h"

#include "body/euler.h"

#include <numbers>

namespace kg::ui {
namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

void addPositionChannels(ScopeChannelSet& set, int positionColumn)
{
    const char* t[] = {"Tx", "Ty", "Tz"};
    for (int i = 0; i < 3; ++i)
        set.channels.push_back({QString::fromLatin1(t[i]), QStringLiteral("m"), ChannelKind::Column, positionColumn + i, 0});
}

void addEulerChannels(ScopeChannelSet& set, int quatColumn)
{
    const char* r[] = {"Rx", "Ry", "Rz"};
    for (int i = 0; i < 3; ++i)
        set.channels.push_back({QString::fromLatin1(r[i]), QStringLiteral("deg"), ChannelKind::EulerDeg, quatColumn, i});
}

} // namespace

bool channelsFor(TypeId type, ScopeChannelSet* out, QString* error)
{
    const TypeInfo* info = TypeTable::instance().find(type);
    if (!info) {
        if (error)
            *error = QStringLiteral("value type %1 is not registered (is its plugin loaded?)").arg(type);
        return false;
    }
    if (info->columns.isEmpty() || !info->toColumns) {
        if (error)
            *error = QStringLiteral("type '%1' has no columns to plot").arg(info->name);
        return false;
    }
    ScopeChannelSet set;
    set.columns = int(info->columns.size());
    if (type == typeId<State>()) {
        set.isState = true;
    } else if (type == typeId<Transform>() || type == typeId<TrackerSample>()) {
        // Both start px py pz qw qx qy qz.
        addPositionChannels(set, 0);
        addEulerChannels(set, 3);
    } else if (type == typeId<Quat>()) {
        addEulerChannels(set, 0);
    } else if (type == typeId<Pose>()) {
        set.channels.push_back({info->columns[0], QStringLiteral("joints"), ChannelKind::Column, 0, 0});
    } else {
        for (int c = 0; c < set.columns; ++c)
            set.channels.push_back({info->columns[c], QString(), ChannelKind::Column, c, 0});
    }
    *out = std::move(set);
    return true;
}

void applyPortUnit(ScopeChannelSet& set, const QString& unit)
{
    for (ScopeChannel& c : set.channels)
        if (c.unit.isEmpty())
            c.unit = unit;
}

void channelValues(const ScopeChannelSet& set, const double* columns, double* out)
{
    body::EulerYXZ e;
    int eulerFrom = -1;
    for (std::size_t i = 0; i < set.channels.size(); ++i) {
        const ScopeChannel& c = set.channels[i];
        if (c.kind == ChannelKind::Column) {
            out[i] = columns[c.column];
            continue;
        }
        if (eulerFrom != c.column) {   // one decomposition for Rx, Ry, Rz
            const double* q = columns + c.column;
            e = body::eulerYXZFromQuat(Quat(q[0], q[1], q[2], q[3]).normalized());
            eulerFrom = c.column;
        }
        out[i] = (c.euler == 0 ? e.rx : c.euler == 1 ? e.ry : e.rz) * kToDeg;
    }
}

} // namespace kg::ui
