#pragma once

#include "viewport/geometry_batch.h"
#include "viewport/view_types.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace Qt3DCore {
class QEntity;
}

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::viewport {

class Materials;

/// The view object of the panel: the shaded surface (smooth within 30° creases, both sides
/// visible, the back side tinted), its feature lines (boundary and sharp edges) and the optional
/// heat map colours: per face, and finer on faces given in detail (long CAD triangles), drawn
/// at sample resolution within a vertex budget.
class PanelObject {
public:
    PanelObject(Qt3DCore::QEntity* parent, const Materials& materials);

    /// nullptr clears the panel.
    void setMesh(std::shared_ptr<const geometry::PanelMesh> mesh);
    const std::shared_ptr<const geometry::PanelMesh>& mesh() const { return m_mesh; }

    /// One colour per face; empty turns the heat map off. Returns false (and shows no heat map)
    /// when the count does not match the panel's faces.
    bool setFaceColours(const std::vector<std::array<std::uint8_t, 3>>& colours,
                        std::vector<FaceDetail> detail = {});
    void setHeatMapVisible(bool visible);
    bool heatMapShown() const;
    /// The per-face colours given (empty: none).
    const std::vector<std::array<std::uint8_t, 3>>& faceColours() const { return m_faceColours; }

    std::size_t surfaceVertexCount() const { return m_surface.vertexCount(); }
    std::size_t featureLineVertexCount() const { return m_features.vertexCount(); }

    /// At most this many sub-triangles are drawn for the detailed faces (a coarser cut beyond).
    static constexpr std::size_t kDetailBudget = 300000;

    /// The default surface colour (front side).
    static Rgb surfaceColour();

private:
    void applyColours();
    /// The surface with the detailed faces cut into coloured sub-triangles.
    TriangleBatch detailBatch() const;

    std::shared_ptr<const geometry::PanelMesh> m_mesh;
    std::vector<std::array<std::uint8_t, 3>> m_faceColours;
    std::vector<FaceDetail> m_detail;
    bool m_detailDrawn = false; ///< the surface batch is the detailed one
    bool m_heatMapVisible = true;
    BatchEntity m_surface;
    BatchEntity m_features;
};

} // namespace geocover::viewport
