#pragma once

#include "document/path_json.h"
#include "host/robot_program.h"
#include "pluginapi/parameter_schema.h"

#include <QString>
#include <QStringList>
#include <optional>

namespace geocover::document {
class Document;
}
namespace geocover::host {
class PluginManager;
}

namespace geocover::gui {

/// The travel planners and post-processors the window offers (loaded plugins, by id).
struct PluginChoice {
    QString id;
    QString name;
};
std::vector<PluginChoice> travelPlanners(const host::PluginManager& plugins);
std::vector<PluginChoice> postProcessors(const host::PluginManager& plugins);

/// Plans the path through every saved viewpoint (world frame) with the document's planner and
/// its stored values; with link=checked the links are checked against the placed panel. The
/// result records the placement it was planned under (TravelResult::placement).
/// Throws InputError naming the planner or parameter at fault, or when there is nothing to plan.
document::TravelResult planDocumentTravel(const document::Document& document,
                                          const host::PluginManager& plugins);

/// The program of `travel` for the document's robot cell, from the Document's simulation of it
/// (host::programFromSimulation, as `geocover-cli export --robot`): nullopt without a cell.
/// Throws InputError when the document has a cell but no simulation of this travel path.
std::optional<host::RobotProgram> documentRobotProgram(const document::Document& document,
                                                       const document::TravelResult& travel);

/// Writes the program of `travel` with the document's post-processor and its stored values to
/// `mainFile` and its sub-programs beside it (all or nothing). Returns the paths written.
/// Refuses (InputError) a path that is out of date (document::travelStaleness)
/// and viewpoints that no longer lie on the panel: nothing is written then. With `robot` (the
/// cell's program of `travel`), the program carries its joints, frames and cycle time; a stored
/// post value that sets what the cell sets (tool, work object, clearance) is refused.
QStringList exportProgram(const document::Document& document, const host::PluginManager& plugins,
                          const document::TravelResult& travel, const QString& mainFile,
                          const host::RobotProgram* robot = nullptr);

/// The main file's extension of a post-processor ("src", "mod", "nc"); empty if unknown.
QString programSuffix(const host::PluginManager& plugins, const QString& postId);

} // namespace geocover::gui
