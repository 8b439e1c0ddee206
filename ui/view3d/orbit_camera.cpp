#include "ui/view3d/orbit_camera.h"

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

namespace {
constexpr float kMinDistance = 20.0f;    // [mm]
constexpr float kMaxDistance = 50000.0f; // [mm]
constexpr float kMaxElevation = 89.5f;   // straight down would lose the up vector
} // namespace

void OrbitCamera::setAngles(float azimuthDeg, float elevationDeg)
{
    m_azimuth = std::remainder(azimuthDeg, 360.0f);
    m_elevation = std::clamp(elevationDeg, -kMaxElevation, kMaxElevation);
}

void OrbitCamera::setDistance(float mm)
{
    m_distance = std::clamp(mm, kMinDistance, kMaxDistance);
}

float OrbitCamera::nearPlane() const
{
    return std::max(1.0f, m_distance * 0.01f);
}

float OrbitCamera::farPlane() const
{
    return m_distance * 4.0f + 6000.0f;
}

QVector3D OrbitCamera::position() const
{
    const float az = qDegreesToRadians(m_azimuth), el = qDegreesToRadians(m_elevation);
    const QVector3D dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    return m_target + m_distance * dir;
}

QMatrix4x4 OrbitCamera::viewMatrix() const
{
    QMatrix4x4 m;
    m.lookAt(position(), m_target, upVector());
    return m;
}

QMatrix4x4 OrbitCamera::projectionMatrix() const
{
    QMatrix4x4 m;
    m.perspective(m_fov, m_aspect, nearPlane(), farPlane());
    return m;
}

void OrbitCamera::orbit(float dxPx, float dyPx)
{
    setAngles(m_azimuth - 0.35f * dxPx, m_elevation + 0.35f * dyPx);
}

void OrbitCamera::pan(float dxPx, float dyPx, float heightPx)
{
    // Move the target so the point under the cursor follows it (at the target's depth).
    const float mmPerPx
        = 2.0f * m_distance * std::tan(qDegreesToRadians(m_fov) * 0.5f) / std::max(1.0f, heightPx);
    const QVector3D forward = (m_target - position()).normalized();
    const QVector3D right = QVector3D::crossProduct(forward, upVector()).normalized();
    const QVector3D up = QVector3D::crossProduct(right, forward);
    m_target += (-dxPx * right + dyPx * up) * mmPerPx;
}

void OrbitCamera::zoom(float notches)
{
    setDistance(m_distance * std::pow(0.85f, notches));
}

void OrbitCamera::fit(const QVector3D &lo, const QVector3D &hi)
{
    // Target the box centre and back off until every corner is inside the view (with a
    // margin): for a corner at offset o from the target, right/up/forward components x, y, z,
    // it is inside when |x| <= tan(half fov) * (distance + z) (same for y).
    constexpr float kMargin = 0.92f;
    m_target = 0.5f * (lo + hi);
    const float tanV = std::tan(qDegreesToRadians(m_fov) * 0.5f) * kMargin;
    const float tanH = tanV * m_aspect;
    m_distance = 1.0f;
    const QVector3D forward = (m_target - position()).normalized();
    const QVector3D right = QVector3D::crossProduct(forward, upVector()).normalized();
    const QVector3D up = QVector3D::crossProduct(right, forward);
    float distance = kMinDistance;
    for (int k = 0; k < 8; ++k) {
        const QVector3D c(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                          k & 4 ? hi.z() : lo.z());
        const QVector3D o = c - m_target;
        const float z = QVector3D::dotProduct(o, forward);
        distance = std::max(distance, std::abs(QVector3D::dotProduct(o, right)) / tanH - z);
        distance = std::max(distance, std::abs(QVector3D::dotProduct(o, up)) / tanV - z);
        distance = std::max(distance, 1.2f * nearPlane() - z);
    }
    setDistance(distance);
}

} // namespace hexamill::ui
