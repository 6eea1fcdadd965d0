// Motion channels (BVH spelling) and the Euler conventions of mocap files.
//
// A rotation channel turns about one coordinate axis of the joint's parent frame by
// an angle in DEGREES, right-handed (positive = counter-clockwise looking down the
// axis towards the origin). A joint lists its rotation channels in some order; how
// that list composes into one rotation is the file format's convention:
//
//   IntrinsicAsListed (BVH):  channels "Zrotation Yrotation Xrotation" with angles
//       (z, y, x) give R = Rz(z) * Ry(y) * Rx(x): each rotation turns about the axis
//       as already turned by the ones before it. R maps child offsets into the
//       parent frame (p_parent = R * p_child + translation).
//   ExtrinsicAsListed (Acclaim ASF/AMC): "rx ry rz" are turns about the FIXED axes
//       in the order listed, x first, so R = Rz(z) * Ry(y) * Rx(x) again; the same
//       matrix as the BVH list read backwards.
//
// Thread: pure functions; any thread.
#pragma once

#include "graph/value_types.h"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace kg::mocap {

enum class Channel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

inline bool isRotation(Channel c) { return c >= Channel::Xrotation; }
inline bool isPosition(Channel c) { return c <= Channel::Zposition; }
// 0 = x, 1 = y, 2 = z.
inline int axisOf(Channel c) { return static_cast<int>(c) % 3; }
inline Channel rotationChannel(int axis) { return static_cast<Channel>(3 + axis); }
inline Channel positionChannel(int axis) { return static_cast<Channel>(axis); }

// "Xposition" ... "Zrotation", as BVH writes them.
const char* bvhChannelName(Channel c);
// Case-sensitive BVH names; nullopt for anything else.
std::optional<Channel> channelFromBvhName(std::string_view name);

enum class EulerConvention : std::uint8_t { IntrinsicAsListed, ExtrinsicAsListed };

// Rotation about one axis (0, 1, 2) by an angle in degrees.
Quat axisRotation(int axis, double degrees);

// Composes rotations about `axes[i]` by `degrees[i]` under the given convention.
// Sizes must match; an empty list is the identity.
Quat composeRotations(std::span<const int> axes, std::span<const double> degrees, EulerConvention convention);

// Three DISTINCT axes (a, b, c) and the angles (degrees) with
// q = Ra(angles[0]) * Rb(angles[1]) * Rc(angles[2]) (intrinsic, as BVH lists them).
// Of the two solutions and their 360-degree wraps, returns the one nearest `near`
// (pass the previous frame's angles for curves without jumps; zeros otherwise).
// Precondition: axes distinct, each 0..2.
std::array<double, 3> decomposeIntrinsic(const Quat& q, const std::array<int, 3>& axes,
                                         const std::array<double, 3>& near = {0.0, 0.0, 0.0});

} // namespace kg::mocap
