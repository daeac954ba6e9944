#pragma once

#include "report/report_data.h"

namespace geocover::report {

/// How the covered part of the zone is seen: per covered face (area-weighted), the incidence
/// angle and the depth along the optical axis from the camera that frames the face's centroid
/// most centrally. Occlusion is not tested again here: evaluateCoverage already decided which
/// faces are covered; this only says from how far and how obliquely.
struct ViewingStatistics {
    Distribution incidenceDeg; ///< 0..90° in 5° bins
    Distribution standoffMm;   ///< the depth band d0·(1 ± tol) in 10 bins
};

ViewingStatistics viewingStatistics(const geometry::PanelMesh& mesh,
                                    const planning::CoverageResult& coverage,
                                    const std::vector<planning::ViewpointPose>& viewpoints,
                                    const planning::CameraModel& camera,
                                    const planning::CoverageOptions& options);

} // namespace geocover::report
