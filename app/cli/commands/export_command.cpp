// `geocover-cli export`: a travel path (or a plan, planned first) written as a robot or machine
// program by a post-processor. With a robot cell (--robot, --robot-file, or a project's own) the
// cell's simulation runs first (host::robotProgram, as `simulate`'s): the program carries the
// sequenced joint solution (KUKA S/T or E6AXIS, ABB confdata), the cell's tool and work object
// and the simulated cycle time, and a program that is not fully reachable or that collides is
// refused unless --force.
#include "cli_support.h"
#include "commands/commands.h"
#include "commands/robot_options.h"
#include "commands/simulation_options.h"
#include "commands/travel_command.h"
#include "document/document.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "host/plugin_criterion_provider.h"
#include "host/plugin_lookup.h"
#include "host/program_files.h"
#include "host/robot_program.h"
#include "planning/coverage.h"
#include "pluginapi/post_plugin.h"

#include <QDir>
#include <QFileInfo>
#include <memory>

namespace geocover::cli {
namespace {

const QString kSolverParam = QStringLiteral("solver-param");

QString usageText() {
    QString cell = QString::fromLatin1(kRobotCellUsage);
    cell.replace(QLatin1String("--param"), QLatin1String("--solver-param"));
    return QStringLiteral("export PATH.json|PLAN.json|P.cppproj --post ID [--param KEY=VALUE]... "
                          "[--planner ID] [--planner-param KEY=VALUE]... [--mesh MESH] [--units U] "
                          "%1 %2 [--force] [--record] [--replan] -o FILE")
        .arg(cell, QString::fromLatin1(kSimulationUsage));
}

bool isProject(const QString& path) {
    return QFileInfo(path).suffix().compare(QLatin1String("cppproj"), Qt::CaseInsensitive) == 0;
}

/// The travel path the program runs and where its panel comes from.
struct ExportInput {
    document::TravelResult travel;
    QString meshFile; ///< the input's own mesh (beside it), for the robot's collision checks
    std::unique_ptr<document::Document> project;
    std::unique_ptr<host::PluginCriterionProvider> criteria;
    /// The camera's stand-off d0 of a plan or project, for the viewpoint tolerances (as `reach`).
    std::optional<double> standoffMm;
};

ExportInput readInput(CliContext& context, const QCommandLineParser& parser, const QString& input) {
    ExportInput in;
    const auto plan = [&](const document::Plan& p) {
        in.meshFile = p.meshFile;
        in.standoffMm = p.camera.standoffMm;
        in.travel =
            planTravel(context, p, input, parser.value("planner"), parser.values("planner-param"),
                       parser.value("mesh"), parser.value("units"));
    };
    if (isProject(input)) {
        // A project's saved sets in the world frame, planned like a plan's.
        in.criteria = std::make_unique<host::PluginCriterionProvider>(context.plugins());
        in.project = std::make_unique<document::Document>(in.criteria.get());
        in.project->load(input);
        in.standoffMm = in.project->camera().standoffMm;
        // Its own travel path when it has one (what `simulate` and the workstation run),
        // refused when out of date unless --replan plans it afresh.
        const QString planner = parser.isSet("planner") ? parser.value("planner") : QString();
        if (auto travel = projectTravel(context, *in.project, input, parser.isSet("replan"),
                                        planner, parser.values("planner-param"),
                                        parser.value("mesh"), parser.value("units")))
            in.travel = std::move(*travel);
        else
            plan(in.project->plan(document::PlanFrame::World));
        return in;
    }
    const QJsonObject json = document::readJsonObjectFile(input);
    if (document::isTravelJson(json)) {
        in.travel = document::travelFromJson(json, input);
        in.meshFile = in.travel.meshFile;
    } else {
        plan(document::planFromJson(json, input));
    }
    return in;
}

/// The options that mean something only with a robot.
QStringList robotOnlyOptionsSet(const QCommandLineParser& parser) {
    QStringList set;
    for (const QList<QCommandLineOption>& options :
         {robotCellOptions(kSolverParam), simulationOptions()})
        for (const QCommandLineOption& o : options)
            if (parser.isSet(o.names().front()))
                set << QStringLiteral("--") + o.names().front();
    if (parser.isSet("force"))
        set << QStringLiteral("--force");
    return set;
}

QJsonObject robotJson(const RobotCellArgs& cell, const host::RobotProgram& program, bool forced) {
    return QJsonObject{{"robot", QString::fromStdString(cell.model.name)},
                       {"solver", cell.solverId},
                       {"base", frameJson(cell.reach.base)},
                       {"tool", frameJson(cell.reach.mount)},
                       {"cycle_time_s", program.simulation.cycleTimeS},
                       {"moves", program.cycleTime.moves},
                       {"flips", static_cast<qint64>(program.simulation.sequence.flipsAt.size())},
                       {"unreachable", static_cast<qint64>(program.unreachable.size())},
                       {"collisions", static_cast<qint64>(program.collisions.size())},
                       {"forced", forced}};
}

} // namespace

int runExportCommand(CliContext& context) {
    QCommandLineParser parser;
    parser.addOptions({
        {"post", "Post-processor plugin (kuka-krl, abb-rapid, gcode).", "ID"},
        {"param", "Post-processor parameter (repeatable).", "KEY=VALUE"},
        {"planner", "Travel planner for a plan input.", "ID", QStringLiteral("boustrophedon")},
        {"planner-param", "Planner parameter for a plan input (repeatable).", "KEY=VALUE"},
        {"mesh", "The panel, for a planner with link=checked and the robot's collision checks.",
         "MESH"},
        {"units", "Units of a unit-less mesh file.", "U", QStringLiteral("mm")},
        {"force", "With a robot: export even when viewpoints are unreachable or moves collide."},
        {"record", "With a project: record the files written (post, robot, time, SHA-256) in it "
                   "and save it."},
        {{"o", "output"}, "Main program file to write.", "FILE"},
        replanOption(),
    });
    parser.addOptions(robotCellOptions(kSolverParam));
    parser.addOptions(simulationOptions());
    const QString usage = usageText();
    parseOrThrow(parser, context.arguments(), 2, usage);
    if (!parser.isSet("post") || !parser.isSet("output"))
        throw UsageError("export: --post and -o are required\nusage: " + usage);

    const QString input = parser.positionalArguments().at(1);
    if (parser.isSet("record") && !isProject(input))
        throw UsageError(
            "export: --record needs a project (P.cppproj) to record the files in\nusage: " + usage);
    if (parser.isSet("replan") && !isProject(input))
        throw UsageError("export: --replan needs a project (P.cppproj), whose travel path it "
                         "plans afresh\nusage: " +
                         usage);
    const bool withRobot = parser.isSet("robot") || parser.isSet("robot-file") ||
                           (isProject(input) && projectHasCell(context, input));
    if (!withRobot && !robotOnlyOptionsSet(parser).isEmpty())
        throw UsageError("export: " + robotOnlyOptionsSet(parser).join(", ") +
                         " need a robot: give --robot ID or --robot-file URDF (or a project with "
                         "a robot cell)\nusage: " +
                         usage);
    ExportInput in = readInput(context, parser, input);

    const QString id = parser.value("post");
    pluginapi::PostPlugin* plugin = &host::pluginById<pluginapi::PostPlugin>(context.plugins(), id);
    pluginapi::ParameterValues values =
        pluginapi::parseParameterAssignments(plugin->parameters(), parser.values("param"), id);
    const QFileInfo target(parser.value("output"));

    std::optional<RobotCellArgs> cell;
    std::optional<host::RobotProgram> program;
    bool forced = false;
    if (withRobot) {
        const QStringList clashes = host::clashingParameters(parser.values("param"));
        if (!clashes.isEmpty())
            throw InputError(("export: --param " + clashes.join(", ") +
                              " would override what the robot cell sets (the tool is the camera "
                              "mount --tool, the work object follows from --base, the approach "
                              "and the dwell are the path's, the PTP speed is the simulated "
                              "--speed): drop them or export without a robot")
                                 .toStdString());
        cell = parseRobotCell(context, parser, "export", usage, input, kSolverParam);
        if (in.standoffMm) // tolerances as `reach` and `simulate` apply them
            robot::setCameraDepth(cell->reach, *in.standoffMm,
                                  planning::CoverageOptions{}.depthTolerance);
        // Approach and dwell are the path's (host::robotProgram), as in the workstation.
        const host::ProgramCell programCell = cli::programCell(parser, *cell);
        const WorldPanel panel = worldPanel(context, "export", input, in.project.get(), in.meshFile,
                                            parser.value("mesh"), parser.value("units"));
        // Plans, paths and a project's world-frame plan are all in the world frame.
        program = host::robotProgram(programCell, in.travel.path, {}, panel.mesh);
        if (program->refused()) {
            if (!parser.isSet("force"))
                throw InputError(
                    ("export: refused for " + QString::fromStdString(cell->model.name) + ": " +
                     host::refusalText(*program) + "; nothing written (--force exports anyway)")
                        .toStdString());
            forced = true;
            printMessage("export: --force: exported although " + host::refusalText(*program) +
                         " (those viewpoints carry no configuration)");
        }
        const pluginapi::ParameterValues frames = host::cellFrameValues(*program);
        for (auto it = frames.begin(); it != frames.end(); ++it)
            values.insert(it.key(), it.value());
    }

    const pluginapi::PostRequest request =
        program ? program->request(in.travel.setNames, target.fileName())
                : pluginapi::PostRequest{in.travel.path, in.travel.setNames, target.fileName()};
    const std::vector<pluginapi::PostFile> files = plugin->generate(request, values);
    const QStringList written = host::writeProgramFiles(files, target.absoluteDir());
    if (parser.isSet("record")) { // only when asked: the user's project is not rewritten unasked
        in.project->recordExportedPrograms(
            written, id, cell ? QString::fromStdString(cell->model.name) : QString());
        in.project->save(); // atomic, as every project save
    }

    QJsonObject out{{"post", id},
                    {"planner", in.travel.planner},
                    {"files", QJsonArray::fromStringList(written)},
                    {"viewpoints", static_cast<qint64>(in.travel.path.order.size())},
                    {"waypoints", static_cast<qint64>(in.travel.path.waypoints.size())},
                    {"length_mm", in.travel.path.lengthMm},
                    {"cycle_time_s", in.travel.path.cycleTimeS}};
    if (program)
        out.insert("robot", robotJson(*cell, *program, forced));
    if (parser.isSet("record"))
        out.insert("recorded_in", in.project->filePath());
    printJson(out);
    return kExitOk;
}

} // namespace geocover::cli
