#pragma once

#include "pluginapi/post_plugin.h"

#include <QDir>
#include <QStringList>
#include <vector>

namespace geocover::host {

/// Writes a post-processor's files into `dir`, all or nothing: each goes to a temporary beside
/// its target first and is renamed into place only once every one is complete, so a failure
/// leaves neither half a program nor a mix of old and new files. Returns the paths written.
/// Throws InputError "<path>: cannot write (<reason>)".
QStringList writeProgramFiles(const std::vector<pluginapi::PostFile>& files, const QDir& dir);

} // namespace geocover::host
