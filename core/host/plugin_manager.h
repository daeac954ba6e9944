#pragma once

#include "pluginapi/importer_plugin.h"
#include "pluginapi/plugin_metadata.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QStringView>
#include <utility>
#include <vector>

namespace geocover::host {

/// One plugin file found by discover(), accepted or not.
struct PluginRecord {
    enum class State {
        Loaded,   ///< metadata valid, library loaded, root object implements its interface
        Invalid,  ///< not a GeoCover plugin or metadata refused; never loaded
        Failed,   ///< metadata valid but the library did not load or lies about its interface
        Duplicate ///< valid, but another file already provides this id (first one wins)
    };

    pluginapi::PluginMetadata meta; ///< validated when Loaded or Duplicate; as found otherwise
    QString file;        ///< absolute path of the library
    State state = State::Invalid;
    QString error;               ///< why it is not Loaded; empty when Loaded
    QObject* instance = nullptr; ///< the root object when Loaded (owned by Qt's plugin loader)
};

/// "loaded", "invalid", "failed", "duplicate".
QString pluginStateName(PluginRecord::State state);

/// Finds, checks and loads plugins. Not a singleton: the programs and each test make their own.
/// Metadata is read and checked before any plugin code is loaded; a broken file of any sort only
/// yields a record with a readable error. Loaded libraries stay loaded for the process lifetime.
class PluginManager {
public:
    explicit PluginManager(QStringList searchPaths = defaultSearchPaths());

    /// $GEOCOVER_PLUGIN_PATH entries (':'-separated), <application dir>/../lib/geocover/plugins
    /// and the install prefix's plugin dir, in that order, without duplicates.
    static QStringList defaultSearchPaths();

    const QStringList& searchPaths() const { return m_searchPaths; }

    /// (Re)scans the search paths in order, each directory's files by name. Missing directories
    /// are skipped.
    void discover();

    /// Every file found by the last discover(), in discovery order.
    const std::vector<PluginRecord>& plugins() const { return m_plugins; }

    /// Loaded plugins whose root object implements Interface (declared with Q_DECLARE_INTERFACE).
    template <class Interface>
    std::vector<std::pair<const PluginRecord*, Interface*>> instancesOf() const {
        std::vector<std::pair<const PluginRecord*, Interface*>> result;
        for (const PluginRecord& record : m_plugins) {
            if (record.state != PluginRecord::State::Loaded)
                continue;
            if (auto* object = qobject_cast<Interface*>(record.instance))
                result.emplace_back(&record, object);
        }
        return result;
    }

    /// The first loaded importer claiming this extension (any case, with or without the dot).
    pluginapi::ImporterPlugin* importerForExtension(QStringView extension) const;
    /// The record with this id: the loaded one if there is one, else the first found.
    const PluginRecord* find(QStringView id) const;

private:
    PluginRecord inspect(const QString& file) const;
    void load(PluginRecord& record) const;

    QStringList m_searchPaths;
    std::vector<PluginRecord> m_plugins;
};

} // namespace geocover::host
