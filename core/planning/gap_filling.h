#pragma once

#include "planning/coverage.h"
#include "planning/node.h"
#include "planning/viewpoint_filter.h"

#include <functional>
#include <string>
#include <vector>

namespace geocover::planning {

class CoverageModel;

struct GapFillOptions {
    /// Stop once this fraction of the coverable zone is seen (docs/design.md: "complete").
    double targetCoverage = 0.995;
    std::size_t maxViewpoints = 5000;
    /// Candidate centres are uncovered samples thinned to this fraction of the footprint's
    /// narrow side (pf 1) apart.
    double seedSpacingFraction = 0.2;
    /// Rolls tried about each candidate's axis, from the neighbouring grid's image right.
    std::vector<double> rollsDeg = {0.0, 90.0};
    /// Rounds of candidate generation (each round seeds the samples still uncovered).
    int maxRounds = 12;
    /// Only viewpoints it admits are placed (empty: any); with `zone`, only the samples some
    /// admissible candidate sees are seeded (AdmissibleZone::seen; must outlive the call), so
    /// the rounds do not search the unreachable part.
    ViewpointFilter admissible;
    const AdmissibleZone* zone = nullptr;
};

struct GapFillResult {
    /// The added viewpoints as leaf nodes of one set, in a nearest-neighbour visiting order that
    /// starts next to the existing plan's last node: i = 0, 1, … and j = 0. A node's normal is
    /// its viewing direction (the face normal, or a probe's tilt where the panel hides the
    /// normal view), its tangent the image right.
    std::vector<Node> nodes;
    CoverageResult coverage; ///< of the existing and the added viewpoints together
    std::string stopReason;
    double elapsedMs = 0.0;
};

/// Gap filling (docs/design.md): single viewpoints placed by lazy greedy set cover into the
/// uncovered coverable parts of the zone until the target is met or nothing more can be seen.
/// Candidates look at thinned uncovered samples along their normal (or the first free probe
/// direction), rolled to the nearest existing node's image right and by `rollsDeg`.
/// `progress(added, coverableCoverage)` returns false to cancel (throws Cancelled).
GapFillResult fillGaps(const CoverageModel& model, const std::vector<Node>& existing,
                       const GapFillOptions& options = {},
                       const std::function<bool(std::size_t, double)>& progress = {});

/// Pruning: which of the poses the target needs (1 = keep). Repeatedly drops the pose whose
/// own contribution (area no other kept pose sees) is smallest while the rest still see the
/// target fraction of the coverable zone — or all that the full plan sees, when less.
std::vector<std::uint8_t> prunePoses(const CoverageModel& model,
                                     const std::vector<ViewpointPose>& poses,
                                     double targetCoverage);

/// The node a viewpoint looking at surface sample point `p` of face `face` stands for.
Node viewpointNode(const geometry::PanelMesh& mesh, std::int32_t face, const Vec3& p,
                   const ViewpointPose& pose);

/// Nearest-neighbour order of points starting next to `from` (or at the first point).
std::vector<std::size_t> nearestNeighbourOrder(const std::vector<Vec3>& points,
                                               const Vec3* from = nullptr);

} // namespace geocover::planning
