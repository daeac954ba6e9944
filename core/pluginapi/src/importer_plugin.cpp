#include "pluginapi/importer_plugin.h"

namespace geocover::pluginapi {

// Out of line so the vtables have one home in pluginapi rather than one per user.
ImporterPlugin::~ImporterPlugin() = default;
MonitoredImporter::~MonitoredImporter() = default;

} // namespace geocover::pluginapi
