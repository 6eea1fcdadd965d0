#include "euler.h"

#include <cmath>

namespace kg::body {

Quat quatFromEulerYXZ(const EulerYXZ& e)
{
    const Quat qy(Eigen::AngleAxisd(e.ry, Vec3::UnitY()));
    const Quat qx(Eigen::AngleAxisd(e.rx, Vec3::UnitX()));
    const Quat qz(Eigen::AngleAxisd(e.rz, Vec3::UnitZ()));
    return (qy * qx * qz).normalized();
}

EulerYXZ eulerYXZFromQuat(const Quat& q)
{
    // For R = Ry(a) Rx(b) Rz(c): R12 = -sin b, R02 = sin a cos b, R22 = cos a cos b,
    // R10 = cos b sin c, R11 = cos b cos c.
    const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    EulerYXZ e;
    // cos b from the row and column it scales: accurate near the poles, where
    // asin(-R12) is not.
    const double cb = std::hypot(R(0, 2), R(2, 2));
    e.rx = std::atan2(-R(1, 2), cb);
    if (cb > 1e-7) {
        e.ry = std::atan2(R(0, 2), R(2, 2));
        e.rz = std::atan2(R(1, 0), R(1, 1));
    } else {
        // Gimbal lock: cos b = 0, only a -/+ c is defined; put it all in yaw.
        e.ry = std::atan2(-R(2, 0), R(0, 0));
        e.rz = 0.0;
    }
    return e;
}

} // namespace kg::body
