// The kinematics solver plugins, loaded through the real PluginManager: both load, OPW refuses
// the offset-wrist UR10 with a reason, and both solve a KR 16-2 pose to the same configuration.

#include "geometry/error.h"
#include "host/plugin_manager.h"
#include "pluginapi/kinematics_plugin.h"
#include "robot_test_support.h"

#include <QTest>

using namespace geocover;
using namespace geocover::robot;
using namespace geocover::robot::testing;

class TestKinematicsPlugins : public QObject {
    Q_OBJECT

    pluginapi::KinematicsPlugin* solver(const char* id) {
        for (const auto& [record, plugin] : m_plugins->instancesOf<pluginapi::KinematicsPlugin>())
            if (record->meta.id == QLatin1String(id))
                return plugin;
        return nullptr;
    }

    std::unique_ptr<host::PluginManager> m_plugins;

private slots:
    void initTestCase() {
        m_plugins = std::make_unique<host::PluginManager>(
            QStringList{QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins")});
        m_plugins->discover();
        QVERIFY(solver("opw"));
        QVERIFY(solver("kdl"));
        QCOMPARE(m_plugins->find(u"opw")->meta.kind, QStringLiteral("kinematics"));
    }

    void opwRefusesTheUr10() {
        const RobotModel ur10 = loadShipped("ur10");
        QVERIFY(solver("opw")->unsupportedReason(ur10).contains("spherical wrist"));
        QVERIFY_THROWS_EXCEPTION(InputError, solver("opw")->create(ur10, {}));
        QVERIFY(solver("kdl")->unsupportedReason(ur10).isEmpty());
    }

    void bothSolveTheSamePose() {
        const RobotModel model = loadShipped("kuka-kr16-2");
        const JointVector q = degrees(10, -80, 100, 20, 30, 40);
        const RigidTransform pose = forwardKinematics(model, q);
        for (const char* id : {"opw", "kdl"}) {
            auto* plugin = solver(id);
            const auto s = plugin->create(model, pluginapi::withDefaults(plugin->parameters()));
            QCOMPARE(QString::fromStdString(s->id()), QString::fromLatin1(id));
            const auto solutions = solveIk(*s, pose, &q);
            bool found = false;
            for (const JointVector& x : solutions)
                found = found || sameJoints(x, q, 1e-6);
            QVERIFY2(found, id);
        }
    }
};

QTEST_APPLESS_MAIN(TestKinematicsPlugins)
#include "test_kinematics_plugins.moc"
