#pragma once

#include "planning/camera_model.h"
#include "planning/cancel.h"
#include "planning/viewpoint.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning {

class CoverageModel;

struct CoverageOptions {
    /// Largest angle between the surface normal and the direction to the camera.
    double maxIncidenceDeg = 60.0;
    /// Accepted depth band along the axis: [d0·(1−tol), d0·(1+tol)].
    double depthTolerance = 0.25;
    /// 0 = automatic: about min(ph, pv) / 8 at pf 1; triangles larger than this are subdivided
    /// into sample points.
    double sampleSpacingMm = 0.0;
    bool checkOcclusion = true;
    /// false: a point is seen only from the side its face normal points to (the inspected side).
    bool bothSides = false;
    /// The inspected side is the one opposite to the face normals (the document's "flip outer
    /// side"; the same flag node insertion takes).
    bool flipOuterSide = false;
    /// The inspection zone: per face, 0 leaves the face out of the evaluated area (it still
    /// occludes), e.g. the back skin and side walls of a panel exported as a solid; empty: every
    /// face counts. See inspection_zone.h for the default zone.
    std::vector<std::uint8_t> faceMask;

    bool operator==(const CoverageOptions&) const = default;
};

/// A connected patch of (mostly) uncovered faces.
struct UncoveredRegion {
    double areaMm2 = 0.0;         ///< uncovered area of the patch's faces
    Vec3 centroid = Vec3::Zero(); ///< area-weighted; may lie off a curved surface
    std::int32_t seedFace = -1;   ///< the patch's face closest to the centroid (a start point)
    std::size_t faceCount = 0;
};

/// The heat map at sample resolution on a face cut into several samples (a long CAD triangle):
/// the face is cut k × k like the samples, into k² congruent sub-triangles (subTriangle), and
/// `views` holds one entry each: how many viewpoints see its sample, or kUncoverableViews.
struct FaceSampleHeat {
    std::int32_t face = -1;
    std::int32_t k = 1;
    std::vector<std::uint16_t> views;
};
inline constexpr std::uint16_t kUncoverableViews = 0xFFFF;

struct CoverageResult {
    double areaMm2 = 0.0, coveredAreaMm2 = 0.0; ///< area of the zone, and of its covered part
    double coverage = 0.0;    ///< coveredArea / area, 0..1
    /// The part of the zone some admissible viewpoint can see (the probe set's, plus whatever
    /// the plan itself sees), and the fraction of it that is covered (coverableCoverage).
    double coverableAreaMm2 = 0.0;
    double coverableCoverage = 0.0;
    double meanOverlap = 0.0; ///< area-weighted mean number of viewpoints seeing a covered point
    /// [k] = area seen by exactly k viewpoints, k = 0..min(max views, 15) (at least 0 and 1);
    /// the last bucket holds everything seen at least that often.
    std::vector<double> overlapHistogramMm2;
    std::vector<float> faceCoverage; ///< per face: covered fraction of its area 0..1
    /// Per face: max number of viewpoints seeing any of its sample points (heat map).
    std::vector<std::uint16_t> faceViewCount;
    /// Per face: fraction of its area that no admissible viewpoint can see (0 outside the zone).
    std::vector<float> faceUncoverable;
    /// Per face: 1 when the face is in the zone (was evaluated).
    std::vector<std::uint8_t> faceInZone;
    /// Connected patches (face adjacency through twins) of faces whose coverable area is less
    /// than half covered, largest first; their area counts the uncovered coverable part only.
    std::vector<UncoveredRegion> uncovered;
    /// Connected patches of faces that are mostly uncoverable, largest first.
    std::vector<UncoveredRegion> uncoverable;
    /// The faces of the zone with more than one sample, so a coarse tessellation's heat map can
    /// be drawn by sample, not by triangle (a triangle's colour is its best-seen sample's).
    std::vector<FaceSampleHeat> sampleHeat;
    std::size_t viewpoints = 0, samples = 0;
};

/// Sub-triangle `index` (0 ≤ index < k²) of a face cut k × k: its corners as barycentric
/// weights (of the face's corners 1 and 2). Row by row from corner 0, upright then upside-down.
std::array<std::array<double, 2>, 3> subTriangle(std::int32_t k, std::int32_t index);
/// The sub-triangle of a face cut k × k holding the point of barycentric weights (s, t).
std::int32_t subTriangleAt(std::int32_t k, double s, double t);

/// A sample point is covered by a viewpoint when it lies inside the full field of view, its
/// depth along the axis is in the band, the incidence is at most the limit (on the side its
/// normal points to unless bothSides), and the segment to the camera is free. keepGoing(progress)
/// is polled between batches of viewpoints; returning false throws Cancelled. Throws InputError
/// for options, camera or poses out of range. Deterministic for any thread count.
CoverageResult evaluateCoverage(const geometry::PanelMesh& mesh,
                                const std::vector<ViewpointPose>& viewpoints,
                                const CameraModel& camera, const CoverageOptions& options = {},
                                const std::function<bool(double progress)>& keepGoing = {});
/// The same on a prepared model (its mesh, camera and options): what an evaluation costs once
/// the samples exist, e.g. kept by a CoverageModelCache between evaluations of one panel. The
/// result is the one the overload above gives for the model's inputs, sample for sample.
CoverageResult evaluateCoverage(const CoverageModel& model,
                                const std::vector<ViewpointPose>& viewpoints,
                                const std::function<bool(double progress)>& keepGoing = {});

/// What a face shows in the heat map (the legend's entries).
enum class HeatClass { OutsideZone, Uncoverable, Uncovered, Once, Twice, ThreeOrMore };

/// Colours of the heat map classes: outside the zone neutral grey, uncoverable violet,
/// uncovered red, seen once light green, twice green, three times and more blue — none of them
/// the saved sets' yellow or the footprints' cyan, and uncovered never looks like shading.
std::array<std::uint8_t, 3> heatmapColour(HeatClass heatClass);
/// The class of a view count inside the zone (0 = uncovered; kUncoverableViews = uncoverable).
HeatClass heatClassOf(std::uint16_t viewCount);
/// The colour of a view count inside the zone.
std::array<std::uint8_t, 3> heatmapColour(std::uint16_t viewCount);
/// Per face, the class the heat map shows: outside the zone, mostly uncoverable, or by the most
/// views any of its samples gets. The zone is the result's own (faceInZone) unless a mask is
/// given.
std::vector<HeatClass> heatClasses(const CoverageResult& result,
                                   const std::vector<std::uint8_t>& faceMask = {});

} // namespace geocover::planning
