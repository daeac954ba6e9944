#include "gui/travel_runner.h"

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/placement.h"
#include "document/travel_staleness.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "host/plugin_lookup.h"
#include "host/program_files.h"
#include "planning/travel_path.h"
#include "pluginapi/post_plugin.h"
#include "pluginapi/travel_plugin.h"
#include "widgets/travel_dock.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonValue>

namespace geocover::gui {
namespace {

template <class Interface> std::vector<PluginChoice> choices(const host::PluginManager& plugins) {
    std::vector<PluginChoice> result;
    for (const auto& [record, plugin] : plugins.instancesOf<Interface>())
        result.push_back({record->meta.id, record->meta.displayName});
    return result;
}

/// The panel in the world frame, for the link check (the document's own when unplaced).
std::shared_ptr<const geometry::PanelMesh> placedPanel(const document::Document& document) {
    if (document.placement().isIdentity(0.0))
        return document.panelMesh();
    geometry::TriangleMesh placed = document.panelMesh()->mesh();
    for (geometry::Vec3& p : placed.positions)
        p = document::placePoint(document.placement(), p);
    return std::make_shared<const geometry::PanelMesh>(std::move(placed));
}

} // namespace

std::vector<PluginChoice> travelPlanners(const host::PluginManager& plugins) {
    return choices<pluginapi::TravelPlugin>(plugins);
}

std::vector<PluginChoice> postProcessors(const host::PluginManager& plugins) {
    return choices<pluginapi::PostPlugin>(plugins);
}

document::TravelResult planDocumentTravel(const document::Document& document,
                                          const host::PluginManager& plugins) {
    const document::Plan plan = document.plan(document::PlanFrame::World, true);
    if (plan.nodeCount() == 0)
        throw InputError(
            QCoreApplication::translate("TravelRunner",
                                        "travel: there are no visible saved viewpoints to visit")
                .toStdString());
    const document::TravelSettings& settings = document.travelSettings();
    const auto& planner = host::pluginById<pluginapi::TravelPlugin>(plugins, settings.plannerId);
    const pluginapi::ParameterValues values = pluginapi::validateParameters(
        planner.parameters(), settings.parameters.toVariantMap(), settings.plannerId);

    pluginapi::TravelRequest request;
    request.stops = document::travelStops(plan);
    std::shared_ptr<const geometry::PanelMesh> panel;
    if (document.hasPanel() && values.value("link").toString() == QLatin1String("checked")) {
        panel = placedPanel(document);
        request.collision = planning::panelSegmentCheck(panel->rayCaster());
    }
    document::TravelResult result;
    result.planner = settings.plannerId;
    result.parameters = values;
    result.meshFile = QFileInfo(document.panel().sourcePath).fileName();
    result.setNames = document::setNames(plan);
    result.path = planner.plan(request, values);
    result.placement = document.placement(); // so a later change of it is seen
    return result;
}

std::optional<host::RobotProgram> documentRobotProgram(const document::Document& document,
                                                       const document::TravelResult& travel) {
    if (!document.cell())
        return std::nullopt;
    const std::shared_ptr<const document::CellSimulation> sim = document.simulation();
    if (!sim || sim->stops.size() != travel.path.order.size())
        throw InputError(QCoreApplication::translate(
                             "TravelRunner", "export: the robot cell's program has not been "
                                             "simulated for this travel path")
                             .toStdString());
    // The workstation's travel path is in the world frame, as the simulation's stops are.
    return host::programFromSimulation(*sim->robot.model, *sim->robot.solver,
                                       sim->reach, travel.path, {}, sim->result,
                                       sim->settings.limits);
}

QStringList exportProgram(const document::Document& document, const host::PluginManager& plugins,
                          const document::TravelResult& travel, const QString& mainFile,
                          const host::RobotProgram* robot) {
    const int off = static_cast<int>(document.nodesOffPanel(document::kReprojectToleranceMm, true));
    if (off > 0) {
        const QString message = QCoreApplication::translate(
            "TravelRunner",
            "export: %n viewpoint(s) no longer lie on the panel (farther than %1 mm from it): "
            "delete those sets or plan them again",
            nullptr, off);
        throw InputError(message.arg(document::kReprojectToleranceMm).toStdString());
    }
    if (const auto stale = document::travelStaleness(document, travel);
        stale != document::TravelStaleness::Current)
        throw InputError(QCoreApplication::translate("TravelRunner",
                                                     "export: the travel path is out of date: "
                                                     "%1; plan it again (Travel → Plan Path)")
                             .arg(TravelDock::stalenessMessage(stale))
                             .toStdString());
    const document::ExportSettings& settings = document.exportSettings();
    const auto& post = host::pluginById<pluginapi::PostPlugin>(plugins, settings.postId);
    pluginapi::ParameterValues values = pluginapi::validateParameters(
        post.parameters(), settings.parameters.toVariantMap(), settings.postId);
    const QFileInfo target(mainFile);
    if (robot) {
        const QStringList clashes = host::clashingParameters(values, post.parameters());
        if (!clashes.isEmpty())
            throw InputError(QCoreApplication::translate(
                                 "TravelRunner",
                                 "export: the post-processor's %1 would override what the robot "
                                 "cell sets (tool = camera mount, work object = from the base, "
                                 "approach = the path's clearance): set them back to their "
                                 "defaults")
                                 .arg(clashes.join(QStringLiteral(", ")))
                                 .toStdString());
        const pluginapi::ParameterValues frames = host::cellFrameValues(*robot);
        for (auto it = frames.begin(); it != frames.end(); ++it)
            values.insert(it.key(), it.value());
    }
    const pluginapi::PostRequest request =
        robot ? robot->request(travel.setNames, target.fileName())
              : pluginapi::PostRequest{travel.path, travel.setNames, target.fileName()};
    const std::vector<pluginapi::PostFile> files = post.generate(request, values);
    return host::writeProgramFiles(files, target.absoluteDir());
}

QString programSuffix(const host::PluginManager& plugins, const QString& postId) {
    for (const auto& [record, plugin] : plugins.instancesOf<pluginapi::PostPlugin>())
        if (record->meta.id == postId)
            return plugin->fileSuffix();
    return {};
}

} // namespace geocover::gui
