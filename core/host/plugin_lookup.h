#pragma once

#include "host/plugin_manager.h"
#include "pluginapi/plugin_kind.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QStringView>

namespace geocover::host {

/// What messages call a plugin of this kind: "importer", "criterion", "travel planner",
/// "post-processor", "kinematics solver", "coverage planner".
QString pluginKindNoun(pluginapi::PluginKind kind);

/// The ids of the loaded plugins of this kind, sorted: what `--criterion`, `--planner`, `--post`
/// and the GUI's menus may name.
QStringList pluginIds(const PluginManager& plugins, pluginapi::PluginKind kind);

/// The root object of the loaded plugin of this kind with this id, the one look-up of the CLI and
/// the GUI. Throws InputError, worded alike for every kind: "unknown travel planner 'x' (known:
/// boustrophedon, tsp)", "... (known: none, no travel plugin is loaded)", or, when a file with
/// that id was found but refused, "travel planner 'x' is not loaded (failed: <why>)".
QObject& findPlugin(const PluginManager& plugins, pluginapi::PluginKind kind, QStringView id);

/// The kind whose interface is Interface (one declared with Q_DECLARE_INTERFACE under a kind's
/// IID: CriterionPlugin, TravelPlugin, ...).
template <class Interface> pluginapi::PluginKind kindOf() {
    const auto kind =
        pluginapi::pluginKindFromIid(QString::fromLatin1(qobject_interface_iid<Interface*>()));
    Q_ASSERT(kind);
    return *kind;
}

/// findPlugin() as the kind's interface.
template <class Interface> Interface& pluginById(const PluginManager& plugins, QStringView id) {
    // findPlugin() returned a Loaded record's object, which PluginManager checked implements
    // the kind's IID, so the cast cannot fail.
    return *qobject_cast<Interface*>(&findPlugin(plugins, kindOf<Interface>(), id));
}

/// pluginIds() of Interface's kind.
template <class Interface> QStringList pluginIds(const PluginManager& plugins) {
    return pluginIds(plugins, kindOf<Interface>());
}

} // namespace geocover::host
