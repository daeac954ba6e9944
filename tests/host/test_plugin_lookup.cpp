// host::findPlugin / pluginById / pluginIds, the one look-up of a plugin by kind and id: the real
// plugins are found by id, an unknown id gets the one message listing the known ids of its kind,
// an empty manager says none is loaded, and a refused file says why.
#include "geometry/error.h"
#include "host/plugin_lookup.h"
#include "host/plugin_manager.h"
#include "pluginapi/criterion_plugin.h"
#include "pluginapi/post_plugin.h"
#include "pluginapi/travel_plugin.h"

#include <QDir>
#include <QTest>

using namespace geocover;
using geocover::pluginapi::PluginKind;

namespace {

const QString kRealPluginDir =
    QDir::cleanPath(QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins"));
const QString kFixtureDir = QStringLiteral(GEOCOVER_FIXTURE_PLUGIN_DIR);

QString lookupError(const host::PluginManager& plugins, PluginKind kind, const QString& id) {
    try {
        host::findPlugin(plugins, kind, id);
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestPluginLookup : public QObject {
    Q_OBJECT

    host::PluginManager m_real{QStringList{kRealPluginDir}};

private slots:
    void initTestCase() { m_real.discover(); }

    void kindsOfInterfaces() {
        QCOMPARE(host::kindOf<pluginapi::CriterionPlugin>(), PluginKind::Criterion);
        QCOMPARE(host::kindOf<pluginapi::TravelPlugin>(), PluginKind::Travel);
        QCOMPARE(host::kindOf<pluginapi::PostPlugin>(), PluginKind::Post);
    }

    void idsOfAKindSorted() {
        QCOMPARE(host::pluginIds<pluginapi::TravelPlugin>(m_real),
                 (QStringList{"boustrophedon", "tsp"}));
        QCOMPARE(host::pluginIds<pluginapi::CriterionPlugin>(m_real),
                 (QStringList{"direct", "indirect"}));
        QCOMPARE(host::pluginIds(m_real, PluginKind::Post),
                 (QStringList{"abb-rapid", "gcode", "kuka-krl"}));
    }

    void findsByKindAndId() {
        const pluginapi::TravelPlugin& tsp =
            host::pluginById<pluginapi::TravelPlugin>(m_real, u"tsp");
        QVERIFY(!tsp.parameters().empty());
        QObject& direct = host::findPlugin(m_real, PluginKind::Criterion, u"direct");
        QVERIFY(qobject_cast<pluginapi::CriterionPlugin*>(&direct));
    }

    // The same id under another kind is not a match: a travel planner is no post-processor.
    void idOfAnotherKindIsUnknown() {
        QCOMPARE(
            lookupError(m_real, PluginKind::Post, QStringLiteral("tsp")),
            QStringLiteral("unknown post-processor 'tsp' (known: abb-rapid, gcode, kuka-krl)"));
    }

    void unknownIdListsTheKnownOnes() {
        QCOMPARE(lookupError(m_real, PluginKind::Travel, QStringLiteral("nope")),
                 QStringLiteral("unknown travel planner 'nope' (known: boustrophedon, tsp)"));
        QCOMPARE(lookupError(m_real, PluginKind::Criterion, QStringLiteral("nope")),
                 QStringLiteral("unknown criterion 'nope' (known: direct, indirect)"));
    }

    void noPluginOfTheKindLoaded() {
        host::PluginManager empty{QStringList{}};
        empty.discover();
        QCOMPARE(lookupError(empty, PluginKind::Travel, QStringLiteral("tsp")),
                 QStringLiteral("unknown travel planner 'tsp' (known: none, no travel plugin is "
                                "loaded)"));
        QVERIFY(host::pluginIds(empty, PluginKind::Travel).isEmpty());
    }

    // The fixture directory holds an importer built for the next plugin API: found, refused, and
    // the look-up says so instead of calling it unknown.
    void refusedPluginSaysWhy() {
        host::PluginManager fixtures{QStringList{kFixtureDir}};
        fixtures.discover();
        QVERIFY(fixtures.find(u"fixture-api-next"));
        const QString message =
            lookupError(fixtures, PluginKind::Importer, QStringLiteral("fixture-api-next"));
        QVERIFY2(message.startsWith(QStringLiteral("importer 'fixture-api-next' is not loaded "
                                                   "(invalid: ")),
                 qPrintable(message));
    }
};

QTEST_GUILESS_MAIN(TestPluginLookup)
#include "test_plugin_lookup.moc"
