#include "ui/view3d/stock_entity.h"

#include "ui/view3d/path_geometry.h"
#include "ui/view3d/scene_nodes.h"

#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QPhongAlphaMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>

#include <algorithm>
#include <vector>

namespace hexamill::ui {

namespace {

/// The outline on the table sits this much above the table top (over the T-slots) [mm].
constexpr float kStockOutlineLiftMm = 1.0f;
/// The fixture's footprint is this share of the stock's: the stock's edges overhang it.
constexpr double kFixtureShare = 0.8;

/// Lines (path vertex format, pathgeometry.h) as a drawable with a flat colour.
Qt3DCore::QEntity *stockLines(Qt3DCore::QEntity *parent, const std::vector<float> &xyz,
                              const QColor &color)
{
    std::vector<float> data;
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        data.insert(data.end(), {xyz[i], xyz[i + 1], xyz[i + 2], 0.0f, 0.0f});
    auto *buffer = new Qt3DCore::QBuffer(parent);
    buffer->setData(floatBytes(data));
    const std::size_t vertices = xyz.size() / 3;
    auto *renderer = new Qt3DRender::QGeometryRenderer(parent);
    renderer->setGeometry(makePathGeometry(buffer, vertices, parent));
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    renderer->setVertexCount(int(vertices));
    auto *material = new LineMaterial(false, parent);
    material->setFlatColor(color);
    return makeEntity(parent, {renderer, material});
}

/// The 12 edges of the unit cube (−0.5 … 0.5).
std::vector<float> unitCubeEdges()
{
    std::vector<float> v;
    for (int axis = 0; axis < 3; ++axis)
        for (int k = 0; k < 4; ++k) {
            float a[3], b[3];
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            a[axis] = -0.5f, b[axis] = 0.5f;
            a[u] = b[u] = k & 1 ? 0.5f : -0.5f;
            a[w] = b[w] = k & 2 ? 0.5f : -0.5f;
            v.insert(v.end(), {a[0], a[1], a[2], b[0], b[1], b[2]});
        }
    return v;
}

/// The square of the unit cube's bottom (z = 0 here: the outline lies on the table).
std::vector<float> unitSquare()
{
    return {-0.5f, -0.5f, 0, 0.5f,  -0.5f, 0, 0.5f,  -0.5f, 0, 0.5f,  0.5f,  0,
            0.5f,  0.5f,  0, -0.5f, 0.5f,  0, -0.5f, 0.5f,  0, -0.5f, -0.5f, 0};
}

} // namespace

StockEntity::StockEntity(Qt3DRender::QLayer *transparent, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent)
{
    m_frameTransform = new Qt3DCore::QTransform(this);
    m_frame = makeEntity(this, {m_frameTransform});

    // The body and its edges share one transform: the unit cube scaled onto the stock.
    m_boxTransform = new Qt3DCore::QTransform(m_frame);
    auto *glass = new Qt3DExtras::QPhongAlphaMaterial(m_frame);
    glass->setDiffuse(QColor(214, 196, 160));
    glass->setAmbient(QColor(120, 108, 84));
    glass->setSpecular(QColor(40, 40, 40));
    glass->setShininess(10.0f);
    glass->setAlpha(0.30f);
    m_box = makeEntity(m_frame,
                       {new Qt3DExtras::QCuboidMesh(m_frame), m_boxTransform, glass, transparent});
    m_edges = stockLines(m_box, unitCubeEdges(), QColor(240, 226, 190));

    m_fixtureTransform = new Qt3DCore::QTransform(m_frame);
    m_fixture = makeEntity(m_frame, {new Qt3DExtras::QCuboidMesh(m_frame), m_fixtureTransform,
                                     makeSolidMaterial(QColor(92, 104, 122), 20.0f, m_frame)});

    m_outlineTransform = new Qt3DCore::QTransform(m_frame);
    auto *outlineHolder = makeEntity(m_frame, {m_outlineTransform});
    m_outline = stockLines(outlineHolder, unitSquare(), QColor(255, 200, 90));
    updateEnabled();
}

StockEntity::~StockEntity() = default;

void StockEntity::setStock(const std::optional<validate::StockBox> &stock,
                           const validate::StockFrame &frame)
{
    m_stock = stock && stock->valid() ? stock : std::nullopt;
    // Work → machine: machine = origin + Rz · (work + local), as the interpreter maps the path.
    QMatrix4x4 m;
    m.translate(toQt(frame.origin));
    m.rotate(float(frame.rotationDeg), 0.0f, 0.0f, 1.0f);
    m.translate(toQt(frame.local));
    m_frameTransform->setMatrix(m);
    m_fixtureHeight = 0.0;
    m_bottomAboveTable = 0.0;
    if (m_stock) {
        m_boxTransform->setTranslation(toQt(0.5 * (m_stock->min + m_stock->max)));
        m_boxTransform->setScale3D(toQt(m_stock->size()));
        placeFixture(*m_stock, frame);
    }
    updateEnabled();
}

void StockEntity::placeFixture(const validate::StockBox &stock, const validate::StockFrame &frame)
{
    // The table top (machine z = 0) in work coordinates: the frame turns about Z only.
    const double tableWorkZ = -(frame.origin.z() + frame.local.z());
    m_bottomAboveTable = stock.min.z() - tableWorkZ;
    m_fixtureHeight = std::max(0.0, m_bottomAboveTable);
    const Eigen::Vector3d mid = 0.5 * (stock.min + stock.max);
    if (m_fixtureHeight > 0.0) {
        m_fixtureTransform->setTranslation(
            toQt(Eigen::Vector3d(mid.x(), mid.y(), tableWorkZ + 0.5 * m_fixtureHeight)));
        m_fixtureTransform->setScale3D(toQt(Eigen::Vector3d(
            kFixtureShare * stock.size().x(), kFixtureShare * stock.size().y(), m_fixtureHeight)));
    }
    m_outlineTransform->setTranslation(
        toQt(Eigen::Vector3d(mid.x(), mid.y(), tableWorkZ + kStockOutlineLiftMm)));
    m_outlineTransform->setScale3D(toQt(Eigen::Vector3d(stock.size().x(), stock.size().y(), 1.0)));
}

void StockEntity::setShown(bool shown)
{
    m_shown = shown;
    updateEnabled();
}

void StockEntity::updateEnabled()
{
    const bool on = m_shown && m_stock.has_value();
    m_frame->setEnabled(on);
    m_box->setEnabled(on);
    m_edges->setEnabled(on);
    m_fixture->setEnabled(on && m_fixtureHeight > 0.0);
    // On or above the table: its outline there shows where it stands (or where the fixture
    // must go); a stock below the table has no place on it.
    m_outline->setEnabled(on && m_bottomAboveTable >= -1e-6);
}

} // namespace hexamill::ui
