// The unit a scope writes on the axis of an output port's values, for the channels
// whose value type does not fix one (scope_channels.h fixes m and deg for transforms,
// "joints" for a Pose). PortSpec has no unit field; node specs write the unit in the
// port's description, so it is read from there, by this rule (case-insensitive, the
// first that matches):
//
//   "m/s^2"                      m/s²
//   "m/s"                        m/s
//   "degrees per second"         deg/s
//   "degree"                     deg
//   "(hz)" or "per second"       Hz
//   "second"                     s
//   "metre" or "meter"           m
//   starts with "1 " ("1 or 0.", "1 when ...", "1 while ...", "1 planted, 0 ...")
//                                on/off (kOnOff: a 0/1 flag, drawn in a lane of its own)
//   "joint count"                joints
//   "frame"                      frames
//   anything else                "" (no unit)
//
// A port without a description takes the unit of the nearest described output above
// it in its run of outputs of one value type: specs describe a run of sibling ports
// once, at the first (left_arm "UA, degrees.", then right_arm, left_leg, right_leg).
//
// Thread: any (reads the spec only).
#pragma once

#include "graph/node.h"

#include <QString>

namespace kg::ui {

inline const QString kOnOff = QStringLiteral("on/off");

// The unit of `type`'s output `output` by the rule above; "" when out of range.
QString outputUnit(const NodeTypeInfo& type, int output);

// The rule above applied to one description ("" when it names no unit).
QString unitFromDescription(const QString& description);

} // namespace kg::ui
