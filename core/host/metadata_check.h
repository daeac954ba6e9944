#pragma once

#include "pluginapi/plugin_metadata.h"

#include <QByteArray>
#include <QJsonObject>

namespace geocover::host {

/// Validates QPluginLoader::metaData() ({"IID": ..., "MetaData": {...}}) and returns the fields.
/// Throws InputError with a one-line reason, e.g. "built for plugin API 2, this GeoCover speaks 1".
pluginapi::PluginMetadata parsePluginMetadata(const QJsonObject& loaderMetaData);

/// The same on raw JSON bytes (the loader object serialised); also throws for invalid JSON.
pluginapi::PluginMetadata parsePluginMetadataJson(const QByteArray& json);

/// Whatever string fields the metadata has, unchecked: lets a refused plugin still be listed
/// with its id and version next to the reason it was refused.
pluginapi::PluginMetadata readPluginMetadataUnchecked(const QJsonObject& loaderMetaData);

} // namespace geocover::host
