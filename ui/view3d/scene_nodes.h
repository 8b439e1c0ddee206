#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QVector2D>
#include <QVector3D>
#include <Qt3DRender/QMaterial>

#include <Eigen/Core>
#include <vector>

namespace Qt3DCore {
class QBuffer;
class QComponent;
class QEntity;
class QGeometry;
class QNode;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QParameter;
} // namespace Qt3DRender

namespace hexamill::ui {

/// Unlit material for lines and points in the path vertex format (pathgeometry.h: position,
/// distance, class): colours by class (flat: a chord takes its end vertex's class, as
/// OpenGL's provoking vertex is the last; gap vertices are never drawn), draws everything
/// before `executedDistance` in the executed colour, dashes by distance, or one flat colour.
/// Shaders for Qt3D's RHI renderer (GLSL 450) and for its OpenGL renderer (GLSL 1.50 core).
class LineMaterial : public Qt3DRender::QMaterial
{
    Q_OBJECT

public:
    /// `onTop`: drawn over everything already in the frame (depth test always passes).
    explicit LineMaterial(bool onTop = false, Qt3DCore::QNode *parent = nullptr);

    /// Colours of PathClass::Normal, SmallMargin and Violation.
    void setClassColors(const QColor &normal, const QColor &smallMargin, const QColor &violation);
    void setExecutedColor(const QColor &color);
    /// Vertices with a distance below this are drawn executed [mm]; < 0: nothing executed.
    void setExecutedDistance(float distanceMm);
    /// Dash period along the path [mm] (half dash, half gap); 0 = solid.
    void setDashLength(float lengthMm);
    /// One colour for everything (alpha 0 = colour by class).
    void setFlatColor(const QColor &color);
    /// Shift on the screen in normalised device coordinates (to draw a line thicker by
    /// drawing it again one pixel aside).
    void setScreenOffset(const QVector2D &ndc);
    /// Point size [px] when drawing points.
    void setPointSize(float pixels);

    float executedDistance() const { return m_executed; }

private:
    Qt3DRender::QParameter *parameter(const char *name, const QVariant &value);

    Qt3DRender::QParameter *m_normal, *m_small, *m_violation, *m_executedColor, *m_flat;
    Qt3DRender::QParameter *m_executedDistance, *m_dash, *m_offset, *m_pointSize;
    float m_executed = -1.0f;
};

/// A colour as the vec4 the shaders take.
QVector4D colorVector(const QColor &color);

/// A QGeometry over a buffer in the path vertex format (kPathFloatsPerVertex floats).
Qt3DCore::QGeometry *makePathGeometry(Qt3DCore::QBuffer *buffer, std::size_t vertexCount,
                                      Qt3DCore::QNode *parent);
/// A QGeometry over a buffer of position + normal floats (kSurfaceFloatsPerVertex).
Qt3DCore::QGeometry *makeSurfaceGeometry(Qt3DCore::QBuffer *buffer, std::size_t vertexCount,
                                         Qt3DCore::QNode *parent);
/// Bytes of a float array (an empty one: 16 zero floats, so that Qt3D has data to upload).
QByteArray floatBytes(const float *data, std::size_t count);
template<typename Vector>
QByteArray floatBytes(const Vector &data)
{
    return floatBytes(data.data(), data.size());
}

/// A lit material with the ambient term a share of the diffuse colour, so shaded sides stay
/// readable.
Qt3DRender::QMaterial *makeSolidMaterial(const QColor &diffuse, float shininess,
                                         Qt3DCore::QNode *parent, float specular = 0.35f,
                                         float ambientShare = 0.35f);

/// An entity with the given components, parented to `parent`.
Qt3DCore::QEntity *makeEntity(Qt3DCore::QEntity *parent,
                              std::initializer_list<Qt3DCore::QComponent *> components);

/// A transform that maps the mesh axis Y (Qt3D's cylinder and cone axis) onto `axis` with
/// the mesh centre at `centre` and scale `lengthScale` along the axis.
void placeAlong(Qt3DCore::QTransform *transform, const Eigen::Vector3d &centre,
                const Eigen::Vector3d &axis, double lengthScale = 1.0);

/// The world matrix of an entity: the product of the QTransforms from the root down.
QMatrix4x4 worldMatrix(const Qt3DCore::QEntity *entity);

/// Conversions.
inline QVector3D toQt(const Eigen::Vector3d &v)
{
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}
inline Eigen::Vector3d toEigen(const QVector3D &v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}
Eigen::Matrix4f toEigen(const QMatrix4x4 &m);

} // namespace hexamill::ui
