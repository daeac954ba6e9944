#pragma once

#include "pluginapi/plugin_api_version.h"
#include "pluginapi/plugin_kind.h"

#include <QString>

namespace geocover::pluginapi {

/// What a plugin says about itself, read from its embedded JSON without loading its code (the
/// host checks it: host/metadata_check.h).
struct PluginMetadata {
    QString iid;           ///< interface the root object implements, e.g. "org.geocover.Importer/1"
    QString id;            ///< lowercase [a-z0-9-]+, used on the command line and in .cppproj
    QString kind;          ///< a pluginKindName(): "importer", "criterion", ...; matches the IID
    QString version;       ///< x.y.z
    QString compatVersion; ///< x.y.z, oldest version this one can stand in for
    QString displayName;
    QString description;
    int apiVersion = 0; ///< equals kPluginApiVersion once validated
};

} // namespace geocover::pluginapi
