#include "host/metadata_check.h"

#include "geometry/error.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>
#include <QRegularExpression>
#include <cmath>

namespace geocover::host {

using pluginapi::PluginKind;
using pluginapi::PluginMetadata;

namespace {

[[noreturn]] void fail(const QString& reason) {
    throw InputError(reason.toStdString());
}

QString requireString(const QJsonObject& meta, const char* key) {
    const QJsonValue value = meta.value(QLatin1String(key));
    if (value.isUndefined())
        fail(QStringLiteral("metadata has no %1").arg(QLatin1String(key)));
    if (!value.isString())
        fail(QStringLiteral("metadata %1 must be a string").arg(QLatin1String(key)));
    const QString text = value.toString().trimmed();
    if (text.isEmpty())
        fail(QStringLiteral("metadata %1 is empty").arg(QLatin1String(key)));
    return text;
}

QString checkIid(const QJsonObject& loaderMetaData) {
    const QJsonValue value = loaderMetaData.value(QLatin1String("IID"));
    if (!value.isString() || value.toString().isEmpty())
        fail(QStringLiteral("no IID: not a GeoCover plugin"));
    const QString iid = value.toString();
    if (pluginapi::pluginKindFromIid(iid))
        return iid;
    // Same interface, other version: say so, it is the likeliest mistake.
    const QString base = iid.section(QLatin1Char('/'), 0, 0);
    for (const QString& known : pluginapi::knownPluginIids()) {
        if (known.section(QLatin1Char('/'), 0, 0) == base)
            fail(QStringLiteral("interface %1 is not supported, this GeoCover speaks %2")
                     .arg(iid, known));
    }
    fail(QStringLiteral("unknown interface '%1' (known: %2)")
             .arg(iid, pluginapi::knownPluginIids().join(QLatin1String(", "))));
}

QString checkId(const QJsonObject& meta) {
    static const QRegularExpression pattern(QStringLiteral("^[a-z0-9]+(-[a-z0-9]+)*$"));
    const QString id = requireString(meta, "Id");
    if (!pattern.match(id).hasMatch())
        fail(QStringLiteral("Id '%1' must be lowercase letters, digits and single '-'").arg(id));
    return id;
}

int checkApiVersion(const QJsonObject& meta) {
    const QJsonValue value = meta.value(QLatin1String("ApiVersion"));
    if (value.isUndefined())
        fail(QStringLiteral("metadata has no ApiVersion"));
    const double number = value.toDouble(std::nan(""));
    if (!value.isDouble() || number != std::floor(number) || number < 0 || number > 1e6)
        fail(QStringLiteral("metadata ApiVersion must be a whole number"));
    const int api = static_cast<int>(number);
    if (api != pluginapi::kPluginApiVersion)
        fail(QStringLiteral("built for plugin API %1, this GeoCover speaks %2")
                 .arg(api)
                 .arg(pluginapi::kPluginApiVersion));
    return api;
}

QString checkKind(const QJsonObject& meta, const QString& iid) {
    const QString kind = requireString(meta, "Kind");
    const std::optional<PluginKind> parsed = pluginapi::pluginKindFromName(kind);
    if (!parsed) {
        QStringList names;
        for (PluginKind k : pluginapi::kAllPluginKinds)
            names << pluginapi::pluginKindName(k);
        fail(QStringLiteral("Kind '%1' is not one of %2")
                 .arg(kind, names.join(QLatin1String(", "))));
    }
    const PluginKind promised = *pluginapi::pluginKindFromIid(iid);
    if (*parsed != promised)
        fail(QStringLiteral("Kind '%1' does not match interface %2 (kind %3)")
                 .arg(kind, iid, pluginapi::pluginKindName(promised)));
    return kind;
}

QString checkVersion(const QJsonObject& meta, const char* key) {
    static const QRegularExpression pattern(QStringLiteral("^\\d{1,6}\\.\\d{1,6}\\.\\d{1,6}$"));
    const QString version = requireString(meta, key);
    if (!pattern.match(version).hasMatch())
        fail(QStringLiteral("%1 '%2' is not of the form x.y.z").arg(QLatin1String(key), version));
    return version;
}

// Versions are already x.y.z: compare numerically, part by part.
int compareVersions(const QString& a, const QString& b) {
    const QStringList pa = a.split(QLatin1Char('.'));
    const QStringList pb = b.split(QLatin1Char('.'));
    for (int i = 0; i < 3; ++i) {
        const int x = pa[i].toInt();
        const int y = pb[i].toInt();
        if (x != y)
            return x < y ? -1 : 1;
    }
    return 0;
}

} // namespace

PluginMetadata parsePluginMetadata(const QJsonObject& loaderMetaData) {
    PluginMetadata m;
    m.iid = checkIid(loaderMetaData);
    const QJsonValue metaValue = loaderMetaData.value(QLatin1String("MetaData"));
    if (!metaValue.isObject())
        fail(QStringLiteral("no MetaData object (is the plugin's JSON file empty?)"));
    const QJsonObject meta = metaValue.toObject();
    m.id = checkId(meta);
    // Before any other field: a plugin for another API may well have other fields.
    m.apiVersion = checkApiVersion(meta);
    m.kind = checkKind(meta, m.iid);
    m.version = checkVersion(meta, "Version");
    m.compatVersion = checkVersion(meta, "CompatVersion");
    if (compareVersions(m.compatVersion, m.version) > 0)
        fail(QStringLiteral("CompatVersion %1 is newer than Version %2")
                 .arg(m.compatVersion, m.version));
    m.displayName = requireString(meta, "DisplayName");
    m.description = requireString(meta, "Description");
    return m;
}

PluginMetadata parsePluginMetadataJson(const QByteArray& json) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        fail(QStringLiteral("metadata is not valid JSON: %1 at offset %2")
                 .arg(error.errorString())
                 .arg(error.offset));
    if (!doc.isObject())
        fail(QStringLiteral("metadata is not a JSON object"));
    return parsePluginMetadata(doc.object());
}

PluginMetadata readPluginMetadataUnchecked(const QJsonObject& loaderMetaData) {
    const QJsonObject meta = loaderMetaData.value(QLatin1String("MetaData")).toObject();
    const auto text = [&meta](const char* key) {
        return meta.value(QLatin1String(key)).toString();
    };
    PluginMetadata m;
    m.iid = loaderMetaData.value(QLatin1String("IID")).toString();
    m.id = text("Id");
    m.kind = text("Kind");
    m.version = text("Version");
    m.compatVersion = text("CompatVersion");
    m.displayName = text("DisplayName");
    m.description = text("Description");
    m.apiVersion = meta.value(QLatin1String("ApiVersion")).toInt();
    return m;
}

} // namespace geocover::host
