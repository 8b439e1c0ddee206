#pragma once

#include <QMatrix4x4>
#include <QVector3D>

namespace hexamill::ui {

/// A camera orbiting a target point with Z up (machine coordinates): the state behind the 3D
/// view's mouse handling, kept apart from Qt3D so the matrices used for picking are exactly
/// the ones given to the Qt3D camera.
class OrbitCamera
{
public:
    /// Direction from the target to the camera: azimuth from +X towards +Y, elevation above
    /// the XY plane [deg].
    void setAngles(float azimuthDeg, float elevationDeg);
    float azimuthDeg() const { return m_azimuth; }
    float elevationDeg() const { return m_elevation; }

    void setTarget(const QVector3D &target) { m_target = target; }
    QVector3D target() const { return m_target; }
    void setDistance(float mm);
    float distance() const { return m_distance; }
    void setAspectRatio(float aspect) { m_aspect = aspect > 0.0f ? aspect : 1.0f; }
    float aspectRatio() const { return m_aspect; }
    float fieldOfViewDeg() const { return m_fov; } ///< vertical
    float nearPlane() const;
    float farPlane() const;

    QVector3D position() const;
    QVector3D upVector() const { return QVector3D(0.0f, 0.0f, 1.0f); }
    QMatrix4x4 viewMatrix() const;
    QMatrix4x4 projectionMatrix() const;
    QMatrix4x4 viewProjectionMatrix() const { return projectionMatrix() * viewMatrix(); }

    /// Mouse gestures, in pixels of a viewport `heightPx` high.
    void orbit(float dxPx, float dyPx);
    void pan(float dxPx, float dyPx, float heightPx);
    /// Wheel: > 0 zooms in (one notch = 1).
    void zoom(float notches);
    /// Frames the box [lo, hi] from the current direction.
    void fit(const QVector3D &lo, const QVector3D &hi);

private:
    QVector3D m_target{0.0f, 0.0f, 500.0f};
    float m_distance = 3000.0f;
    float m_azimuth = -60.0f, m_elevation = 25.0f;
    float m_aspect = 1.5f;
    float m_fov = 35.0f;
};

} // namespace hexamill::ui
