#pragma once

#include "viewport/geometry_batch.h"

#include <vector>

namespace Qt3DCore {
class QEntity;
}

namespace geocover::viewport {

class Materials;

/// The travel path (docs/algorithms.md): a polyline through the viewpoints in visiting order, an
/// arrow head at the middle of every leg, and a ball at the start.
class TravelObject {
public:
    TravelObject(Qt3DCore::QEntity* parent, const Materials& materials);

    void setPath(std::vector<Vec3> points);
    const std::vector<Vec3>& path() const { return m_points; }
    void setVisible(bool visible);
    geometry::Aabb bounds() const;
    std::size_t lineVertexCount() const { return m_lines.vertexCount(); }

    static Rgb pathColour();

private:
    std::vector<Vec3> m_points;
    bool m_visible = true;
    BatchEntity m_lines;
    BatchEntity m_heads;
};

} // namespace geocover::viewport
