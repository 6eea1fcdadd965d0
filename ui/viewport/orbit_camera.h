// The viewport's camera: orbits a target point (yaw about world +y, pitch above the
// floor), pans in the view plane, zooms by distance; presets look at the performer
// from the front (+z, the direction the calibrated performer faces), the side (+x,
// the performer's left) and the top. World metres, y up, degrees.
// Thread: any (a value type); the viewport uses it on the GUI thread.
#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QSize>
#include <QVector3D>

namespace kg::ui {

class OrbitCamera {
public:
    enum class Preset { Front, Side, Top };

    void setPreset(Preset preset);
    // Drags, in degrees / metres / factors (the window maps pixels to these).
    void orbit(float yawDegrees, float pitchDegrees);   // pitch stays within [-89, 89]
    void pan(float rightMetres, float upMetres);         // in the view plane
    void zoom(float factor);                             // distance *= factor, within [0.2, 200] m
    // Looks at a sphere (centre, radius in metres) so that it fills the view.
    void frame(const QVector3D& centre, float radius);
    // Moves the target by `delta` (follow mode: the performer's waist motion).
    void translate(const QVector3D& delta) { target_ += delta; }

    QVector3D target() const { return target_; }
    QVector3D eye() const;
    float distance() const { return distance_; }
    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    float fieldOfView() const { return fov_; }

    QMatrix4x4 view() const;
    QMatrix4x4 projection(const QSize& pixels) const;   // OpenGL convention (no RHI correction)
    // Pixel position (origin top left) of a world point in an image of `pixels`;
    // *inFront false when the point is behind the camera.
    QPointF project(const QVector3D& world, const QSize& pixels, bool* inFront = nullptr) const;
    // Metres in the view plane at the target per pixel (pan and hover scale).
    float metresPerPixel(const QSize& pixels) const;

private:
    QVector3D target_{0.0f, 1.0f, 0.0f};
    float yaw_ = 20.0f;       // 0: camera on +z looking toward -z
    float pitch_ = 10.0f;
    float distance_ = 4.5f;
    float fov_ = 40.0f;       // vertical, degrees
};

} // namespace kg::ui
