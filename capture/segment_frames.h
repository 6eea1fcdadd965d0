// The segment frames of a virtual capture (virtual_capture.h gives the rules):
// orthonormal right-handed frames built from joint positions.
// Thread: pure functions; any thread.
#pragma once

#include "graph/value_types.h"

namespace kg::capture {

// A frame with its origin at `origin`, +x along `left` (unit(left)), +z = unit(x × up0)
// and +y = z × x, so +y is up0 made orthogonal to x. Preconditions: left and up0 not
// zero and not parallel (returns the identity rotation then).
Transform segmentFrame(const Vec3& origin, const Vec3& left, const Vec3& up0);

// The tool frame from the hands: +y = unit(rightWrist - leftWrist), origin =
// leftWrist - gripLeft * y, +z = chestForward projected orthogonal to y (chestDown
// instead when chestForward is within about 1 degree of the shaft), x = y × z.
Transform toolFrame(const Vec3& leftWrist, const Vec3& rightWrist, double gripLeft, const Vec3& chestForward,
                    const Vec3& chestDown);

// The world rotation of a frame given by three orthonormal axes (columns).
Quat rotationFromAxes(const Vec3& x, const Vec3& y, const Vec3& z);

} // namespace kg::capture
