#include "gui/travel_runner.h"

#include "document/document.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "pluginapi/plugin_manager.h"
#include "pluginapi/post_plugin.h"
#include "pluginapi/program_files.h"
#include "pluginapi/travel_plugin.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonValue>

namespace geocover::gui {
namespace {

template <class Interface>
std::vector<PluginChoice> choices(const pluginapi::PluginManager& plugins) {
    std::vector<PluginChoice> result;
    for (const auto& [record, plugin] : plugins.instancesOf<Interface>())
        result.push_back({record->meta.id, record->meta.displayName});
    return result;
}

template <class Interface>
Interface& pluginById(const pluginapi::PluginManager& plugins, const QString& id,
                      const char* what) {
    QStringList known;
    for (const auto& [record, plugin] : plugins.instancesOf<Interface>()) {
        if (record->meta.id == id)
            return *plugin;
        known << record->meta.id;
    }
    throw InputError(QCoreApplication::translate("TravelRunner", "unknown %1 '%2' (known: %3)")
                         .arg(QString::fromLatin1(what), id,
                              known.isEmpty() ? QStringLiteral("none") : known.join(", "))
                         .toStdString());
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

std::vector<PluginChoice> travelPlanners(const pluginapi::PluginManager& plugins) {
    return choices<pluginapi::TravelPlugin>(plugins);
}

std::vector<PluginChoice> postProcessors(const pluginapi::PluginManager& plugins) {
    return choices<pluginapi::PostPlugin>(plugins);
}

document::TravelResult planDocumentTravel(const document::Document& document,
                                          const pluginapi::PluginManager& plugins) {
    const document::Plan plan = document.plan(document::PlanFrame::World, true);
    if (plan.nodeCount() == 0)
        throw InputError(QCoreApplication::translate(
                             "TravelRunner", "travel: there are no visible saved viewpoints to visit")
                             .toStdString());
    const document::TravelSettings& settings = document.travelSettings();
    const auto& planner =
        pluginById<pluginapi::TravelPlugin>(plugins, settings.plannerId, "travel planner");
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
    return result;
}

QStringList exportProgram(const document::Document& document,
                          const pluginapi::PluginManager& plugins,
                          const document::TravelResult& travel, const QString& mainFile) {
    const document::ExportSettings& settings = document.exportSettings();
    const auto& post =
        pluginById<pluginapi::PostPlugin>(plugins, settings.postId, "post-processor");
    const pluginapi::ParameterValues values = pluginapi::validateParameters(
        post.parameters(), settings.parameters.toVariantMap(), settings.postId);
    const QFileInfo target(mainFile);
    const std::vector<pluginapi::PostFile> files =
        post.generate(pluginapi::PostRequest{travel.path, travel.setNames, target.fileName()},
                      values);
    return pluginapi::writeProgramFiles(files, target.absoluteDir());
}

QString programSuffix(const pluginapi::PluginManager& plugins, const QString& postId) {
    for (const auto& [record, plugin] : plugins.instancesOf<pluginapi::PostPlugin>())
        if (record->meta.id == postId)
            return plugin->fileSuffix();
    return {};
}

} // namespace geocover::gui
