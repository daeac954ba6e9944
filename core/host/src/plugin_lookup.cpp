#include "host/plugin_lookup.h"

#include "geometry/error.h"

namespace geocover::host {

using pluginapi::PluginKind;

namespace {

bool isOfKind(const PluginRecord& record, PluginKind kind) {
    return record.meta.kind == pluginapi::pluginKindName(kind);
}

} // namespace

QString pluginKindNoun(PluginKind kind) {
    switch (kind) {
    case PluginKind::Importer:
        return QStringLiteral("importer");
    case PluginKind::Criterion:
        return QStringLiteral("criterion");
    case PluginKind::Travel:
        return QStringLiteral("travel planner");
    case PluginKind::Post:
        return QStringLiteral("post-processor");
    case PluginKind::Kinematics:
        return QStringLiteral("kinematics solver");
    case PluginKind::Coverage:
        return QStringLiteral("coverage planner");
    }
    return pluginapi::pluginKindName(kind);
}

QStringList pluginIds(const PluginManager& plugins, PluginKind kind) {
    QStringList ids;
    for (const PluginRecord& record : plugins.plugins())
        if (record.state == PluginRecord::State::Loaded && isOfKind(record, kind))
            ids << record.meta.id;
    ids.sort();
    ids.removeDuplicates();
    return ids;
}

QObject& findPlugin(const PluginManager& plugins, PluginKind kind, QStringView id) {
    const PluginRecord* refused = nullptr;
    for (const PluginRecord& record : plugins.plugins()) {
        if (record.meta.id != id || !isOfKind(record, kind))
            continue;
        if (record.state == PluginRecord::State::Loaded && record.instance)
            return *record.instance;
        if (!refused)
            refused = &record;
    }
    const QString noun = pluginKindNoun(kind);
    if (refused)
        throw InputError(QStringLiteral("%1 '%2' is not loaded (%3: %4)")
                             .arg(noun, id, pluginStateName(refused->state), refused->error)
                             .toStdString());
    const QStringList known = pluginIds(plugins, kind);
    const QString list =
        known.isEmpty()
            ? QStringLiteral("none, no %1 plugin is loaded").arg(pluginapi::pluginKindName(kind))
            : known.join(QStringLiteral(", "));
    throw InputError(
        QStringLiteral("unknown %1 '%2' (known: %3)").arg(noun, id, list).toStdString());
}

} // namespace geocover::host
