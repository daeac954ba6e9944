#include "host/panel_import.h"

#include "geometry/error.h"
#include "host/plugin_manager.h"
#include "io/mesh_reader.h"
#include "planning/cancel.h"

#include <QFile>
#include <QFileInfo>
#include <filesystem>

namespace geocover::host {

using pluginapi::ImporterPlugin;
using pluginapi::ImportMonitor;
using pluginapi::ParameterValues;

namespace {

// Share of the progress bar the reading takes; validation and clean-up take the rest.
constexpr double kReadShare = 0.95;

void throwIfCancelled(const ImportMonitor& monitor) {
    if (monitor.isCancelled())
        throw planning::Cancelled();
}

// Formats that only a plugin reads: without it the built-in reader would call them unknown,
// which sends the user looking in the wrong place.
QString pluginOnlyFormat(const QString& extension) {
    for (const char* ext : {"step", "stp", "iges", "igs"})
        if (extension == QLatin1String(ext))
            return QStringLiteral("step");
    return {};
}

void importWithPlugin(PanelImportResult& result, const QString& path, const PluginRecord& record,
                      const ImporterPlugin& importer, const PanelImportOptions& options) {
    const ParameterValues values = pluginapi::validateParameters(
        importer.parameters(), options.importerParameters, record.meta.id);
    ImportMonitor scaled;
    scaled.cancelled = options.monitor.cancelled;
    if (options.monitor.progress)
        scaled.progress = [&options](double f) { options.monitor.report(kReadShare * f); };
    result.mesh = importWithMonitor(record.instance, importer, path, values, scaled);
    result.format = importer.formatName();
    result.unitsFromFile = true;
}

void importBuiltIn(PanelImportResult& result, const QString& path,
                   const PanelImportOptions& options) {
    if (!options.importerParameters.isEmpty())
        result.warnings << QStringLiteral("importer parameters ignored (%1): %2 is read by the "
                                          "built-in mesh reader")
                               .arg(options.importerParameters.keys().join(QLatin1String(", ")),
                                    path);
    io::ReadOptions readOptions;
    readOptions.units = options.units;
    io::ReadResult read =
        io::readMeshFile(std::filesystem::path(QFile::encodeName(path).toStdString()), readOptions);
    result.mesh = std::move(read.mesh);
    result.format = QString::fromStdString(read.format);
    for (const std::string& warning : read.warnings)
        result.warnings << QString::fromStdString(warning);
    result.unitsFromFile = false;
}

} // namespace

geometry::TriangleMesh importWithMonitor(const QObject* plugin, const ImporterPlugin& importer,
                                         const QString& path, const ParameterValues& values,
                                         const ImportMonitor& monitor) {
    // By IID, as PluginManager checks interfaces: typeinfo is not shared across plugin modules.
    if (const auto* monitored = qobject_cast<const pluginapi::MonitoredImporter*>(plugin))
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

PanelImportResult importPanel(const QString& path, const PluginManager& plugins,
                              const PanelImportOptions& options) {
    PanelImportResult result;
    throwIfCancelled(options.monitor);
    options.monitor.report(0.0);
    const QString extension = QFileInfo(path).suffix().toLower();
    const ImporterPlugin* chosen = nullptr;
    const PluginRecord* chosenRecord = nullptr;
    for (const auto& [record, importer] : plugins.instancesOf<ImporterPlugin>()) {
        if (importer->fileExtensions().contains(extension, Qt::CaseInsensitive)) {
            chosen = importer;
            chosenRecord = record;
            break;
        }
    }
    if (chosen) {
        importWithPlugin(result, path, *chosenRecord, *chosen, options);
    } else if (const QString needed = pluginOnlyFormat(extension); !needed.isEmpty()) {
        const PluginRecord* record = plugins.find(needed);
        const QString why =
            record
                ? QStringLiteral("it is %1: %2").arg(pluginStateName(record->state), record->error)
                : QStringLiteral("it was not found");
        throw InputError(QStringLiteral("%1: reading .%2 files needs the '%3' importer plugin, "
                                        "but %4")
                             .arg(path, extension, needed, why)
                             .toStdString());
    } else {
        importBuiltIn(result, path, options);
        options.monitor.report(kReadShare);
    }
    throwIfCancelled(options.monitor);
    try {
        geometry::validateMesh(result.mesh);
        result.cleanup = geometry::cleanupMesh(result.mesh, options.cleanup);
    } catch (const InputError& e) {
        // The mesh checks know nothing of files; the user needs to know which one is bad.
        const std::string prefix = QFile::encodeName(path).toStdString() + ": ";
        const std::string message = e.what();
        throw InputError(message.starts_with(prefix) ? message : prefix + message);
    }
    throwIfCancelled(options.monitor);
    options.monitor.report(1.0);
    return result;
}

} // namespace geocover::host
