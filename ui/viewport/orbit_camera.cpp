#include "orbit_camera.h"

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace kg::ui {

void OrbitCamera::setPreset(Preset preset)
{
    switch (preset) {
    case Preset::Front: yaw_ = 0.0f; pitch_ = 5.0f; break;
    case Preset::Side: yaw_ = 90.0f; pitch_ = 5.0f; break;
    case Preset::Top: yaw_ = 0.0f; pitch_ = 89.0f; break;
    }
}

void OrbitCamera::orbit(float yawDegrees, float pitchDegrees)
{
    yaw_ = std::fmod(yaw_ + yawDegrees, 360.0f);
    pitch_ = std::clamp(pitch_ + pitchDegrees, -89.0f, 89.0f);
}

void OrbitCamera::pan(float rightMetres, float upMetres)
{
    const QMatrix4x4 v = view();
    const QVector3D right(v(0, 0), v(0, 1), v(0, 2));   // rows of the view rotation: camera axes in world
    const QVector3D up(v(1, 0), v(1, 1), v(1, 2));
    target_ += right * rightMetres + up * upMetres;
}

void OrbitCamera::zoom(float factor)
{
    if (factor > 0.0f && std::isfinite(factor))
        distance_ = std::clamp(distance_ * factor, 0.2f, 200.0f);
}

void OrbitCamera::frame(const QVector3D& centre, float radius)
{
    target_ = centre;
    const float half = qDegreesToRadians(fov_) * 0.5f;
    distance_ = std::clamp(1.15f * std::max(radius, 0.1f) / std::sin(half), 0.2f, 200.0f);
}

QVector3D OrbitCamera::eye() const
{
    const float y = qDegreesToRadians(yaw_), p = qDegreesToRadians(pitch_);
    return target_ + distance_ * QVector3D(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
}

QMatrix4x4 OrbitCamera::view() const
{
    QMatrix4x4 m;
    // Straight down the up vector is degenerate: pitch is clamped to 89 degrees.
    m.lookAt(eye(), target_, QVector3D(0, 1, 0));
    return m;
}

QMatrix4x4 OrbitCamera::projection(const QSize& pixels) const
{
    QMatrix4x4 m;
    const float aspect = pixels.height() > 0 ? float(pixels.width()) / float(pixels.height()) : 1.0f;
    m.perspective(fov_, aspect, std::max(0.01f, distance_ * 0.01f), distance_ * 20.0f + 20.0f);
    return m;
}

QPointF OrbitCamera::project(const QVector3D& world, const QSize& pixels, bool* inFront) const
{
    const QVector4D clip = projection(pixels) * view() * QVector4D(world, 1.0f);
    if (inFront)
        *inFront = clip.w() > 0.0f;
    const float w = std::abs(clip.w()) > 1e-6f ? clip.w() : 1e-6f;
    const float x = clip.x() / w, y = clip.y() / w;
    return {(x * 0.5 + 0.5) * pixels.width(), (0.5 - y * 0.5) * pixels.height()};
}

float OrbitCamera::metresPerPixel(const QSize& pixels) const
{
    const float half = qDegreesToRadians(fov_) * 0.5f;
    return 2.0f * distance_ * std::tan(half) / float(std::max(1, pixels.height()));
}

} // namespace kg::ui
