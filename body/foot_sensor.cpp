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

FootSensorFrame followFootSensor(FootSensorTrack& t, const Transform& pose, const Vec3& offset, const Quat& heading,
                                 const Vec3& heldAnkle, const Quat& heldRotation, bool blendIn, double dt,
                                 double blendTime, double plantedSpeed) noexcept
{
    const Quat sensor = pose.rotation.normalized();
    const Vec3 ankle = sensor * offset + pose.position;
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
