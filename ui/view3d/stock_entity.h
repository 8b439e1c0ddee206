#pragma once

#include "hexamill/validate/stock.h"

#include <Qt3DCore/QEntity>

#include <optional>

namespace Qt3DCore {
class QBuffer;
class QGeometry;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QLayer;
} // namespace Qt3DRender

namespace hexamill::ui {

/// The stock in the 3D scene: a translucent box with its edges, placed through the work frame
/// (work → machine coordinates, the transform the interpreter applies to the path), the
/// fixture that holds it from the table top up to its bottom, and its outline on the table.
/// What the operator sees: where the part is clamped and where the path runs in it.
///
/// Entity tree: this → workFrame() (transform = the StockFrame: origin + G92, rotation about
/// Z) → box() (a unit cube scaled and moved to the stock, work coordinates) with its edges;
/// the fixture and the outline are children of workFrame() too. Exists without a Qt3D engine
/// (tests check the transforms offscreen).
class StockEntity : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    /// `transparent`: the layer drawn after the opaque scene, sorted back to front.
    explicit StockEntity(Qt3DRender::QLayer *transparent, Qt3DCore::QNode *parent = nullptr);
    ~StockEntity() override;

    /// The stock (work coordinates) and the frame that places it; nullopt: no stock.
    void setStock(const std::optional<validate::StockBox> &stock,
                  const validate::StockFrame &frame);
    /// Shown at all (View ▸ Show Stock).
    void setShown(bool shown);
    bool shown() const { return m_shown; }
    bool hasStock() const { return m_stock.has_value(); }
    const std::optional<validate::StockBox> &stock() const { return m_stock; }

    /// The height of the fixture from the table top (machine z = 0) to the stock's bottom
    /// [mm]; 0 when the stock sits on the table or below it (then no fixture is drawn).
    double fixtureHeightMm() const { return m_fixtureHeight; }

    Qt3DCore::QEntity *workFrame() const { return m_frame; }
    Qt3DCore::QTransform *workFrameTransform() const { return m_frameTransform; }
    /// The stock body: a unit cube (−0.5 … 0.5) under its transform.
    Qt3DCore::QEntity *box() const { return m_box; }
    Qt3DCore::QTransform *boxTransform() const { return m_boxTransform; }
    Qt3DCore::QEntity *edges() const { return m_edges; }
    /// The fixture: a unit cube under its transform (disabled when there is none).
    Qt3DCore::QEntity *fixture() const { return m_fixture; }
    Qt3DCore::QTransform *fixtureTransform() const { return m_fixtureTransform; }
    /// The stock's outline on the table top.
    Qt3DCore::QEntity *outline() const { return m_outline; }

private:
    void updateEnabled();
    void placeFixture(const validate::StockBox &stock, const validate::StockFrame &frame);

    std::optional<validate::StockBox> m_stock;
    double m_fixtureHeight = 0.0;
    double m_bottomAboveTable = 0.0; ///< [mm], < 0: the stock reaches into the table
    bool m_shown = true;
    Qt3DCore::QEntity *m_frame = nullptr, *m_box = nullptr, *m_edges = nullptr,
                      *m_fixture = nullptr, *m_outline = nullptr;
    Qt3DCore::QTransform *m_frameTransform = nullptr, *m_boxTransform = nullptr,
                         *m_fixtureTransform = nullptr, *m_outlineTransform = nullptr;
};

} // namespace hexamill::ui
