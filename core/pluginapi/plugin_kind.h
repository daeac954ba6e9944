#pragma once

#include <QString>
#include <QStringList>
#include <QStringView>
#include <optional>

namespace geocover::pluginapi {

/// What a plugin does; each kind has exactly one interface, named by a versioned IID.
enum class PluginKind { Importer, Criterion, Travel, Post, Kinematics, Coverage };

/// Every kind, in a stable order (for listings and error messages).
inline constexpr PluginKind kAllPluginKinds[] = {PluginKind::Importer, PluginKind::Criterion,
                                                 PluginKind::Travel, PluginKind::Post,
                                                 PluginKind::Kinematics, PluginKind::Coverage};

/// The name used in plugin metadata and on the command line: "importer", "criterion", ...
QString pluginKindName(PluginKind kind);
/// Inverse of pluginKindName (exact, lowercase); nullopt for an unknown name.
std::optional<PluginKind> pluginKindFromName(QStringView name);
/// The interface IID this GeoCover speaks for a kind, e.g. "org.geocover.Importer/1".
QString pluginKindIid(PluginKind kind);
/// The kind whose interface has exactly this IID; nullopt for any other string.
std::optional<PluginKind> pluginKindFromIid(QStringView iid);
/// All interface IIDs this GeoCover speaks, in kind order.
QStringList knownPluginIids();

} // namespace geocover::pluginapi
