// Plugin metadata checks: every way a plugin's JSON can be wrong yields a readable reason, and
// the checks run on raw bytes too (what a fuzzer feeds).
#include "geometry/error.h"
#include "host/metadata_check.h"
#include "pluginapi/importer_plugin.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace geocover;
using namespace geocover::host;
using namespace geocover::pluginapi;

namespace {

QJsonObject validMeta() {
    return QJsonObject{
        {QStringLiteral("Id"), QStringLiteral("step")},
        {QStringLiteral("Kind"), QStringLiteral("importer")},
        {QStringLiteral("Version"), QStringLiteral("1.2.3")},
        {QStringLiteral("CompatVersion"), QStringLiteral("1.0.0")},
        {QStringLiteral("ApiVersion"), kPluginApiVersion},
        {QStringLiteral("DisplayName"), QStringLiteral("STEP importer")},
        {QStringLiteral("Description"), QStringLiteral("Reads STEP files.")},
    };
}

QJsonObject loaderObject(const QJsonObject& meta, const QString& iid = GEOCOVER_IMPORTER_IID) {
    // What QPluginLoader::metaData() returns: moc's keys around the plugin's own JSON.
    return QJsonObject{{QStringLiteral("IID"), iid},
                       {QStringLiteral("className"), QStringLiteral("SomePlugin")},
                       {QStringLiteral("MetaData"), meta}};
}

QJsonObject withField(const QString& key, const QJsonValue& value) {
    QJsonObject meta = validMeta();
    if (value.isUndefined())
        meta.remove(key);
    else
        meta.insert(key, value);
    return loaderObject(meta);
}

QByteArray bytes(const QJsonObject& object) {
    return QJsonDocument(object).toJson();
}

QString reasonFor(const QByteArray& json) {
    try {
        parsePluginMetadataJson(json);
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return QStringLiteral("<accepted>");
}

} // namespace

class TestPluginMetadata : public QObject {
    Q_OBJECT

private slots:
    void validMetadataIsParsed() {
        const PluginMetadata m = parsePluginMetadata(loaderObject(validMeta()));
        QCOMPARE(m.iid, QStringLiteral("org.geocover.Importer/1"));
        QCOMPARE(m.id, QStringLiteral("step"));
        QCOMPARE(m.kind, QStringLiteral("importer"));
        QCOMPARE(m.version, QStringLiteral("1.2.3"));
        QCOMPARE(m.compatVersion, QStringLiteral("1.0.0"));
        QCOMPARE(m.apiVersion, kPluginApiVersion);
        QCOMPARE(m.displayName, QStringLiteral("STEP importer"));
        QCOMPARE(m.description, QStringLiteral("Reads STEP files."));
    }

    void everyKindHasItsInterface() {
        for (PluginKind kind : kAllPluginKinds) {
            QJsonObject meta = validMeta();
            meta.insert(QStringLiteral("Kind"), pluginKindName(kind));
            const PluginMetadata m = parsePluginMetadata(loaderObject(meta, pluginKindIid(kind)));
            QCOMPARE(m.kind, pluginKindName(kind));
            QCOMPARE(pluginKindFromIid(m.iid), std::optional<PluginKind>(kind));
        }
    }

    void kindNamesAndIids() {
        QCOMPARE(pluginKindName(PluginKind::Importer), QStringLiteral("importer"));
        QCOMPARE(pluginKindName(PluginKind::Criterion), QStringLiteral("criterion"));
        QCOMPARE(pluginKindName(PluginKind::Travel), QStringLiteral("travel"));
        QCOMPARE(pluginKindName(PluginKind::Post), QStringLiteral("post"));
        QCOMPARE(pluginKindIid(PluginKind::Criterion),
                 QStringLiteral("org.geocover.StoppageCriterion/1"));
        QCOMPARE(pluginKindIid(PluginKind::Travel), QStringLiteral("org.geocover.TravelPlanner/1"));
        QCOMPARE(pluginKindIid(PluginKind::Post), QStringLiteral("org.geocover.PostProcessor/1"));
        QCOMPARE(pluginKindName(PluginKind::Kinematics), QStringLiteral("kinematics"));
        QCOMPARE(pluginKindIid(PluginKind::Kinematics),
                 QStringLiteral("org.geocover.KinematicsSolver/1"));
        QCOMPARE(pluginKindName(PluginKind::Coverage), QStringLiteral("coverage"));
        QCOMPARE(pluginKindIid(PluginKind::Coverage),
                 QStringLiteral("org.geocover.CoveragePlanner/2"));
        for (PluginKind kind : kAllPluginKinds) {
            QCOMPARE(pluginKindFromName(pluginKindName(kind)), std::optional<PluginKind>(kind));
            QCOMPARE(pluginKindFromIid(pluginKindIid(kind)), std::optional<PluginKind>(kind));
        }
        QVERIFY(!pluginKindFromName(u"Importer"));
        QVERIFY(!pluginKindFromName(u""));
        QVERIFY(!pluginKindFromIid(u"org.geocover.Importer/2"));
        QCOMPARE(knownPluginIids().size(), 6);
    }

    void brokenMetadataIsRefused_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("reason");
        const QString api = QString::number(kPluginApiVersion);
        const QString next = QString::number(kPluginApiVersion + 1);

        QJsonObject noIid = loaderObject(validMeta());
        noIid.remove(QStringLiteral("IID"));
        QTest::newRow("missing IID") << bytes(noIid) << "no IID: not a GeoCover plugin";
        QTest::newRow("empty IID")
            << bytes(loaderObject(validMeta(), QString())) << "no IID: not a GeoCover plugin";
        QTest::newRow("unknown IID")
            << bytes(loaderObject(validMeta(), QStringLiteral("org.example.Brush/1")))
            << "unknown interface 'org.example.Brush/1' (known: org.geocover.Importer/1, "
               "org.geocover.StoppageCriterion/1, org.geocover.TravelPlanner/1, "
               "org.geocover.PostProcessor/1, org.geocover.KinematicsSolver/1, "
               "org.geocover.CoveragePlanner/2)";
        QTest::newRow("other interface version")
            << bytes(loaderObject(validMeta(), QStringLiteral("org.geocover.Importer/2")))
            << "interface org.geocover.Importer/2 is not supported, this GeoCover speaks "
               "org.geocover.Importer/1";

        QJsonObject noMeta = loaderObject(validMeta());
        noMeta.remove(QStringLiteral("MetaData"));
        QTest::newRow("missing MetaData")
            << bytes(noMeta) << "no MetaData object (is the plugin's JSON file empty?)";
        QJsonObject metaArray = loaderObject(validMeta());
        metaArray.insert(QStringLiteral("MetaData"), QJsonArray{1, 2});
        QTest::newRow("MetaData not an object")
            << bytes(metaArray) << "no MetaData object (is the plugin's JSON file empty?)";

        QTest::newRow("missing Id") << bytes(withField(QStringLiteral("Id"), QJsonValue::Undefined))
                                    << "metadata has no Id";
        QTest::newRow("Id not a string")
            << bytes(withField(QStringLiteral("Id"), 7)) << "metadata Id must be a string";
        QTest::newRow("empty Id") << bytes(withField(QStringLiteral("Id"), QStringLiteral(" ")))
                                  << "metadata Id is empty";
        QTest::newRow("uppercase Id")
            << bytes(withField(QStringLiteral("Id"), QStringLiteral("Step")))
            << "Id 'Step' must be lowercase letters, digits and single '-'";
        QTest::newRow("underscore in Id")
            << bytes(withField(QStringLiteral("Id"), QStringLiteral("kuka_krl")))
            << "Id 'kuka_krl' must be lowercase letters, digits and single '-'";
        QTest::newRow("Id ending in dash")
            << bytes(withField(QStringLiteral("Id"), QStringLiteral("tsp-")))
            << "Id 'tsp-' must be lowercase letters, digits and single '-'";

        QTest::newRow("missing ApiVersion")
            << bytes(withField(QStringLiteral("ApiVersion"), QJsonValue::Undefined))
            << "metadata has no ApiVersion";
        QTest::newRow("ApiVersion as text") << bytes(withField(QStringLiteral("ApiVersion"), api))
                                            << "metadata ApiVersion must be a whole number";
        QTest::newRow("fractional ApiVersion")
            << bytes(withField(QStringLiteral("ApiVersion"), 1.5))
            << "metadata ApiVersion must be a whole number";
        QTest::newRow("next ApiVersion")
            << bytes(withField(QStringLiteral("ApiVersion"), kPluginApiVersion + 1))
            << QStringLiteral("built for plugin API %1, this GeoCover speaks %2").arg(next, api);
        QTest::newRow("ApiVersion 0")
            << bytes(withField(QStringLiteral("ApiVersion"), 0))
            << QStringLiteral("built for plugin API 0, this GeoCover speaks %1").arg(api);

        QTest::newRow("missing Kind")
            << bytes(withField(QStringLiteral("Kind"), QJsonValue::Undefined))
            << "metadata has no Kind";
        QTest::newRow("unknown Kind")
            << bytes(withField(QStringLiteral("Kind"), QStringLiteral("exporter")))
            << "Kind 'exporter' is not one of importer, criterion, travel, post, kinematics, "
               "coverage";
        QTest::newRow("Kind not matching IID")
            << bytes(withField(QStringLiteral("Kind"), QStringLiteral("criterion")))
            << "Kind 'criterion' does not match interface org.geocover.Importer/1 (kind importer)";
        QJsonObject criterionAsImporter = validMeta();
        QTest::newRow("importer Kind on criterion IID")
            << bytes(loaderObject(criterionAsImporter,
                                  QStringLiteral("org.geocover.StoppageCriterion/1")))
            << "Kind 'importer' does not match interface org.geocover.StoppageCriterion/1 (kind "
               "criterion)";

        QTest::newRow("missing Version")
            << bytes(withField(QStringLiteral("Version"), QJsonValue::Undefined))
            << "metadata has no Version";
        QTest::newRow("two-part Version")
            << bytes(withField(QStringLiteral("Version"), QStringLiteral("1.0")))
            << "Version '1.0' is not of the form x.y.z";
        QTest::newRow("suffixed Version")
            << bytes(withField(QStringLiteral("Version"), QStringLiteral("1.0.0-beta")))
            << "Version '1.0.0-beta' is not of the form x.y.z";
        QTest::newRow("numeric Version") << bytes(withField(QStringLiteral("Version"), 1))
                                         << "metadata Version must be a string";
        QTest::newRow("bad CompatVersion")
            << bytes(withField(QStringLiteral("CompatVersion"), QStringLiteral("v1.0.0")))
            << "CompatVersion 'v1.0.0' is not of the form x.y.z";
        QTest::newRow("CompatVersion newer than Version")
            << bytes(withField(QStringLiteral("CompatVersion"), QStringLiteral("1.10.0")))
            << "CompatVersion 1.10.0 is newer than Version 1.2.3";

        QTest::newRow("missing DisplayName")
            << bytes(withField(QStringLiteral("DisplayName"), QJsonValue::Undefined))
            << "metadata has no DisplayName";
        QTest::newRow("missing Description")
            << bytes(withField(QStringLiteral("Description"), QJsonValue::Undefined))
            << "metadata has no Description";

        QTest::newRow("not JSON") << QByteArray("{\"IID\": ") << "metadata is not valid JSON";
        QTest::newRow("JSON array") << QByteArray("[1, 2]") << "metadata is not a JSON object";
        QTest::newRow("empty bytes") << QByteArray() << "metadata is not valid JSON";
    }

    void brokenMetadataIsRefused() {
        QFETCH(QByteArray, json);
        QFETCH(QString, reason);
        const QString actual = reasonFor(json);
        // The reasons are shown to users as they are: compare them whole, except the JSON
        // parser's own wording.
        if (reason.startsWith(QLatin1String("metadata is not valid JSON")))
            QVERIFY2(actual.startsWith(reason), qPrintable(actual));
        else
            QCOMPARE(actual, reason);
        QVERIFY(!actual.contains(QLatin1Char('\n')));
    }

    void objectAndBytesAgree() {
        const QJsonObject object = loaderObject(validMeta());
        QCOMPARE(parsePluginMetadataJson(bytes(object)).id, parsePluginMetadata(object).id);
    }

    void uncheckedReadKeepsWhatIsThere() {
        QJsonObject meta = validMeta();
        meta.insert(QStringLiteral("ApiVersion"), kPluginApiVersion + 1);
        meta.insert(QStringLiteral("Id"), QStringLiteral("Odd Id"));
        meta.remove(QStringLiteral("Version"));
        const PluginMetadata m = readPluginMetadataUnchecked(loaderObject(meta));
        QCOMPARE(m.id, QStringLiteral("Odd Id"));
        QCOMPARE(m.apiVersion, kPluginApiVersion + 1);
        QVERIFY(m.version.isEmpty());
        QCOMPARE(m.kind, QStringLiteral("importer"));
    }
};

QTEST_APPLESS_MAIN(TestPluginMetadata)
#include "test_plugin_metadata.moc"
