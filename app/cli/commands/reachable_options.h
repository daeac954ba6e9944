#pragma once

// `--reachable` for `auto` and `fill`: plan only viewpoints a robot cell reaches, the cell given
// by robot_options' --robot ... (a project's own cell goes through `project run --auto
// --reachable`).
#include "commands/robot_options.h"
#include "document/reachable_viewpoints.h"
#include "planning/viewpoint_filter.h"

#include <QJsonObject>
#include <memory>

namespace geocover::cli {

/// --reachable and the robot cell options (the solver's parameters as --solver-param, since
/// --param is the criterion's).
QList<QCommandLineOption> reachableOptions();
extern const char* const kReachableUsage;

/// The robot cell and its filter.
struct ReachableCell {
    RobotCellArgs cell;
    QString robot;
    std::unique_ptr<document::ReachableViewpoints> viewpoints;
};

/// Null without --reachable (robot options given without it are a UsageError). The cell's
/// world is the mesh's frame; `panel` (that frame) is what the robot must not touch.
std::unique_ptr<ReachableCell> parseReachable(CliContext& context, const QCommandLineParser& parser,
                                              const QString& command, const QString& usage,
                                              const QString& input,
                                              const geometry::TriangleMesh& panel);

/// The JSON object "reachability": robot, collision_checked, coverable_area_mm2,
/// reachable_area_mm2, unreachable_area_mm2, covered_area_mm2, reachable_coverage,
/// zone_probes (filter calls finding the reachable zone), zone_ms.
QJsonObject reachabilityJson(const planning::AdmissibleCoverage& figures, const QString& robot,
                             bool collisionChecked);

} // namespace geocover::cli
