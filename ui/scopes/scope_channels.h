// What a scope draws of a probe's value type: the channels its traces show, read
// from the numbers a ProbeHistory keeps (the type's CSV columns).
//
//   Scalar                  one trace
//   Vec3                    x, y, z
//   Transform, TrackerSample Tx, Ty, Tz (m) and Rx, Ry, Rz (degrees, Euler YXZ of
//                           body/euler.h: the paper's variables, as transform.decompose
//                           and body.regression_inputs compute them)
//   Quat                    Rx, Ry, Rz (degrees, the same convention)
//   State                   no trace: a timeline of states (ScopeModel::stateSegments)
//   Pose                    one trace, the joint count (unit "joints")
//   any other type          one trace per CSV column, named by its suffix
//
// Units: the type's own where it has one (above); else the port's (port_unit.h),
// set with applyPortUnit(); "" when neither says.
//
// A type without columns (or not registered) cannot be drawn: channelsFor() says why.
// Thread: any (pure functions of the type table, which is thread-safe).
#pragma once

#include "graph/value_types.h"

#include <QString>
#include <QStringList>

namespace kg::ui {

enum class ChannelKind {
    Column,      // the history's column `column` as it is
    EulerDeg,    // Rx/Ry/Rz in degrees of the quaternion (w, x, y, z) at `column`
};

struct ScopeChannel {
    QString name;          // "", "x", "Tx", "Rz", ... (legend: "probe label name")
    QString unit;          // "m", "deg", "Hz", kOnOff, ... or "" when neither type nor port says
    ChannelKind kind = ChannelKind::Column;
    int column = 0;        // first column it reads
    int euler = 0;         // EulerDeg: 0 Rx, 1 Ry, 2 Rz
};

struct ScopeChannelSet {
    bool isState = false;              // drawn as a timeline, no channels
    std::vector<ScopeChannel> channels;
    int columns = 0;                   // the type's column count (what a sample holds)
};

// False with *error ("type 'Pose2' has no columns to plot") when the type cannot be drawn.
bool channelsFor(TypeId type, ScopeChannelSet* out, QString* error);

// Gives `unit` (the port's) to the channels whose type left theirs empty.
void applyPortUnit(ScopeChannelSet& set, const QString& unit);

// The channels' values of one sample (`columns` = ProbeHistory::values(i)), written
// to out[0 .. set.channels.size()).
void channelValues(const ScopeChannelSet& set, const double* columns, double* out);

} // namespace kg::ui
