#pragma once

#include "viewport/cell_views.h"
#include "viewport/geometry_batch.h"

#include <optional>

namespace Qt3DCore {
class QEntity;
}

namespace geocover::viewport {

class Materials;

/// The view object of the robot cell: the robot's link shapes (boxes, cylinders, spheres
/// tessellated into one lit triangle batch), the reachability dots at the viewpoints and the
/// base placement map on the floor.
class CellObject {
public:
    CellObject(Qt3DCore::QEntity* parent, const Materials& materials);

    void setRobot(std::optional<RobotView> robot);
    void setReachMarkers(std::vector<ReachMarker> markers, double radiusMm);
    void setBaseMap(std::optional<BaseMapView> map);

    bool hasRobot() const { return m_robotShown; }
    std::size_t robotVertexCount() const { return m_robot.vertexCount(); }
    std::size_t markerVertexCount() const { return m_markers.vertexCount(); }
    std::size_t baseMapVertexCount() const { return m_map.vertexCount(); }
    const std::vector<ReachMarker>& markers() const { return m_markerData; }
    geometry::Aabb bounds() const;

private:
    BatchEntity m_robot;
    BatchEntity m_markers;
    BatchEntity m_map;
    bool m_robotShown = false;
    std::vector<ReachMarker> m_markerData;
    geometry::Aabb m_robotBounds, m_markerBounds, m_mapBounds;
};

/// Appends a box, cylinder or sphere posed in the world to `batch` (flat-shaded boxes, smooth
/// cylinder sides with closed caps).
void addPrimitive(TriangleBatch& batch, const RobotPrimitive& shape, const Rgb& colour);

} // namespace geocover::viewport
