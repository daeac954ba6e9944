// File → Export Program for a project with a robot cell (issue 16), offscreen: the program is
// the cell's (the Document's simulation run first when there is none): every KRL target has S
// and T, the header carries the simulation's cycle time; a viewpoint out of reach asks before
// exporting — Cancel writes nothing, "Export Anyway" writes and says so in the Messages dock; a
// travel path out of date (the panel moved) is shown in red and planned again by the export.

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/travel_staleness.h"
#include "geometry/mesh.h"
#include "geometry/panel_mesh.h"
#include "gui_fixtures.h"
#include "planning/viewpoint.h"
#include "widgets/message_log.h"
#include "widgets/travel_dock.h"

#include <QFile>
#include <QLabel>
#include <QRegularExpression>
#include <QUndoStack>

using namespace geocover;
using namespace geocover::gui;

namespace {

QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Centres of the panel's upward faces, and their x range.
std::vector<geometry::Vec3> upwardCentres(const geometry::TriangleMesh& mesh) {
    std::vector<geometry::Vec3> out;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        if (geometry::faceNormal(mesh, f).z() > 0.99) {
            geometry::Vec3 c = geometry::Vec3::Zero();
            for (const auto v : mesh.triangles[f])
                c += mesh.positions[static_cast<std::size_t>(v)] / 3.0;
            out.push_back(c);
        }
    return out;
}

/// A saved set looking straight down at `points` from 300 mm.
document::SavedSet setLookingDown(const std::vector<geometry::Vec3>& points, const QString& name) {
    auto nodes = std::make_shared<document::SetNodes>();
    for (std::size_t k = 0; k < points.size(); ++k) {
        planning::Node n;
        n.index = {static_cast<int>(k), 0};
        n.position = points[k];
        n.normal = geometry::Vec3::UnitZ();
        n.tangent = geometry::Vec3::UnitX();
        n.binormal = geometry::Vec3::UnitY();
        n.viewpoint = planning::viewpointAt(n.position, n.normal, n.tangent, n.binormal, 300.0);
        n.active = false;
        n.leaf = true;
        nodes->nodes.push_back(n);
    }
    document::SavedSet set;
    set.name = name;
    set.origin.criterionId = QStringLiteral("direct");
    set.nodes = std::move(nodes);
    set.stats.nodes = points.size();
    return set;
}

} // namespace

class TestGuiRobotExport : public QObject {
    Q_OBJECT

    test::ScriptedPrompts m_prompts;
    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    std::vector<geometry::Vec3> m_near, m_far;

    document::Document& doc() { return m_window->document(); }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void init() {
        m_window = std::make_unique<MainWindow>();
        m_window->setPrompts(m_prompts.prompts());
        m_window->openSample(QStringLiteral("flat-plate"));
        QVERIFY(m_window->waitForIdle());
        QVERIFY(doc().hasPanel());
        const std::vector<geometry::Vec3> up = upwardCentres(doc().panelMesh()->mesh());
        QVERIFY(!up.empty());
        double xmin = up.front().x(), xmax = xmin;
        for (const geometry::Vec3& c : up) {
            xmin = std::min(xmin, c.x());
            xmax = std::max(xmax, c.x());
        }
        // Three viewpoints near the low-x end, one at the far end (1 m on).
        m_near.clear();
        m_far.clear();
        for (const geometry::Vec3& c : up) {
            if (c.x() < xmin + 150.0 && m_near.size() < 3)
                m_near.push_back(c);
            if (c.x() > xmax - 50.0 && m_far.empty())
                m_far.push_back(c);
        }
        QCOMPARE(m_near.size(), std::size_t(3));
        QCOMPARE(m_far.size(), std::size_t(1));
        // The KR 16 800 mm before the low-x end and 400 mm below: the near viewpoints are
        // within its 1.6 m reach, the far one (1.8 m away) is not.
        document::RobotCell cell;
        cell.robotId = QStringLiteral("kuka-kr16-2");
        cell.mount[2] = 150.0;
        cell.base = {xmin - 800.0, m_near.front().y(), m_near.front().z() - 400.0, 0, 0, 0};
        doc().setCell(cell);
    }

    void cleanup() {
        doc().undoStack()->setClean();
        m_window.reset();
    }

    void exportCarriesTheCellsProgram() {
        doc().addSet(setLookingDown(m_near, QStringLiteral("near")));
        m_window->actions().planPath->trigger();
        QVERIFY(!doc().travelSettings().result.isEmpty());
        const QString src = m_dir.filePath("cell.src");
        m_prompts.files.enqueue(src);
        m_window->actions().exportProgram->trigger();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(doc().simulation()); // run for the export
        QVERIFY(QFile::exists(src));
        const QByteArray dat = readFile(m_dir.filePath("cell.dat"));
        int targets = 0, axes = 0;
        for (const QByteArray& line : dat.split('\n')) {
            if (line.startsWith("DECL E6POS")) {
                ++targets;
                QVERIFY2(line.contains(",S ") && line.contains(",T "), line.constData());
            }
            axes += line.startsWith("DECL E6AXIS") ? 1 : 0;
        }
        // Approach, viewpoint, retract for each of the three, home twice: S and T, or joints
        // for home and a PTP target at a sign boundary (looking straight down, A4 = 0).
        QCOMPARE(targets + axes, 9 + 2);
        QVERIFY(targets >= 6); // viewpoints and retracts are LIN: Cartesian
        const QRegularExpression cycle(QStringLiteral("Robot cycle ([0-9.]+) s, (\\d+) moves"));
        const auto m = cycle.match(QString::fromLatin1(readFile(src)));
        QVERIFY(m.hasMatch());
        QCOMPARE_LE(std::abs(m.captured(1).toDouble() - doc().simulation()->result.cycleTimeS),
                    0.005);
        QCOMPARE(m.captured(2).toInt(), 4); // home → three viewpoints → home
    }

    // The panel moved after Plan Path: the Travel dock says in red that the path is out of
    // date; Export Program plans it again first (the program is the new path's) and says so.
    void stalePathIsShownAndPlannedAgainOnExport() {
        doc().addSet(setLookingDown(m_near, QStringLiteral("near")));
        m_window->actions().planPath->trigger();
        auto* stale = m_window->travelDock().findChild<QLabel*>(QStringLiteral("travelPathStale"));
        QVERIFY(stale && stale->isHidden());
        Eigen::Matrix4d moved = Eigen::Matrix4d::Identity();
        moved(1, 3) = 20.0;
        doc().setPlacement(moved);
        QVERIFY(!stale->isHidden());
        QVERIFY2(stale->text().contains(TravelDock::tr("the panel placement changed")),
                 qPrintable(stale->text()));
        QCOMPARE(document::travelStaleness(doc()), document::TravelStaleness::PlacementChanged);

        const QString src = m_dir.filePath("replanned.src");
        m_prompts.files.enqueue(src);
        m_window->actions().exportProgram->trigger();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(QFile::exists(src));
        QCOMPARE(document::travelStaleness(doc()), document::TravelStaleness::Current);
        QVERIFY(stale->isHidden());
        QVERIFY2(m_window->messages().lines().join('\n').contains("planned it again"),
                 qPrintable(m_window->messages().lines().join('\n')));
        // The simulation exported is the new path's, with the panel 20 mm along y.
        QVERIFY(doc().simulation());
        const auto& stops = doc().simulation()->stops;
        QCOMPARE(stops.size(), m_near.size());
        for (const planning::TravelStop& stop : stops) {
            bool found = false;
            for (const geometry::Vec3& p : m_near)
                found =
                    found || (stop.pose.position - (p + geometry::Vec3(0, 20, 300))).norm() < 1e-6;
            QVERIFY(found);
        }
    }

    void unreachableViewpointAsksBeforeExporting() {
        doc().addSet(setLookingDown(m_near, QStringLiteral("near")));
        doc().addSet(setLookingDown(m_far, QStringLiteral("far")));
        m_window->actions().planPath->trigger();
        const QString src = m_dir.filePath("far.src");
        m_prompts.questions.clear();
        m_prompts.files.enqueue(src);
        m_prompts.choices.enqueue(-1); // Cancel
        m_window->actions().exportProgram->trigger();
        QCOMPARE(m_prompts.questions.size(), 1);
        QVERIFY2(m_prompts.questions.front().contains("1 unreachable"),
                 qPrintable(m_prompts.questions.front()));
        QVERIFY(m_prompts.questions.front().contains("out_of_reach"));
        QVERIFY(!QFile::exists(src));

        m_prompts.files.clear();
        m_prompts.files.enqueue(src);
        m_prompts.choices.enqueue(0); // Export Anyway
        m_window->actions().exportProgram->trigger();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QVERIFY(QFile::exists(src));
        QVERIFY(m_window->messages().lines().join('\n').contains("out_of_reach"));
    }
};

QTEST_MAIN(TestGuiRobotExport)
#include "test_gui_robot_export.moc"
