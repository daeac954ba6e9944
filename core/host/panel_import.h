#pragma once

#include "geometry/mesh.h"
#include "geometry/mesh_cleanup.h"
#include "io/units.h"
#include "pluginapi/importer_plugin.h"
#include "pluginapi/parameter_schema.h"

#include <QString>
#include <QStringList>

namespace geocover::host {

class PluginManager;

struct PanelImportOptions {
    /// Unit of the file's numbers, for formats that carry none (STL, OBJ, PLY); CAD formats
    /// bring their own and ignore this.
    io::LengthUnit units = io::LengthUnit::Millimetre;
    /// For the importer plugin that reads the file, checked against its schema.
    pluginapi::ParameterValues importerParameters;
    geometry::CleanupOptions cleanup;
    /// Progress (the whole import, reading to clean-up) and Cancel; importer plugins that
    /// implement MonitoredImporter report and stop while they read, others only between steps.
    pluginapi::ImportMonitor monitor;
};

struct PanelImportResult {
    geometry::TriangleMesh mesh;     ///< millimetres, validated and cleaned
    geometry::CleanupReport cleanup; ///< what clean-up changed
    QString format;                  ///< "STL", "STEP/IGES", ...
    QStringList warnings;            ///< for the user; the import still succeeded
    bool unitsFromFile = false;      ///< true when the file said its unit (options.units unused)
};

/// Imports any panel file, the one entry point of the CLI and the GUI: extensions claimed by a
/// loaded importer plugin go to it, all others to the built-in mesh reader; then the mesh is
/// validated and cleaned. Throws InputError "<file>: reason", or planning::Cancelled when
/// options.monitor asked to stop.
PanelImportResult importPanel(const QString& path, const PluginManager& plugins,
                              const PanelImportOptions& options = {});

/// Imports through `importer`, whose plugin root object is `plugin`: with progress and Cancel
/// when the plugin implements MonitoredImporter, otherwise with importFile(), Cancel checked
/// before and after it and progress 0 then 1. Throws planning::Cancelled or InputError.
geometry::TriangleMesh importWithMonitor(const QObject* plugin,
                                         const pluginapi::ImporterPlugin& importer,
                                         const QString& path,
                                         const pluginapi::ParameterValues& values,
                                         const pluginapi::ImportMonitor& monitor);

} // namespace geocover::host
