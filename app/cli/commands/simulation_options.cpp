#include "commands/simulation_options.h"

#include "cli_support.h"
#include "document/document.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <QDir>
#include <QFileInfo>
#include <cmath>

namespace geocover::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The home pose: --home (degrees), else one the family's robots park in.
robot::JointVector homePose(const QCommandLineParser& parser, const robot::RobotModel& model) {
    robot::JointVector home = host::defaultHome(model);
    if (parser.isSet("home")) {
        const auto v = parseNumbers(parser.value("home"), "home");
        for (std::size_t i = 0; i < robot::kJointCount; ++i)
            home[i] = v[i] * kDeg;
    }
    if (!robot::withinLimits(model, home))
        throw InputError("--home: the pose is outside the joint limits of " + model.name);
    return home;
}

motion::JointMotionLimits limitsOption(const QCommandLineParser& parser,
                                       const robot::RobotModel& model) {
    const double speed = positiveOption(parser, "speed", false);
    if (speed > 1.0)
        throw InputError("--speed: expected a factor in (0, 1], got '" +
                         parser.value("speed").toStdString() + "'");
    std::optional<std::array<double, robot::kJointCount>> accel;
    if (parser.isSet("accel")) {
        const QString text = parser.value("accel");
        std::array<double, robot::kJointCount> a{};
        if (text.contains(','))
            a = parseNumbers(text, "accel");
        else
            a.fill(parseNumber(text, "accel"));
        for (double& v : a) {
            if (!(v > 0))
                throw InputError("--accel: expected positive accelerations (deg/s²), got '" +
                                 text.toStdString() + "'");
            v *= kDeg;
        }
        accel = a;
    }
    return motion::motionLimits(model, speed, accel);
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
    motion::CollisionOptions& c = out.collision;
    c.marginMm = positiveOption(parser, "margin", true);
    c.watchMm = std::max(c.marginMm, positiveOption(parser, "watch", true));
    c.withFloor = !parser.isSet("no-floor");
    c.floorZ = parser.isSet("floor") ? parseNumber(parser.value("floor"), "floor")
                                     : cell.reach.base.translation.z();
    const auto box = parseNumbers(parser.value("camera-box"), "camera-box", 3);
    if (!(box[0] > 0 && box[1] > 0 && box[2] > 0))
        throw InputError("--camera-box: expected three positive edge lengths (mm)");
    c.camera.size = geometry::Vec3(box[0], box[1], box[2]);
    c.camera.center = geometry::Vec3(0, 0, -0.5 * box[2]);

    motion::SimulationSettings& s = out.settings;
    s.home = homePose(parser, cell.model);
    s.limits = limitsOption(parser, cell.model);
    s.triggerS = positiveOption(parser, "trigger", true);
    s.sequence.flipPenaltyS = positiveOption(parser, "flip-penalty", true);
    s.measureEveryViewpoint = !parser.isSet("near-clearance-only");
    return out;
}

} // namespace geocover::cli
