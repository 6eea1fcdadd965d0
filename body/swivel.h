// The swivel angle of a two-bone limb (the paper's IK up vector, METHOD.md §3).
//
// For root R, mid joint M and effector E: a = unit(E - R); d = the direction of M
// from the axis, in the plane orthogonal to a; r = the limb's reference direction
// (fixed in the root segment's frame) projected onto that plane. The swivel is
//   phi = sign * atan2(((r x d) . a), (r . d))     radians, in (-pi, pi]
// with sign fixed per limb so that moving the mid joint OUTWARD (away from the
// body's midline) is positive on every limb.
//
// References (segment frames: +x left, +y up, +z forward):
//   legs: primary P = waist +z (forward), fallback F0 = waist -y (down)
//   arms: primary P = chest -y (down),    fallback F0 = chest +z (forward)
// Near the poles of P (limb axis a nearly parallel to P) the projected primary is
// undefined. As a approaches +P from direction t, the projection tends to -t; as it
// approaches -P, to +t. The fallback in effect is F = -sign(a . P) * F0: for arms
// -z near "hanging" and +z near "overhead", for legs +y near "straight forward" and
// -y near "straight back" -- exactly the limits for a limb coming from its usual
// pose (arm forward, leg down), so the blend is continuous there. F flips where a is
// orthogonal to P, where the primary alone is used, so the flip is invisible.
// Blend: with s = |P projected| (the sine of the angle between P and a),
// w = smoothstep(sin 10 deg, sin 25 deg, s); r = unit(w unit(P_p) + (1 - w) unit(F_p)).
// Where that sum vanishes the fallback alone is used. A field of references on the
// sphere must be singular somewhere: here it is where a limb passes over a pole the
// other way (an arm swung back over the head, a leg kicked back past horizontal).
//
// UA (the paper's variable, degrees) = phi - phi0, with phi0 the swivel in the
// calibration pose; phi0 = 0 gives the absolute swivel.
// Thread: pure functions, any thread, no allocation.
#pragma once

#include "skeleton.h"

namespace kg::body {

struct SwivelReference {
    Vec3 primary_ls;     // in the root segment's frame (chest for arms, waist for legs)
    Vec3 fallback_ls;
    double sign;         // +1 or -1: outward positive
};

SwivelReference swivelReference(Limb limb);

// Unit vector orthogonal to unit `axis`, from the blended references (world space).
Vec3 referenceInPlane(const Vec3& axis, const Vec3& primary, const Vec3& fallback);

// phi in radians. Returns 0 for a straight limb (mid on the axis) or a zero-length one.
double swivelAngle(const Vec3& root, const Vec3& mid, const Vec3& end, const Vec3& primary_ws,
                   const Vec3& fallback_ws, double sign);

// The swivel (phi, radians) of the plane through the limb axis root -> end that
// contains the direction `pole` (world; any length): where a mid joint pulled toward
// the pole lies. `segmentRotation`: the root segment's (chest for arms, waist for
// legs) world rotation, for the references. False, *phi untouched, when there is no
// such plane: a zero axis or pole, or a pole within ~0.06 deg of the axis.
bool poleSwivelAngle(Limb limb, const Vec3& root, const Vec3& end, const Vec3& pole, const Quat& segmentRotation,
                     double* phi);

// The mid joint's distance from the root -> effector axis of a two-bone limb with
// bones `upper` and `lower` and the effector `reach` from the root (metres; 0 for a
// straight, out-of-reach or degenerate limb): how far a swivel error moves the mid
// joint (2 r sin(error / 2)), and how well a swivel is defined at all.
double limbRadius(double upper, double lower, double reach);

// Convenience: phi of `limb` in `pose`, the references taken from the pose's chest or
// waist rotation.
double swivelAngle(const Pose& pose, Limb limb);

} // namespace kg::body
