#include "foot_sensor.h"

#include <algorithm>

namespace kg::body {

bool footSensorUsable(const TrackerSample& s) noexcept
{
    if (!s.valid || !s.pose.position.allFinite() || !s.pose.rotation.coeffs().allFinite())
        return false;
    const double n = s.pose.rotation.norm();
    return n > 1e-6;
}

Vec3 calibratedFootSensorOffset(FootSensorCalibration mode, const Transform& pose, const Vec3& given,
                                const Vec3& stanceAnkle, double ankleY) noexcept
{
    const Quat sensor = pose.rotation.normalized();
    switch (mode) {
    case FootSensorCalibration::None:
        break;
    case FootSensorCalibration::Floor: {
        const double rise = ankleY - (sensor * given + pose.position).y();
        return given + sensor.conjugate() * Vec3(0.0, rise, 0.0);
    }
    case FootSensorCalibration::Stance:
        return sensor.conjugate() * (stanceAnkle - pose.position);
    }
    return given;
}

void updateFootSensorOffset(FootSensorTrack& t, FootSensorCalibration mode, const Transform& pose, const Vec3& given,
                            const Vec3& stanceAnkle, double ankleY) noexcept
{
    if (!t.calibrated) {
        t.offset = calibratedFootSensorOffset(mode, pose, given, stanceAnkle, ankleY);
        t.correction = t.offset - given;
    } else if (mode != FootSensorCalibration::Stance) {
        t.offset = given + t.correction;
    }
}

FootSensorFrame followFootSensor(FootSensorTrack& t, const Transform& pose, const Quat& heading,
                                 const Vec3& heldAnkle, const Quat& heldRotation, bool blendIn, double dt,
                                 double blendTime, double plantedSpeed) noexcept
{
    const Quat sensor = pose.rotation.normalized();
    const Vec3 ankle = sensor * t.offset + pose.position;
    if (!t.calibrated) {
        t.rotationOffset = (sensor.conjugate() * heading).normalized();
        t.calibrated = true;
    }
    const double length = std::max(blendTime, 1e-6);
    if (!t.present && blendIn) {
        t.returnLeft = length;
        t.returnFrom = heldAnkle;
        t.returnFromRotation = heldRotation;
    }
    const double speed = t.present && dt > 0 ? (ankle - t.lastAnkle).norm() / dt : 0.0;
    t.present = true;
    t.lastAnkle = ankle;
    FootSensorFrame out;
    out.ankle = ankle;
    out.rotation = (sensor * t.rotationOffset).normalized();
    out.planted = speed < plantedSpeed;
    if (t.returnLeft > 0) {
        t.returnLeft -= dt;
        const double u = std::clamp(1.0 - t.returnLeft / length, 0.0, 1.0);
        const double w = u * u * (3 - 2 * u);
        out.ankle = t.returnFrom + w * (ankle - t.returnFrom);
        out.rotation = t.returnFromRotation.slerp(w, out.rotation).normalized();
        out.planted = out.planted && t.returnLeft <= 0;
    }
    return out;
}

} // namespace kg::body
