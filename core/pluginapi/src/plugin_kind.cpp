#include "pluginapi/plugin_kind.h"

#include "pluginapi/importer_plugin.h"

namespace geocover::pluginapi {

namespace {

struct KindInfo {
    PluginKind kind;
    const char* name;
    const char* iid;
};

// The criterion, travel and post interfaces are declared in their own headers as they arrive;
// their IIDs are fixed here already so metadata naming them is judged correctly.
constexpr KindInfo kKinds[] = {
    {PluginKind::Importer, "importer", GEOCOVER_IMPORTER_IID},
    {PluginKind::Criterion, "criterion", "org.geocover.StoppageCriterion/1"},
    {PluginKind::Travel, "travel", "org.geocover.TravelPlanner/1"},
    {PluginKind::Post, "post", "org.geocover.PostProcessor/1"},
    {PluginKind::Kinematics, "kinematics", "org.geocover.KinematicsSolver/1"},
    {PluginKind::Coverage, "coverage", "org.geocover.CoveragePlanner/2"},
};

const KindInfo& info(PluginKind kind) {
    for (const KindInfo& k : kKinds)
        if (k.kind == kind)
            return k;
    return kKinds[0]; // unreachable: every enumerator has a row
}

} // namespace

QString pluginKindName(PluginKind kind) {
    return QString::fromLatin1(info(kind).name);
}

std::optional<PluginKind> pluginKindFromName(QStringView name) {
    for (const KindInfo& k : kKinds)
        if (name == QLatin1String(k.name))
            return k.kind;
    return std::nullopt;
}

QString pluginKindIid(PluginKind kind) {
    return QString::fromLatin1(info(kind).iid);
}

std::optional<PluginKind> pluginKindFromIid(QStringView iid) {
    for (const KindInfo& k : kKinds)
        if (iid == QLatin1String(k.iid))
            return k.kind;
    return std::nullopt;
}

QStringList knownPluginIids() {
    QStringList iids;
    for (const KindInfo& k : kKinds)
        iids << QString::fromLatin1(k.iid);
    return iids;
}

} // namespace geocover::pluginapi
