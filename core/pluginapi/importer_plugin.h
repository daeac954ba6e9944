#pragma once

#include "geometry/mesh.h"
#include "pluginapi/parameter_schema.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

/// The interface id of ImporterPlugin; bump the suffix on any incompatible change.
#define GEOCOVER_IMPORTER_IID "org.geocover.Importer/1"
/// The interface id of MonitoredImporter, the optional progress-and-Cancel companion.
#define GEOCOVER_MONITORED_IMPORTER_IID "org.geocover.MonitoredImporter/1"

namespace geocover::pluginapi {

/// A plugin that turns files of some CAD or mesh format into a triangle mesh (kind "importer").
/// Implementations must be usable from any thread at once (documents load in the background):
/// every method is const and keeps no mutable state between calls.
class ImporterPlugin {
public:
    virtual ~ImporterPlugin();

    /// Extensions claimed, lowercase, without the dot: {"step", "stp"}.
    virtual QStringList fileExtensions() const = 0;
    /// Human-readable format name for messages and file dialogs: "STEP/IGES".
    virtual QString formatName() const = 0;
    /// The import settings the user can change (e.g. tessellation tolerance).
    virtual ParameterSchema parameters() const = 0;
    /// Reads one file; `values` are validated against parameters(). The mesh is in millimetres,
    /// whatever unit the file uses. Throws InputError "<file>: reason" for anything wrong.
    virtual geometry::TriangleMesh importFile(const QString& path,
                                              const ParameterValues& values) const = 0;
};

/// Progress and Cancel for one import; either may be empty. An importer may call both from its
/// worker threads: `cancelled` even from several at once, `progress` never concurrently.
struct ImportMonitor {
    /// Polled during long work; once it returns true the import throws planning::Cancelled.
    std::function<bool()> cancelled;
    /// The fraction done, from 0 to 1, never decreasing.
    std::function<void(double fraction)> progress;

    bool isCancelled() const { return cancelled && cancelled(); }
    void report(double fraction) const {
        if (progress)
            progress(fraction);
    }
};

/// Optional second interface of an importer plugin (listed beside ImporterPlugin in its
/// Q_INTERFACES): the same import, reporting progress and stopping on Cancel. A separate
/// interface rather than a new virtual in ImporterPlugin, so importers built against
/// org.geocover.Importer/1 keep loading and working unchanged.
class MonitoredImporter {
public:
    virtual ~MonitoredImporter();

    /// ImporterPlugin::importFile with progress and Cancel: throws planning::Cancelled soon
    /// after `monitor.cancelled` returns true, InputError as importFile does.
    virtual geometry::TriangleMesh importMonitored(const QString& path,
                                                   const ParameterValues& values,
                                                   const ImportMonitor& monitor) const = 0;
};

} // namespace geocover::pluginapi

Q_DECLARE_INTERFACE(geocover::pluginapi::ImporterPlugin, GEOCOVER_IMPORTER_IID)
Q_DECLARE_INTERFACE(geocover::pluginapi::MonitoredImporter, GEOCOVER_MONITORED_IMPORTER_IID)
