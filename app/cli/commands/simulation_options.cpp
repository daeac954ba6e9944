#include "commands/simulation_options.h"

#include "cli_support.h"
#include "document/cell_simulation.h"
#include "document/document.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "motion/default_settings.h"

#include <QDir>
#include <QFileInfo>
#include <cmath>

namespace geocover::cli {
namespace {

/// The simulation settings: the project's cell's (`saved`) or the defaults, each option given
/// replacing its part.
document::CellSimulationSettings simulationSettingsOf(const QCommandLineParser& parser,
                                                      const RobotCellArgs& cell) {
    document::CellSimulationSettings s =
        cell.saved ? cell.saved->simulation : document::CellSimulationSettings{};
    if (parser.isSet("margin"))
        s.marginMm = positiveOption(parser, "margin", true);
    if (parser.isSet("watch"))
        s.watchMm = positiveOption(parser, "watch", true);
    if (parser.isSet("no-floor"))
        s.withFloor = false;
    if (parser.isSet("floor")) {
        s.withFloor = !parser.isSet("no-floor");
        s.floorZMm = parseNumber(parser.value("floor"), "floor");
    }
    if (parser.isSet("camera-box")) {
        const auto box = parseNumbers(parser.value("camera-box"), "camera-box", 3);
        s.cameraBoxMm = {box[0], box[1], box[2]};
        if (!(s.cameraBoxMm[0] > 0 && s.cameraBoxMm[1] > 0 && s.cameraBoxMm[2] > 0))
            throw InputError("--camera-box: expected three positive edge lengths (mm)");
    }
    if (parser.isSet("home"))
        s.homeDeg = parseNumbers(parser.value("home"), "home");
    if (parser.isSet("speed")) {
        s.speedFactor = positiveOption(parser, "speed", false);
        if (s.speedFactor > 1.0)
            throw InputError("--speed: expected a factor in (0, 1], got '" +
                             parser.value("speed").toStdString() + "'");
    }
    if (parser.isSet("accel")) {
        const QString text = parser.value("accel");
        std::array<double, robot::kJointCount> a{};
        if (text.contains(','))
            a = parseNumbers(text, "accel");
        else
            a.fill(parseNumber(text, "accel"));
        for (const double v : a)
            if (!(v > 0))
                throw InputError("--accel: expected positive accelerations (deg/s²), got '" +
                                 text.toStdString() + "'");
        s.accelDegS2 = a;
    }
    if (parser.isSet("trigger"))
        s.triggerS = positiveOption(parser, "trigger", true);
    if (parser.isSet("flip-penalty"))
        s.flipPenaltyS = positiveOption(parser, "flip-penalty", true);
    if (parser.isSet("near-clearance-only"))
        s.measureEveryViewpoint = false;
    return s;
}

} // namespace

const char* const kSimulationUsage =
    "[--margin MM] [--floor Z | --no-floor] [--camera-box X,Y,Z] [--home J1,...,J6] [--speed F] "
    "[--accel DEG_S2|A1,...,A6] [--trigger S] [--watch MM] [--flip-penalty S] "
    "[--near-clearance-only]";

QList<QCommandLineOption> simulationOptions() {
    return {
        {"margin", "Clearance every shape keeps from the panel and the floor.", "MM", "10"},
        {"floor", "World z of the floor (default: the base's z).", "Z"},
        {"no-floor", "Do not check against the floor."},
        {"camera-box", "Camera body edges along its X, Y, Z, behind the lens.", "X,Y,Z",
         "100,100,150"},
        {"home", "Start and end pose, joint degrees (default: the family's home).", "J1,...,J6"},
        {"speed", "Fraction of the joints' speed limits.", "F", "1"},
        {"accel", "Joint acceleration, one or six values (default: full speed in 0.5 s).",
         "DEG_S2|A1,...,A6"},
        {"trigger", "Camera trigger at each viewpoint.", "S", "0.1"},
        {"watch", "Clearances below this are measured exactly.", "MM", "100"},
        {"flip-penalty", "Cost of a configuration change in the sequencing.", "S", "10000"},
        {"near-clearance-only",
         "Measure clearances only within the watch distance, not at every viewpoint (faster)."},
    };
}

WorldPanel worldPanel(CliContext& context, const QString& command, const QString& input,
                      const document::Document* project, const QString& inputMesh,
                      const QString& mesh, const QString& units) {
    WorldPanel out;
    if (mesh.isEmpty() && project && project->panelMesh()) {
        // The project's panel, placed in the world as its viewpoints are.
        out.mesh = project->panelMesh()->mesh();
        const Eigen::Matrix4d& m = project->placement();
        for (geometry::Vec3& p : out.mesh.positions)
            p = m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
        out.file = input;
        return out;
    }
    out.file = mesh;
    if (mesh.isEmpty() && !inputMesh.isEmpty()) {
        const QString beside = QFileInfo(input).absoluteDir().filePath(inputMesh);
        if (QFileInfo::exists(beside))
            out.file = beside;
    }
    if (out.file.isEmpty())
        throw InputError((command + ": no panel to check the robot against: give --mesh MESH" +
                          (inputMesh.isEmpty() ? QString()
                                               : " (the input's mesh '" + inputMesh +
                                                     "' is not beside " + input + ")"))
                             .toStdString());
    out.mesh = loadPanel(context, out.file, units).mesh->mesh();
    return out;
}

double positiveOption(const QCommandLineParser& parser, const QString& option, bool zeroOk) {
    const double v = parseNumber(parser.value(option), option);
    if (v < 0 || (!zeroOk && v == 0))
        throw InputError(("--" + option + ": expected a " + (zeroOk ? "non-negative" : "positive") +
                          " number, got '" + parser.value(option) + "'")
                             .toStdString());
    return v;
}

host::ProgramCell programCell(const QCommandLineParser& parser, const RobotCellArgs& cell) {
    host::ProgramCell out = host::defaultProgramCell(cell.model, *cell.solver, cell.reach);
    const document::CellSimulationSettings s = simulationSettingsOf(parser, cell);
    document::validateSimulationSettings(s); // "robot cell: simulation margin (mm): ..."
    out.collision = document::simulationCollisionOptions(s, cell.reach.base.translation.z());
    try {
        out.settings = document::simulationSettings(cell.model, s);
    } catch (const InputError&) {
        throw InputError((parser.isSet("home") ? "--home: the pose"
                                               : "the project's robot cell: the home pose") +
                         std::string(" is outside the joint limits of ") + cell.model.name);
    }
    return out;
}

} // namespace geocover::cli
