// Property test: thousands of random command sequences (seeded, deterministic), with undo and
// redo mixed in, undone to the start restore the initial document exactly and redone to the
// end restore the final one; some are also saved and loaded back.
#include "document/placement.h"
#include "document_test_support.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"

#include <QJsonDocument>
#include <QTest>
#include <QUndoStack>
#include <random>

using namespace geocover;
using namespace geocover::document;

namespace {

constexpr int kSequences = 2500;
constexpr int kMaxLength = 24;

class RandomEditor {
public:
    RandomEditor(Document& d, std::uint32_t seed)
        : m_d(d)
        , m_rng(seed) {}

    /// One random user action (or undo / redo); returns its name for failure messages.
    const char* step() {
        switch (pick(24)) {
        case 0:
            m_d.undoStack()->undo();
            return "undo";
        case 1:
            m_d.undoStack()->redo();
            return "redo";
        case 2:
            m_d.addSession(m_rng() % 2 ? std::optional(randomPoint()) : std::nullopt);
            return "add session";
        case 3:
            if (const SessionId s = session(); s != SessionId::None)
                m_d.removeSession(s);
            return "remove session";
        case 4:
            if (const SessionId s = session(); s != SessionId::None)
                m_d.setStartPoint(s, randomPoint(), m_rng() % 2);
            return "move start";
        case 5:
            if (const SessionId s = session(); s != SessionId::None)
                m_d.rotateStart(s, uniform(-30, 30));
            return "rotate";
        case 6:
            if (const SessionId s = session(); s != SessionId::None)
                m_d.setStartAngle(s, uniform(-400, 400));
            return "angle";
        case 7:
            if (const SessionId s = session(); s != SessionId::None)
                m_d.stepProjectionFactor(s, pick(5) - 2);
            return "pf step";
        case 8:
            if (const SessionId s = session(); s != SessionId::None)
                m_d.setProjectionFactor(s, uniform(0.5, 2.0));
            return "pf";
        case 9:
            if (const SessionId s = session(); s != SessionId::None) {
                if (m_rng() % 2)
                    m_d.setCriterion(s, "direct",
                                     {{"rmin", uniform(0.5, 0.8)}, {"rmax", uniform(1.1, 1.5)}});
                else
                    m_d.setCriterion(s, "indirect", {{"theta_n", uniform(20, 80)}});
            }
            return "criterion";
        case 10: {
            planning::CameraModel c = m_d.camera();
            c.standoffMm = uniform(100, 600);
            c.vfovDeg = uniform(10, 40);
            m_d.setCamera(c);
            return "camera";
        }
        case 11:
            m_d.setPlanningSettings(PlanningSettings{uniform(5, 90)});
            return "settings";
        case 12:
            m_d.setPlacement(rotationAbout(pick(3), uniform(-180, 180),
                                           geometry::Vec3(uniform(-9, 9), 0, uniform(-9, 9))));
            return "placement";
        case 13:
            m_d.setOuterSideFlipped(!m_d.outerSideFlipped());
            return "outer side";
        case 14:
            m_d.importPanel(test::samplePanel(m_rng() % 2 ? "flat-plate" : "saddle", 0.1),
                            "/p/" + QString::number(pick(100)), "mm", {});
            return "import";
        case 15:
            m_d.addSet(test::syntheticSet(1 + pick(12), uniform(-500, 500), "r"));
            return "add set";
        case 16:
            if (const SetId s = set(); s != SetId::None)
                m_d.renameSet(s, "n" + QString::number(pick(1000)));
            return "rename";
        case 17:
            if (const SetId s = set(); s != SetId::None)
                m_d.recolourSet(s, QColor(pick(256), pick(256), pick(256)));
            return "recolour";
        case 18:
            if (const SetId s = set(); s != SetId::None)
                m_d.setSetVisible(s, m_rng() % 2);
            return "visibility";
        case 19:
            if (const SetId s = set(); s != SetId::None)
                m_d.deleteSet(s);
            return "delete set";
        case 20:
            if (pick(4) == 0)
                m_d.clearSets();
            return "clear";
        case 21: {
            TravelSettings t = m_d.travelSettings();
            t.plannerId = m_rng() % 2 ? "tsp" : "boustrophedon";
            t.parameters.insert("speed", uniform(10, 500));
            m_d.setTravelSettings(t);
            return "travel";
        }
        case 22: {
            ExportSettings e = m_d.exportSettings();
            e.parameters.insert("k" + QString::number(pick(4)), pick(100));
            m_d.setExportSettings(e);
            return "export";
        }
        default: {
            m_d.undoStack()->beginMacro("several");
            for (int k = 0; k < 3; ++k)
                if (const SessionId s = session(); s != SessionId::None)
                    m_d.rotateStart(s, uniform(-5, 5));
            m_d.undoStack()->endMacro();
            return "macro";
        }
        }
    }

private:
    int pick(int n) { return static_cast<int>(m_rng() % static_cast<unsigned>(n)); }
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(m_rng);
    }
    SessionId session() {
        const auto& all = m_d.sessions();
        return all.empty() ? SessionId::None
                           : all[static_cast<std::size_t>(pick(int(all.size())))].id;
    }
    SetId set() {
        const auto& all = m_d.sets();
        return all.empty() ? SetId::None : all[static_cast<std::size_t>(pick(int(all.size())))].id;
    }
    geometry::SurfacePoint randomPoint() {
        const auto& mesh = *m_d.panelMesh();
        const auto face = static_cast<std::int32_t>(pick(int(mesh.faceCount())));
        const double u = uniform(0, 1), v = uniform(0, 1 - u);
        return geometry::classifySurfacePoint(mesh, face, u, v);
    }

    Document& m_d;
    std::mt19937 m_rng;
};

} // namespace

class TestDocumentProperty : public QObject {
    Q_OBJECT

private slots:
    void randomSequencesUndoAndRedoExactly();

private:
    test::TestCriteria m_criteria;
};

void TestDocumentProperty::randomSequencesUndoAndRedoExactly() {
    int saved = 0;
    for (int sequence = 0; sequence < kSequences; ++sequence) {
        const auto seed = static_cast<std::uint32_t>(1000 + sequence);
        Document d(&m_criteria);
        d.importPanel(test::samplePanel("flat-plate", 0.1), "/p/base.stl", "mm", {});
        d.addSession(geometry::locateOnSurface(*d.panelMesh(), geometry::Vec3(0, 0, 0)));
        d.undoStack()->clear();
        const QByteArray initial = test::canonical(d);

        RandomEditor editor(d, seed);
        std::mt19937 lengths(seed);
        const int length = 1 + static_cast<int>(lengths() % kMaxLength);
        QStringList trail;
        for (int k = 0; k < length; ++k)
            trail << editor.step();
        while (d.undoStack()->canRedo()) // the end of the history, if the sequence undid last
            d.undoStack()->redo();
        const QByteArray final = test::canonical(d);
        const QString context = QString("seed %1: %2").arg(seed).arg(trail.join(", "));

        while (d.undoStack()->canUndo())
            d.undoStack()->undo();
        QVERIFY2(test::canonical(d) == initial, qPrintable("undo to start, " + context));
        while (d.undoStack()->canRedo())
            d.undoStack()->redo();
        QVERIFY2(test::canonical(d) == final, qPrintable("redo to end, " + context));

        if (sequence % 50 == 0) { // save → load → save is byte-identical
            const QByteArray bytes = projectToBytes(d.data());
            const ProjectData loaded = projectFromBytes(bytes, "memory", &m_criteria);
            QVERIFY2(projectToBytes(loaded) == bytes, qPrintable("round trip, " + context));
            ++saved;
        }
    }
    QVERIFY(saved > 10);
}

QTEST_GUILESS_MAIN(TestDocumentProperty)
#include "test_document_property.moc"
