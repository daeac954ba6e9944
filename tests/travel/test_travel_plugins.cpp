// The travel planner plugins, loaded as the programs load them (PluginManager from the build
// tree's plugin folder), and the travel result file they are saved in.

#include "document/path_json.h"
#include "geometry/error.h"
#include "geometry/ray_caster.h"
#include "host/plugin_manager.h"
#include "pluginapi/travel_plugin.h"
#include "travel_fixtures.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

using namespace geocover;
using geocover::testing::flatGrid;

namespace {

const QString kPluginDir = QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins");

/// Runs f and returns the InputError message it throws (empty when it throws none).
template <class F> QString inputError(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

std::vector<planning::TravelStop> twoSets() {
    auto stops = flatGrid(0, 0, 3, 0, 2, 100.0);
    const auto b = flatGrid(1, -1, 2, 0, 3, 100.0, planning::Vec3(800, 0, 0));
    stops.insert(stops.end(), b.begin(), b.end());
    return stops;
}

QJsonObject mutate(QJsonObject json, const QString& key, const QJsonValue& value) {
    json.insert(key, value);
    return json;
}

} // namespace

class TestTravelPlugins : public QObject {
    Q_OBJECT

    host::PluginManager m_plugins{QStringList{kPluginDir}};

    pluginapi::TravelPlugin* planner(const char* id) {
        for (const auto& [record, plugin] : m_plugins.instancesOf<pluginapi::TravelPlugin>())
            if (record->meta.id == QLatin1String(id))
                return plugin;
        return nullptr;
    }

    planning::TravelPath run(const char* id, const QStringList& params,
                             const std::vector<planning::TravelStop>& stops,
                             planning::SegmentCheck check = {}) {
        pluginapi::TravelPlugin* p = planner(id);
        const auto values =
            pluginapi::parseParameterAssignments(p->parameters(), params, QString::fromLatin1(id));
        return p->plan(pluginapi::TravelRequest{stops, std::move(check), {}}, values);
    }

private slots:
    void initTestCase() {
        m_plugins.discover();
        QVERIFY2(planner("boustrophedon"), "boustrophedon plugin not loaded");
        QVERIFY2(planner("tsp"), "tsp plugin not loaded");
        for (const char* id : {"boustrophedon", "tsp"}) {
            const host::PluginRecord* r = m_plugins.find(QString::fromLatin1(id));
            QVERIFY(r);
            QCOMPARE(r->meta.kind, QStringLiteral("travel"));
            QCOMPARE(r->meta.iid, QStringLiteral(GEOCOVER_TRAVEL_IID));
        }
    }

    void schemasDeclareTheMoveSettings() {
        for (const char* id : {"boustrophedon", "tsp"}) {
            QStringList keys;
            for (const pluginapi::ParameterSpec& s : planner(id)->parameters())
                keys << s.key;
            for (const char* key : {"clearance_mm", "link", "lift_mm", "travel_speed_mm_s",
                                    "approach_speed_mm_s", "rotation_speed_deg_s", "dwell_s"})
                QVERIFY2(keys.contains(QString::fromLatin1(key)), key);
        }
        QVERIFY(!inputError([&] { run("tsp", {"dwell_s=-3"}, twoSets()); }).isEmpty());
    }

    void boustrophedonPluginRunsThePaperOrder() {
        const auto stops = twoSets();
        const planning::TravelPath path =
            run("boustrophedon", {"optimize_set_order=false", "dwell_s=3"}, stops);
        planning::BoustrophedonOptions options;
        options.optimizeSetOrder = false;
        const auto expected = planning::boustrophedonOrder(stops, options);
        QCOMPARE(path.order.size(), expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k) {
            QCOMPARE(path.order[k].set, expected[k].set);
            QVERIFY(path.order[k].index == expected[k].index);
        }
        QCOMPARE(path.settings.dwellS, 3.0);
        QCOMPARE(path.liftedLinks, std::size_t{1}); // the one link between the two sets
        QVERIFY(path.cycleTimeS > 3.0 * stops.size());
    }

    void tspPluginIsDeterministicForASeed() {
        const auto stops = twoSets();
        const auto a = run("tsp", {"seed=7", "restarts=3"}, stops);
        const auto b = run("tsp", {"seed=7", "restarts=3"}, stops);
        QCOMPARE(a.order.size(), stops.size());
        for (std::size_t k = 0; k < stops.size(); ++k)
            QVERIFY(a.order[k].index == b.order[k].index && a.order[k].set == b.order[k].set);
        QCOMPARE(a.lengthMm, b.lengthMm);
    }

    void checkedLinksNeedThePanel() {
        const QString message = inputError([&] { run("tsp", {"link=checked"}, twoSets()); });
        QVERIFY2(message.contains("link") && message.contains("panel"), qPrintable(message));
        geometry::TriangleMesh floor;
        floor.positions = {{-500, -500, 0}, {2000, -500, 0}, {2000, 1000, 0}, {-500, 1000, 0}};
        floor.triangles = {{0, 1, 2}, {0, 2, 3}};
        const geometry::RayCaster caster(floor);
        const auto path =
            run("boustrophedon", {"link=checked"}, twoSets(), planning::panelSegmentCheck(caster));
        QCOMPARE(path.liftedLinks, std::size_t{0}); // nothing stands between the viewpoints
        QCOMPARE(path.blockedLinks, std::size_t{0});
        QVERIFY(!inputError([&] { run("boustrophedon", {}, {}); }).isEmpty());
    }

    void planStopsComeSetBySet() {
        document::Plan plan;
        for (int s = 0; s < 2; ++s) {
            document::ViewpointSet set;
            set.name = QStringLiteral("panel side %1").arg(s);
            for (const planning::TravelStop& t : flatGrid(s, 0, 2, 0, 2, 100.0)) {
                planning::Node n;
                n.index = t.index;
                n.viewpoint = t.pose;
                set.nodes.push_back(n);
            }
            plan.sets.push_back(set);
        }
        const auto stops = document::travelStops(plan);
        QCOMPARE(stops.size(), std::size_t{8});
        QCOMPARE(stops[5].set, 1);
        QVERIFY(stops[5].index == plan.sets[1].nodes[1].index);
        QCOMPARE(document::setNames(plan),
                 QStringList({QStringLiteral("panel side 0"), QStringLiteral("panel side 1")}));
    }

    void pathFileRoundTrips() {
        document::TravelResult r;
        r.planner = QStringLiteral("boustrophedon");
        r.parameters = {{"dwell_s", 3.0}};
        r.planFile = QStringLiteral("plan.json");
        r.meshFile = QStringLiteral("panel.stl");
        r.setNames = {QStringLiteral("a"), QStringLiteral("b")};
        r.path = run("boustrophedon", {"dwell_s=3"}, twoSets());
        const QJsonObject json = document::travelToJson(r);
        for (const char* key :
             {"planner", "order", "moves", "length_mm", "cycle_time_s", "waypoints", "settings"})
            QVERIFY2(json.contains(QLatin1String(key)), key);
        QCOMPARE(json["order"].toArray().size(), 12);
        for (const QJsonValue& stop : json["order"].toArray())
            QCOMPARE(stop["set_name"].toString(), r.setNames[stop["set"].toInt()]);

        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("path.json"));
        document::writeTravelFile(r, file);
        const document::TravelResult back = document::readTravelFile(file);
        QCOMPARE(back.planner, r.planner);
        QCOMPARE(back.setNames, r.setNames);
        QCOMPARE(back.path.order.size(), r.path.order.size());
        QCOMPARE(back.path.waypoints.size(), r.path.waypoints.size());
        for (std::size_t k = 0; k < r.path.waypoints.size(); ++k) {
            QCOMPARE(back.path.waypoints[k].kind, r.path.waypoints[k].kind);
            QCOMPARE(back.path.waypoints[k].stop, r.path.waypoints[k].stop);
            QVERIFY(
                (back.path.waypoints[k].pose.position - r.path.waypoints[k].pose.position).norm() <
                1e-9);
        }
        QVERIFY(std::abs(back.path.lengthMm - r.path.lengthMm) < 1e-6);
        QVERIFY(std::abs(back.path.cycleTimeS - r.path.cycleTimeS) < 1e-9);
        QCOMPARE(back.path.moves, r.path.moves);
        QCOMPARE(back.path.liftedLinks, r.path.liftedLinks);
        QVERIFY(document::isTravelJson(json));
    }

    void damagedPathFilesAreRefusedClearly() {
        document::TravelResult r;
        r.planner = QStringLiteral("tsp");
        r.path = run("tsp", {}, twoSets());
        const QJsonObject good = document::travelToJson(r);
        auto refuse = [](const QJsonObject& json) {
            return inputError([&] { document::travelFromJson(json, QStringLiteral("p.json")); });
        };
        QVERIFY(refuse(good).isEmpty());
        QVERIFY(refuse(mutate(good, "version", 99)).contains("newer"));
        QVERIFY(refuse(mutate(good, "format", "geocover-plan")).contains("format"));

        QJsonObject noOrder = good;
        noOrder.remove("order");
        QVERIFY(refuse(noOrder).contains("p.json: order: missing"));

        QJsonArray waypoints = good["waypoints"].toArray();
        QJsonObject w = waypoints[1].toObject();
        w["axis"] = QJsonArray{0.0, 0.0, -2.0};
        waypoints[1] = w;
        QVERIFY(refuse(mutate(good, "waypoints", waypoints)).contains("waypoints[1]: axis"));

        waypoints = good["waypoints"].toArray();
        waypoints.removeAt(1); // the first viewpoint: the others no longer visit in turn
        QVERIFY(refuse(mutate(good, "waypoints", waypoints)).contains("in turn"));

        QJsonObject settings = good["settings"].toObject();
        settings["link"] = QStringLiteral("teleport");
        QVERIFY(refuse(mutate(good, "settings", settings)).contains("settings.link"));

        QTemporaryDir dir;
        const QString junk = dir.filePath(QStringLiteral("junk.json"));
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": ");
        f.close();
        QVERIFY(inputError([&] { document::readTravelFile(junk); }).contains("junk.json"));
    }
};

QTEST_GUILESS_MAIN(TestTravelPlugins)
#include "test_travel_plugins.moc"
