#include "viewport/view_types.h"

#include "geometry/panel_mesh.h"
#include "planning/coverage.h"
#include "planning/footprint.h"
#include "planning/node.h"

#include <cmath>

namespace geocover::viewport {

HeatMapView makeHeatMapView(const planning::CoverageResult& coverage) {
    HeatMapView heat;
    // By class (docs/algorithms.md): outside the zone, uncoverable, uncovered, seen 1, 2, 3+.
    for (const planning::HeatClass c : planning::heatClasses(coverage))
        heat.colours.push_back(planning::heatmapColour(c));
    // Long CAD triangles by sample, not by triangle (one colour each would look like
    // camouflage): their sub-triangles take their samples' classes.
    heat.detail.reserve(coverage.sampleHeat.size());
    for (const planning::FaceSampleHeat& h : coverage.sampleHeat) {
        FaceDetail d{h.face, h.k, {}};
        d.colours.reserve(h.views.size());
        for (const std::uint16_t views : h.views)
            d.colours.push_back(planning::heatmapColour(views));
        heat.detail.push_back(std::move(d));
    }
    return heat;
}

ViewpointView makeViewpointView(const planning::Node& node, const planning::Footprint* footprint) {
    ViewpointView view;
    view.node = node.position;
    view.pose = node.viewpoint;
    view.geodesic = node.geodesic;
    if (footprint) {
        view.footprint = footprint->outline;
        view.footprintOnSurface = footprint->onSurface;
    }
    return view;
}

SetView makeSetView(const std::vector<planning::Node>& nodes,
                    const std::vector<planning::Footprint>& footprints,
                    const planning::CameraModel& camera) {
    SetView set;
    set.camera = camera;
    set.viewpoints.reserve(nodes.size());
    const bool withFootprints = footprints.size() == nodes.size();
    for (std::size_t k = 0; k < nodes.size(); ++k)
        set.viewpoints.push_back(
            makeViewpointView(nodes[k], withFootprints ? &footprints[k] : nullptr));
    return set;
}

StartFrameView makeStartFrameView(const geometry::PanelMesh& mesh,
                                  const geometry::SurfacePoint& start, const Vec3& normal,
                                  const Vec3& tangent, double lengthMm,
                                  const geometry::TraceOptions& options) {
    StartFrameView frame;
    frame.position = geometry::surfacePosition(mesh, start);
    frame.normal = normal.normalized();
    frame.tangent = (tangent - tangent.dot(frame.normal) * frame.normal).normalized();
    frame.binormal = frame.normal.cross(frame.tangent);
    frame.axisLengthMm = 0.5 * lengthMm;

    auto trace = [&](const Vec3& direction) {
        Polyline line;
        const geometry::TraceResult result =
            geometry::traceGeodesic(mesh, start, direction, lengthMm, options);
        line.reserve(result.polyline.size());
        for (const geometry::TraceCrossing& crossing : result.polyline)
            line.push_back(crossing.position);
        return line;
    };
    const Vec3& t = frame.tangent;
    const Vec3& b = frame.binormal;
    frame.tangentGeodesics = {trace(t), trace(-t)};
    frame.binormalGeodesics = {trace(b), trace(-b)};
    const double s = std::sqrt(0.5);
    frame.diagonalGeodesics = {trace(s * (t + b)), trace(s * (t - b)), trace(s * (-t + b)),
                               trace(s * (-t - b))};
    return frame;
}

} // namespace geocover::viewport
