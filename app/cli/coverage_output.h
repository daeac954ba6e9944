#pragma once

#include "document/plan.h"
#include "planning/coverage.h"
#include "planning/inspection_zone.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>

namespace geocover::cli {

/// The coverage evaluation options shared by `coverage` and `auto`.
class CoverageCliOptions {
public:
    CoverageCliOptions();
    void addTo(QCommandLineParser& parser) const;
    planning::CoverageOptions options(const QCommandLineParser& parser) const;
    /// The inspection zone from --zone: `outer` (the default zone: an open sheet's every face,
    /// a thin solid's outer skin, the other skin when flipped), `all`, or a zone file (JSON
    /// with a "zone" array of [begin, end) face ranges, as the .cppproj stores it).
    planning::FaceMask zone(const QCommandLineParser& parser, const geometry::PanelMesh& mesh,
                            bool flipped, double sharpAngleDeg) const;

private:
    QCommandLineOption m_maxIncidence, m_depthTolerance, m_noOcclusion, m_zone;
};

/// coverage, covered_area_mm2, area_mm2 (= zone_area_mm2), coverable_area_mm2,
/// coverable_coverage, viewpoints, mean_overlap, histogram, uncovered and uncoverable regions.
QJsonObject coverageToJson(const planning::CoverageResult& result);

/// A plan set of planned nodes (automatic coverage, gap filling): name, start at the first
/// node, start angle, the criterion (or "gap-fill") and the node count.
document::ViewpointSet planSet(const QString& name, std::vector<planning::Node> nodes,
                               double angleDeg, const QString& criterion);

/// The ideal viewpoint count of a zone: its area over one footprint at pf 1 (the paper's).
double idealViewpoints(const planning::CoverageResult& result, const planning::CameraModel& camera);

} // namespace geocover::cli
