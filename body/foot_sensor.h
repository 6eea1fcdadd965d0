// A foot sensor (a 6DOF tracker on the shoe) as body.foot_lock follows it: the
// ankle target and the foot's frame from the sensor's pose, the rotation offset
// calibrated on the first usable sample, the blend back to the sensor after a
// dropout, and the planted flag from the sensed ankle's speed.
//
// Frames and units: world, metres, seconds, y up. The foot frame: +z the foot's
// forward axis, +y up, origin the ankle target.
//   ankle    = pose.apply(offset)          (offset in the sensor's frame, metres)
// The offset (calibratedFootSensorOffset, on the same first usable sample):
//   None    the given offset (measured by the user, or 0 for a sensor on the joint)
//   Floor   the given offset moved along the world vertical so that the ankle is at
//           the ankle's height above the floor (ankleY): the foot is flat in the
//           calibration pose. The horizontal lever (a sensor on the laces sits some
//           10 cm in front of the ankle joint) cannot be seen from a still pose and
//           stays as given.
//   Stance  the whole offset from where the calibration stance puts the ankle
//           (stanceAnkle): right only as far as the body's stance is this
//           performer's; nothing to measure.
//   rotation = pose.rotation * R0,  R0 = pose0.rotation^-1 * heading0
// where pose0 / heading0 are the sample and the pelvis heading frame (the waist's
// yaw only) of the first usable sample: at that moment the foot frame is the pelvis
// heading frame (the run starts in the calibration pose).
// Usable: valid, with a finite position and a finite, non-degenerate rotation;
// anything else is treated as no sample (footSensorUsable).
// Coming back (a usable sample after frames without one, and blendIn): the output
// moves from where the foot was held to the sensor over blendTime seconds
// (smoothstep of the elapsed fraction, as a step of body.foot_lock), the rotation
// by slerp with the same weight; the foot is reported not planted while blending.
// Planted otherwise: the sensed ankle's speed (from the previous usable sample) is
// below plantedSpeed; the first sample after a gap counts as still.
// Thread: pure functions of their arguments and the caller's state; any thread,
// no allocation.
#pragma once

#include "graph/value_types.h"

namespace kg::body {

// Per foot; default-constructed: no sample seen yet. Plain, fixed size (it lives in
// a node's state struct, carried across plan swaps).
struct FootSensorTrack {
    bool calibrated = false;                        // rotationOffset (and offset) set
    Quat rotationOffset = Quat::Identity();         // R0
    Vec3 offset = Vec3::Zero();                     // the ankle in the sensor's frame, in use
    Vec3 correction = Vec3::Zero();                 // calibrated minus given (None, Floor)
    bool present = false;                           // the last frame had a usable sample
    Vec3 lastAnkle = Vec3::Zero();                  // its sensed ankle
    double returnLeft = 0.0;                        // s of the blend back still to go
    Vec3 returnFrom = Vec3::Zero();                 // where the blend back starts
    Quat returnFromRotation = Quat::Identity();
};

struct FootSensorFrame {
    Vec3 ankle = Vec3::Zero();
    Quat rotation = Quat::Identity();
    bool planted = true;
};

bool footSensorUsable(const TrackerSample& s) noexcept;

// The sensor offset of side 0 (left) or 1 (right, x mirrored) from the left foot's.
inline Vec3 footSensorOffset(const Vec3& leftOffset, int side) noexcept
{
    return side == 0 ? leftOffset : Vec3(-leftOffset.x(), leftOffset.y(), leftOffset.z());
}

enum class FootSensorCalibration { None, Floor, Stance };

// The ankle in the sensor's frame, from the calibration sample `pose` (above).
Vec3 calibratedFootSensorOffset(FootSensorCalibration mode, const Transform& pose, const Vec3& given,
                                const Vec3& stanceAnkle, double ankleY) noexcept;

// The offset in use this frame (t.offset): on the calibration sample (!t.calibrated)
// calibratedFootSensorOffset; then, for None and Floor, the given offset (which the
// user may edit) plus what calibration added to it; for Stance the calibrated one.
void updateFootSensorOffset(FootSensorTrack& t, FootSensorCalibration mode, const Transform& pose, const Vec3& given,
                            const Vec3& stanceAnkle, double ankleY) noexcept;

// One frame with a usable sample `pose`; the ankle is pose.apply(t.offset)
// (updateFootSensorOffset first). heading:
// the pelvis heading frame now (the calibration when this is the first usable sample). heldAnkle / heldRotation: the
// foot's target and frame as last output, where the blend back starts when this
// sample ends a gap and blendIn is true (false on a run's first frame: no blend).
FootSensorFrame followFootSensor(FootSensorTrack& t, const Transform& pose, const Quat& heading,
                                 const Vec3& heldAnkle, const Quat& heldRotation, bool blendIn, double dt,
                                 double blendTime, double plantedSpeed) noexcept;

// A frame without a usable sample: the next usable one blends back.
inline void loseFootSensor(FootSensorTrack& t) noexcept
{
    t.present = false;
    t.returnLeft = 0.0;
}

} // namespace kg::body
