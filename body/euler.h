// The paper's rotation variables Rx, Ry, Rz (METHOD.md, DESIGN.md conventions).
//
// World frame: right-handed, y up. Euler order "YXZ", intrinsic:
//   R = Ry(ry) * Rx(rx) * Rz(rz)
// i.e. yaw about the vertical axis first, then pitch about the rotated x axis, then
// roll about the rotated z axis. Ry is the heading the state classifiers use.
// Ranges: ry, rz in (-pi, pi], rx in [-pi/2, pi/2]. At rx = +-pi/2 (gimbal lock)
// rz is set to 0 and the whole turn goes to ry. Radians in, radians out.
#pragma once

#include "graph/value_types.h"

namespace kg::body {

struct EulerYXZ {
    double rx = 0.0;   // pitch
    double ry = 0.0;   // yaw (heading about +y)
    double rz = 0.0;   // roll
};

Quat quatFromEulerYXZ(const EulerYXZ& e);
EulerYXZ eulerYXZFromQuat(const Quat& q);

} // namespace kg::body
