#include "segment_frames.h"

namespace kg::capture {

Quat rotationFromAxes(const Vec3& x, const Vec3& y, const Vec3& z)
{
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = z;
    return Quat(m).normalized();
}

Transform segmentFrame(const Vec3& origin, const Vec3& left, const Vec3& up0)
{
    const double ln = left.norm();
    if (ln < 1e-12)
        return Transform{origin, Quat::Identity()};
    const Vec3 x = left / ln;
    const Vec3 zRaw = x.cross(up0);
    const double zn = zRaw.norm();
    if (zn < 1e-12)
        return Transform{origin, Quat::Identity()};
    const Vec3 z = zRaw / zn;
    const Vec3 y = z.cross(x);
    return Transform{origin, rotationFromAxes(x, y, z)};
}

Transform toolFrame(const Vec3& leftWrist, const Vec3& rightWrist, double gripLeft, const Vec3& chestForward,
                    const Vec3& chestDown)
{
    const Vec3 shaft = rightWrist - leftWrist;
    const double sn = shaft.norm();
    const Vec3 y = sn > 1e-12 ? Vec3(shaft / sn) : Vec3(Vec3::UnitY());
    Vec3 z = chestForward - chestForward.dot(y) * y;
    if (z.norm() < 0.02 * chestForward.norm())   // shaft within ~1 degree of forward
        z = chestDown - chestDown.dot(y) * y;
    if (z.norm() < 1e-12)
        z = y.unitOrthogonal();
    z.normalize();
    const Vec3 x = y.cross(z);
    return Transform{leftWrist - gripLeft * y, rotationFromAxes(x, y, z)};
}

} // namespace kg::capture
