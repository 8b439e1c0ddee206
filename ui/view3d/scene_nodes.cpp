#include "ui/view3d/scene_nodes.h"

#include "ui/view3d/path_geometry.h"
#include "ui/view3d/workspace_mesh.h"

#include <QQuaternion>
#include <QVector4D>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QPointSize>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <Eigen/Geometry>

namespace hexamill::ui {

namespace {

// The RHI renderer takes Vulkan-style GLSL 450 (it bakes it for the backend at run time); the
// matrices come in Qt3D's per-command block, whose leading members are fixed.
constexpr char kRhiVertex[] = R"(#version 450
layout(location = 0) in vec3 vertexPosition;
layout(location = 1) in float vertexDistance;
layout(location = 2) in float vertexClass;
layout(location = 0) out float vDistance;
layout(location = 1) flat out float vClass;
layout(std140, binding = 1) uniform qt3d_command_uniforms {
  mat4 modelMatrix;
  mat4 inverseModelMatrix;
  mat4 modelViewMatrix;
  mat3 modelNormalMatrix;
  mat4 inverseModelViewMatrix;
  mat4 mvp;
  mat4 inverseModelViewProjectionMatrix;
};
layout(std140, binding = 2) uniform hexamill_line_uniforms {
  vec4 normalColor;
  vec4 smallMarginColor;
  vec4 violationColor;
  vec4 executedColor;
  vec4 flatColor;
  vec2 screenOffset;
  float executedDistance;
  float dashLength;
  float pointSize;
};
void main()
{
    vDistance = vertexDistance;
    vClass = vertexClass;
    gl_Position = mvp * vec4(vertexPosition, 1.0);
    gl_Position.xy += screenOffset * gl_Position.w;
    gl_PointSize = pointSize;
}
)";

constexpr char kRhiFragment[] = R"(#version 450
layout(location = 0) in float vDistance;
layout(location = 1) flat in float vClass;
layout(location = 0) out vec4 fragColor;
layout(std140, binding = 2) uniform hexamill_line_uniforms {
  vec4 normalColor;
  vec4 smallMarginColor;
  vec4 violationColor;
  vec4 executedColor;
  vec4 flatColor;
  vec2 screenOffset;
  float executedDistance;
  float dashLength;
  float pointSize;
};
void main()
{
    if (vClass > 2.5) // a gap between two stretches of a line strip
        discard;
    if (dashLength > 0.0 && fract(vDistance / dashLength) > 0.5)
        discard;
    vec4 c = vClass > 1.5 ? violationColor : (vClass > 0.5 ? smallMarginColor : normalColor);
    if (vDistance < executedDistance)
        c = executedColor;
    if (flatColor.a > 0.0)
        c = flatColor;
    fragColor = c;
}
)";

constexpr char kGlVertex[] = R"(#version 150 core
in vec3 vertexPosition;
in float vertexDistance;
in float vertexClass;
out float vDistance;
flat out float vClass;
uniform mat4 modelViewProjection;
uniform vec2 screenOffset;
uniform float pointSize;
void main()
{
    vDistance = vertexDistance;
    vClass = vertexClass;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
    gl_Position.xy += screenOffset * gl_Position.w;
    gl_PointSize = pointSize;
}
)";

constexpr char kGlFragment[] = R"(#version 150 core
in float vDistance;
flat in float vClass;
out vec4 fragColor;
uniform vec4 normalColor;
uniform vec4 smallMarginColor;
uniform vec4 violationColor;
uniform vec4 executedColor;
uniform vec4 flatColor;
uniform float executedDistance;
uniform float dashLength;
void main()
{
    if (vClass > 2.5) // a gap between two stretches of a line strip
        discard;
    if (dashLength > 0.0 && fract(vDistance / dashLength) > 0.5)
        discard;
    vec4 c = vClass > 1.5 ? violationColor : (vClass > 0.5 ? smallMarginColor : normalColor);
    if (vDistance < executedDistance)
        c = executedColor;
    if (flatColor.a > 0.0)
        c = flatColor;
    fragColor = c;
}
)";

Qt3DRender::QTechnique *makeTechnique(Qt3DRender::QGraphicsApiFilter::Api api, int major, int minor,
                                      const char *vertex, const char *fragment, bool onTop,
                                      Qt3DCore::QNode *parent)
{
    auto *technique = new Qt3DRender::QTechnique(parent);
    technique->graphicsApiFilter()->setApi(api);
    technique->graphicsApiFilter()->setMajorVersion(major);
    technique->graphicsApiFilter()->setMinorVersion(minor);
    if (api == Qt3DRender::QGraphicsApiFilter::OpenGL)
        technique->graphicsApiFilter()->setProfile(Qt3DRender::QGraphicsApiFilter::CoreProfile);
    auto *key = new Qt3DRender::QFilterKey(technique);
    key->setName(QStringLiteral("renderingStyle"));
    key->setValue(QStringLiteral("forward"));
    technique->addFilterKey(key);

    auto *program = new Qt3DRender::QShaderProgram(technique);
    program->setVertexShaderCode(QByteArray(vertex));
    program->setFragmentShaderCode(QByteArray(fragment));
    auto *pass = new Qt3DRender::QRenderPass(technique);
    pass->setShaderProgram(program);
    if (onTop) {
        auto *depth = new Qt3DRender::QDepthTest(pass);
        depth->setDepthFunction(Qt3DRender::QDepthTest::Always);
        pass->addRenderState(depth);
    }
    if (api == Qt3DRender::QGraphicsApiFilter::OpenGL) {
        // The RHI renderer always takes gl_PointSize (and does not know this state).
        auto *pointSize = new Qt3DRender::QPointSize(pass);
        pointSize->setSizeMode(Qt3DRender::QPointSize::Programmable);
        pass->addRenderState(pointSize);
    }
    technique->addRenderPass(pass);
    return technique;
}

} // namespace

QVector4D colorVector(const QColor &color)
{
    return QVector4D(float(color.redF()), float(color.greenF()), float(color.blueF()),
                     float(color.alphaF()));
}

LineMaterial::LineMaterial(bool onTop, Qt3DCore::QNode *parent)
    : Qt3DRender::QMaterial(parent)
{
    auto *effect = new Qt3DRender::QEffect(this);
    effect->addTechnique(makeTechnique(Qt3DRender::QGraphicsApiFilter::RHI, 1, 0, kRhiVertex,
                                       kRhiFragment, onTop, effect));
    effect->addTechnique(makeTechnique(Qt3DRender::QGraphicsApiFilter::OpenGL, 3, 2, kGlVertex,
                                       kGlFragment, onTop, effect));
    setEffect(effect);

    m_normal = parameter("normalColor", QVector4D(0.3f, 0.7f, 1.0f, 1.0f));
    m_small = parameter("smallMarginColor", QVector4D(1.0f, 0.7f, 0.1f, 1.0f));
    m_violation = parameter("violationColor", QVector4D(1.0f, 0.2f, 0.2f, 1.0f));
    m_executedColor = parameter("executedColor", QVector4D(0.45f, 0.45f, 0.45f, 1.0f));
    m_flat = parameter("flatColor", QVector4D(0.0f, 0.0f, 0.0f, 0.0f));
    m_offset = parameter("screenOffset", QVector2D(0.0f, 0.0f));
    m_executedDistance = parameter("executedDistance", -1.0f);
    m_dash = parameter("dashLength", 0.0f);
    m_pointSize = parameter("pointSize", 1.0f);
}

Qt3DRender::QParameter *LineMaterial::parameter(const char *name, const QVariant &value)
{
    auto *p = new Qt3DRender::QParameter(QString::fromLatin1(name), value, this);
    addParameter(p);
    return p;
}

void LineMaterial::setClassColors(const QColor &normal, const QColor &smallMargin,
                                  const QColor &violation)
{
    m_normal->setValue(colorVector(normal));
    m_small->setValue(colorVector(smallMargin));
    m_violation->setValue(colorVector(violation));
}

void LineMaterial::setExecutedColor(const QColor &color)
{
    m_executedColor->setValue(colorVector(color));
}

void LineMaterial::setExecutedDistance(float distanceMm)
{
    if (distanceMm == m_executed)
        return;
    m_executed = distanceMm;
    m_executedDistance->setValue(distanceMm);
}

void LineMaterial::setDashLength(float lengthMm)
{
    m_dash->setValue(lengthMm);
}

void LineMaterial::setFlatColor(const QColor &color)
{
    m_flat->setValue(colorVector(color));
}

void LineMaterial::setScreenOffset(const QVector2D &ndc)
{
    m_offset->setValue(ndc);
}

void LineMaterial::setPointSize(float pixels)
{
    m_pointSize->setValue(pixels);
}

namespace {

Qt3DCore::QAttribute *addAttribute(Qt3DCore::QGeometry *geometry, Qt3DCore::QBuffer *buffer,
                                   const QString &name, int size, int offsetFloats,
                                   int strideFloats, std::size_t count)
{
    auto *a = new Qt3DCore::QAttribute(geometry);
    a->setName(name);
    a->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    a->setVertexBaseType(Qt3DCore::QAttribute::Float);
    a->setVertexSize(uint(size));
    // Qt3D warns for every empty buffer it is asked to upload ("Buffer has no data to
    // upload"), even behind a disabled entity: an empty buffer holds one zero vertex instead
    // (never drawn: the attribute and renderer counts stay 0).
    if (buffer->data().isEmpty())
        buffer->setData(floatBytes(nullptr, 0));
    a->setBuffer(buffer);
    a->setByteOffset(uint(offsetFloats * int(sizeof(float))));
    a->setByteStride(uint(strideFloats * int(sizeof(float))));
    a->setCount(uint(count));
    geometry->addAttribute(a);
    return a;
}

} // namespace

Qt3DCore::QGeometry *makePathGeometry(Qt3DCore::QBuffer *buffer, std::size_t vertexCount,
                                      Qt3DCore::QNode *parent)
{
    auto *g = new Qt3DCore::QGeometry(parent);
    addAttribute(g, buffer, Qt3DCore::QAttribute::defaultPositionAttributeName(), 3, 0,
                 kPathFloatsPerVertex, vertexCount);
    addAttribute(g, buffer, QStringLiteral("vertexDistance"), 1, 3, kPathFloatsPerVertex,
                 vertexCount);
    addAttribute(g, buffer, QStringLiteral("vertexClass"), 1, 4, kPathFloatsPerVertex, vertexCount);
    return g;
}

Qt3DCore::QGeometry *makeSurfaceGeometry(Qt3DCore::QBuffer *buffer, std::size_t vertexCount,
                                         Qt3DCore::QNode *parent)
{
    auto *g = new Qt3DCore::QGeometry(parent);
    addAttribute(g, buffer, Qt3DCore::QAttribute::defaultPositionAttributeName(), 3, 0,
                 kSurfaceFloatsPerVertex, vertexCount);
    addAttribute(g, buffer, Qt3DCore::QAttribute::defaultNormalAttributeName(), 3, 3,
                 kSurfaceFloatsPerVertex, vertexCount);
    return g;
}

QByteArray floatBytes(const float *data, std::size_t count)
{
    if (count == 0) // see addAttribute(): a zero vertex of any layout, never drawn
        return QByteArray(qsizetype(16 * sizeof(float)), '\0');
    return QByteArray(reinterpret_cast<const char *>(data), qsizetype(count * sizeof(float)));
}

Qt3DRender::QMaterial *makeSolidMaterial(const QColor &diffuse, float shininess,
                                         Qt3DCore::QNode *parent, float specular,
                                         float ambientShare)
{
    auto *m = new Qt3DExtras::QPhongMaterial(parent);
    m->setDiffuse(diffuse);
    m->setAmbient(QColor::fromRgbF(diffuse.redF() * ambientShare, diffuse.greenF() * ambientShare,
                                   diffuse.blueF() * ambientShare));
    m->setSpecular(QColor::fromRgbF(specular, specular, specular));
    m->setShininess(shininess);
    return m;
}

Qt3DCore::QEntity *makeEntity(Qt3DCore::QEntity *parent,
                              std::initializer_list<Qt3DCore::QComponent *> components)
{
    auto *e = new Qt3DCore::QEntity(parent);
    for (Qt3DCore::QComponent *c : components)
        e->addComponent(c);
    return e;
}

void placeAlong(Qt3DCore::QTransform *transform, const Eigen::Vector3d &centre,
                const Eigen::Vector3d &axis, double lengthScale)
{
    const Eigen::Vector3d dir
        = axis.squaredNorm() > 0.0 ? axis.normalized() : Eigen::Vector3d::UnitY();
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), dir);
    transform->setRotation(QQuaternion(float(q.w()), float(q.x()), float(q.y()), float(q.z())));
    transform->setTranslation(toQt(centre));
    transform->setScale3D(QVector3D(1.0f, float(lengthScale), 1.0f));
}

QMatrix4x4 worldMatrix(const Qt3DCore::QEntity *entity)
{
    QMatrix4x4 m;
    for (const Qt3DCore::QEntity *e = entity; e; e = e->parentEntity()) {
        const auto transforms = e->componentsOfType<Qt3DCore::QTransform>();
        if (!transforms.isEmpty())
            m = transforms.front()->matrix() * m;
    }
    return m;
}

Eigen::Matrix4f toEigen(const QMatrix4x4 &m)
{
    Eigen::Matrix4f out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out(r, c) = m(r, c);
    return out;
}

} // namespace hexamill::ui
