#pragma once

// The simulation options shared by `simulate` and `export --robot` (issue 16): the collision
// margin, floor and camera body, the home pose, joint speed and acceleration, trigger time,
// watch distance and flip penalty. Both read them here so that the same options give the same
// joint solutions, moves and cycle time.
#include "commands/robot_options.h"
#include "host/robot_program.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>

namespace geocover::document {
class Document;
}

namespace geocover::cli {

/// --margin, --floor, --no-floor, --camera-box, --home, --speed, --accel, --trigger, --watch,
/// --flip-penalty, --near-clearance-only.
QList<QCommandLineOption> simulationOptions();

/// The usage fragment naming those options.
extern const char* const kSimulationUsage;

/// The robot cell of `cell` with the simulation options read (host::defaultSimulationSettings
/// for what is not given; approach and dwell left at their defaults, each command sets its
/// own). `cell` must outlive the result. Throws InputError naming the option at fault.
host::ProgramCell programCell(const QCommandLineParser& parser, const RobotCellArgs& cell);

/// The panel in the world that the robot is checked against, and the file it came from.
struct WorldPanel {
    geometry::TriangleMesh mesh;
    QString file;
};

/// --mesh `mesh` when given; else the project's own panel placed in the world (`project`, the
/// input loaded, when it is a .cppproj); else the input's mesh file `inputMesh` beside `input`.
/// Throws InputError starting with `command` when there is none.
WorldPanel worldPanel(CliContext& context, const QString& command, const QString& input,
                      const document::Document* project, const QString& inputMesh,
                      const QString& mesh, const QString& units);

/// The value of a numeric option, ≥ 0 (> 0 unless `zeroOk`); throws InputError naming it.
double positiveOption(const QCommandLineParser& parser, const QString& option, bool zeroOk);

} // namespace geocover::cli
