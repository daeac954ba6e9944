#pragma once

#include "pluginapi/importer_plugin.h"

#include <QObject>

namespace geocover::plugins::step {

/// Importer "step": STEP and IGES through OpenCASCADE, tessellated with BRepMesh in parallel,
/// in mm, with progress and Cancel through OCCT's progress indicator (MonitoredImporter).
class StepImporterPlugin : public QObject,
                           public pluginapi::ImporterPlugin,
                           public pluginapi::MonitoredImporter {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID GEOCOVER_IMPORTER_IID FILE "step.json")
    Q_INTERFACES(geocover::pluginapi::ImporterPlugin geocover::pluginapi::MonitoredImporter)

public:
    QStringList fileExtensions() const override;
    QString formatName() const override;
    pluginapi::ParameterSchema parameters() const override;
    geometry::TriangleMesh importFile(const QString& path,
                                      const pluginapi::ParameterValues& values) const override;
    geometry::TriangleMesh importMonitored(const QString& path,
                                           const pluginapi::ParameterValues& values,
                                           const pluginapi::ImportMonitor& monitor) const override;
};

} // namespace geocover::plugins::step
