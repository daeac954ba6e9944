#include "commands/reachable_options.h"

#include "cli_support.h"
#include "document/cell_simulation.h"

namespace geocover::cli {
namespace {

const QString kSolverParam = QStringLiteral("solver-param");

} // namespace

const char* const kReachableUsage =
    "[--reachable] [--robot ID | --robot-file URDF] [--solver ID] [--solver-param KEY=VALUE]... "
    "[--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] [--no-roll] [--limit-margin DEG] "
    "[--wrist-singular DEG] [--min-manipulability F] [--roll-tol DEG] [--tilt-tol DEG] "
    "[--standoff-tol MM]";

QList<QCommandLineOption> reachableOptions() {
    QList<QCommandLineOption> options{
        {"reachable", "Place only viewpoints the robot cell (--robot ...) reaches, "
                      "collision-free."}};
    options.append(robotCellOptions(kSolverParam));
    return options;
}

std::unique_ptr<ReachableCell> parseReachable(CliContext& context, const QCommandLineParser& parser,
                                              const QString& command, const QString& usage,
                                              const QString& input,
                                              const geometry::TriangleMesh& panel) {
    if (!parser.isSet("reachable")) {
        if (parser.isSet("robot") || parser.isSet("robot-file"))
            throw UsageError(command + ": --robot and --robot-file only count with --reachable" +
                             "\nusage: " + usage);
        return nullptr;
    }
    auto out = std::make_unique<ReachableCell>();
    out->cell = parseRobotCell(context, parser, command, usage, input, kSolverParam);
    out->robot = parser.isSet("robot") ? parser.value("robot") : parser.value("robot-file");
    // The simulation's collision defaults (a 10 mm margin, the floor at the base's height).
    document::RobotCell cell;
    cell.base = document::xyzAbcFromFrame(out->cell.reach.base);
    cell.mount = document::xyzAbcFromFrame(out->cell.reach.mount);
    out->viewpoints = std::make_unique<document::ReachableViewpoints>(
        out->cell.model, *out->cell.solver, out->cell.reach, robot::RigidTransform{}, &panel,
        document::simulationCollisionOptions(cell));
    return out;
}

QJsonObject reachabilityJson(const planning::AdmissibleCoverage& figures, const QString& robot,
                             bool collisionChecked) {
    return QJsonObject{
        {"robot", robot},
        {"collision_checked", collisionChecked},
        {"coverable_area_mm2", figures.coverableAreaMm2},
        {"reachable_area_mm2", figures.admissibleAreaMm2},
        {"unreachable_area_mm2", figures.unreachableAreaMm2()},
        {"covered_area_mm2", figures.coveredAreaMm2},
        {"reachable_covered_area_mm2", figures.zoneCoveredAreaMm2},
        {"reachable_coverage", figures.admissibleCoverage()},
        {"zone_probes", static_cast<qint64>(figures.probesTried)},
        {"zone_ms", figures.zoneMs},
    };
}

} // namespace geocover::cli
