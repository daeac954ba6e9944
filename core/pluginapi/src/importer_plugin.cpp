#include "pluginapi/importer_plugin.h"

#include "planning/cancel.h"

namespace geocover::pluginapi {

// Out of line so the vtables have one home in pluginapi rather than one per user.
ImporterPlugin::~ImporterPlugin() = default;
MonitoredImporter::~MonitoredImporter() = default;

geometry::TriangleMesh importWithMonitor(const QObject* plugin, const ImporterPlugin& importer,
                                         const QString& path, const ParameterValues& values,
                                         const ImportMonitor& monitor) {
    // By IID, as PluginManager checks interfaces: typeinfo is not shared across plugin modules.
    if (const auto* monitored = qobject_cast<const MonitoredImporter*>(plugin))
        return monitored->importMonitored(path, values, monitor);
    if (monitor.isCancelled())
        throw planning::Cancelled();
    monitor.report(0.0);
    geometry::TriangleMesh mesh = importer.importFile(path, values);
    if (monitor.isCancelled())
        throw planning::Cancelled();
    monitor.report(1.0);
    return mesh;
}

} // namespace geocover::pluginapi
