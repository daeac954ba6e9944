#pragma once

#include "planning/viewpoint.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace geocover::planning {

class CoverageModel;

/// Which viewpoints a plan may use, e.g. the ones the project's robot cell reaches
/// (robot::reachableViewpoints). Poses in the coverage model's (the panel's) frame. Called from
/// many threads at once, so it must be thread-safe; empty: every viewpoint is admissible.
/// Honoured by gap filling, the automatic grids (an inadmissible node is dropped, the others
/// keep their i, j) and the optimiser's candidates (docs/design.md, "Reachable coverage").
using ViewpointFilter = std::function<bool(const ViewpointPose&)>;

/// The part of the coverable zone some admissible candidate sees: the probe poses of thinned
/// coverable samples (CoverageModel::poseAt with the filter), each the first probe that is free
/// and admissible, and what it sees. What no such candidate sees is "unreachable": a plan under
/// the filter cannot cover it (short of a pose the probes do not try).
struct AdmissibleZone {
    std::vector<std::uint8_t> seen; ///< per sample: an admissible candidate sees it
    /// The candidates that saw something: gap filling and the optimiser offer them too, so
    /// what the zone counts as reachable is what they can place.
    struct Candidate {
        ViewpointPose pose;
        std::uint32_t sample = 0; ///< the sample it looks at
    };
    std::vector<Candidate> candidates;
    double coverableAreaMm2 = 0.0;
    double admissibleAreaMm2 = 0.0; ///< of the coverable zone, seen by an admissible candidate
    std::size_t probesTried = 0;    ///< filter calls
    std::size_t probesAdmitted = 0;
    double elapsedMs = 0.0;

    /// The target for a plan under the filter: `target` of the admissible part, as the
    /// fraction of the coverable zone the planners count (1 when the zone is empty).
    double restrictedTarget(double target) const;
};

/// Computes the admissible zone over samples thinned to `spacingFraction` of the footprint's
/// narrow side (at pf 1). `keepGoing` polled between batches; false throws Cancelled.
AdmissibleZone admissibleZone(const CoverageModel& model, const ViewpointFilter& admissible,
                              double spacingFraction = 0.25,
                              const std::function<bool()>& keepGoing = {});

/// What a plan under a filter achieved (the planners' CoveragePlan::admissible).
struct AdmissibleCoverage {
    double coverableAreaMm2 = 0.0;
    /// Of the coverable zone: seen by an admissible candidate or by the plan.
    double admissibleAreaMm2 = 0.0;
    double coveredAreaMm2 = 0.0;     ///< of the coverable zone, by the plan (existing included)
    double zoneAreaMm2 = 0.0;        ///< the admissible zone (AdmissibleZone::admissibleAreaMm2)
    double zoneCoveredAreaMm2 = 0.0; ///< of it, covered by the plan
    std::size_t probesTried = 0, probesAdmitted = 0;
    double zoneMs = 0.0; ///< computing the admissible zone

    /// The coverable zone no admissible candidate sees.
    double unreachableAreaMm2() const { return coverableAreaMm2 - admissibleAreaMm2; }
    /// Of the admissible zone, the covered share (1 when it is empty): what the planners'
    /// target counts under a filter.
    double admissibleCoverage() const {
        return zoneAreaMm2 > 0.0 ? zoneCoveredAreaMm2 / zoneAreaMm2 : 1.0;
    }
};

/// The figures of `poses` (every viewpoint of the plan) against the admissible zone.
AdmissibleCoverage admissibleCoverage(const CoverageModel& model, const AdmissibleZone& zone,
                                      const std::vector<ViewpointPose>& poses);

} // namespace geocover::planning
