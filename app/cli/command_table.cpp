#include "command_table.h"

#include "commands/commands.h"
#include "commands/robot_commands.h"

#include <array>

namespace geocover::cli {

std::span<const Command> commands() {
    // The usage lines of `geocover-cli --help`: each names every option its command accepts
    // (`COMMAND --help` derives its own line from the parser; test_cli checks the two agree).
    static const std::array table{
        Command{"plugins", "plugins", runPluginsCommand},
        Command{"sample", "sample NAME [--thickness MM] [--density F] -o FILE.stl",
                runSampleCommand},
        Command{"info", "info MESH [--units mm|cm|m|in] [--sharp-angle DEG] [--strict]",
                runInfoCommand},
        Command{"trace",
                "trace MESH --from X,Y,Z --dir X,Y,Z --length MM [--search-angle DEG] "
                "[--units U]",
                runTraceCommand},
        Command{"plan",
                "plan MESH --start X,Y,Z [--dir X,Y,Z | --angle DEG] [--criterion ID] "
                "[--param KEY=VALUE]... [--pf F] [--d0 MM] [--vfov DEG] [--width PX] "
                "[--height PX] [--search-angle DEG] [--flip-side] [--units U] "
                "[--saved PLAN.json]... [--name NAME] [-o PLAN.json]",
                runPlanCommand},
        Command{"auto",
                "auto MESH [--planner geodesic|optimise] [--planner-param KEY=VALUE]... "
                "[--criterion ID] [--param KEY=VALUE]... [--pf F] [--grid-pf F] "
                "[--target-coverage F] [--max-sets N] [--no-fill] "
                "[--zone outer|all|FILE] [-o PLAN.json] [--reachable] "
                "[--robot ID | --robot-file URDF] [--solver ID] [--solver-param KEY=VALUE]... "
                "[--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] [--no-roll] [--limit-margin DEG] "
                "[--wrist-singular DEG] [--min-manipulability F] [--roll-tol DEG] "
                "[--tilt-tol DEG] [--standoff-tol MM] [--d0 MM] [--vfov DEG] [--width PX] "
                "[--height PX] [--search-angle DEG] [--flip-side] [--units U] "
                "[--max-incidence DEG] [--depth-tolerance F] [--no-occlusion]",
                runAutoCommand},
        Command{"coverage",
                "coverage MESH PLAN.json [--max-incidence DEG] [--depth-tolerance F] "
                "[--no-occlusion] [--zone outer|all|FILE] [--flip-side] [--sharp-angle DEG] "
                "[--heatmap FILE.ply] [--units U]",
                runCoverageCommand},
        Command{"fill",
                "fill MESH PLAN.json [--target-coverage F] [--max-viewpoints N] [--name NAME] "
                "[--zone outer|all|FILE] [--flip-side] [--sharp-angle DEG] "
                "[--max-incidence DEG] [--depth-tolerance F] [--no-occlusion] [--units U] "
                "[-o PLAN.json] [--reachable] [--robot ID | --robot-file URDF] [--solver ID] "
                "[--solver-param KEY=VALUE]... [--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] "
                "[--no-roll] [--limit-margin DEG] [--wrist-singular DEG] "
                "[--min-manipulability F] [--roll-tol DEG] [--tilt-tol DEG] [--standoff-tol MM]",
                runFillCommand},
        Command{"prune",
                "prune MESH PLAN.json [--target-coverage F] [--zone outer|all|FILE] "
                "[--flip-side] [--sharp-angle DEG] [--max-incidence DEG] [--depth-tolerance F] "
                "[--no-occlusion] [--units U] [-o PLAN.json]",
                runPruneCommand},
        Command{"results", "results [--real MESH]... [--paper-only] [-o FILE.md]",
                runResultsCommand},
        Command{"travel",
                "travel PLAN.json [--planner ID] [--param KEY=VALUE]... [--mesh MESH] "
                "[--units U] [-o PATH.json]",
                runTravelCommand},
        Command{
            "export",
            "export PATH.json|PLAN.json|P.cppproj --post ID [--param KEY=VALUE]... [--planner "
            "ID] [--planner-param KEY=VALUE]... [--mesh MESH] [--units U] [--robot ID | "
            "--robot-file URDF] [--solver ID] [--solver-param KEY=VALUE]... [--base "
            "X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] [--no-roll] [--limit-margin DEG] "
            "[--wrist-singular DEG] [--min-manipulability F] [--roll-tol DEG] [--tilt-tol "
            "DEG] [--standoff-tol MM] [--margin MM] [--floor Z | --no-floor] [--camera-box "
            "X,Y,Z] [--home J1,...,J6] [--speed F] [--accel DEG_S2|A1,...,A6] [--trigger S] "
            "[--watch MM] [--flip-penalty S] [--near-clearance-only] [--force] [--record] "
            "[--replan] -o FILE",
            runExportCommand},
        Command{"project",
                "project new|info|run|export ... (`geocover-cli project SUBCOMMAND --help`)",
                runProjectCommand},
        Command{"robots", "robots [--robot-file URDF]", runRobotsCommand},
        Command{"reach",
                "reach PLAN.json|P.cppproj [--robot ID | --robot-file URDF] [--solver ID] "
                "[--param KEY=VALUE]... [--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] [--no-roll] "
                "[--limit-margin DEG] [--wrist-singular DEG] [--min-manipulability F] [--roll-tol "
                "DEG] [--tilt-tol DEG] [--standoff-tol MM] [--place [--place-step MM] "
                "[--place-yaw-step DEG] [--place-region XMIN,XMAX,YMIN,YMAX] "
                "[--place-z MIN:MAX:STEP]] [-o REACH.json]",
                runReachCommand},
        Command{"simulate",
                "simulate PLAN.json|PATH.json|P.cppproj [--robot ID | --robot-file URDF] "
                "[--solver ID] [--param KEY=VALUE]... [--base X,Y,Z,A,B,C] [--tool X,Y,Z,A,B,C] "
                "[--no-roll] [--limit-margin DEG] [--wrist-singular DEG] [--min-manipulability F] "
                "[--roll-tol DEG] [--tilt-tol DEG] [--standoff-tol MM] [--mesh MESH] [--units U] "
                "[--margin MM] [--floor Z | --no-floor] [--camera-box X,Y,Z] [--home J1,...,J6] "
                "[--speed F] [--accel DEG_S2|A1,...,A6] [--trigger S] [--watch MM] "
                "[--flip-penalty S] [--near-clearance-only] [--approach MM] [--dwell S] "
                "[--replan] [-o SIM.json]",
                runSimulateCommand},
        Command{"report", "report P.cppproj -o FILE [--html] [--program FILE]...",
                runReportCommand},
        Command{"demo", "demo [--sample NAME] [--dir DIR]", runDemoCommand},
    };
    return table;
}

} // namespace geocover::cli
