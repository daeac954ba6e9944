// The walk's reordered mesh copy (geometry::WalkOrder, issue #18) is invisible to a project: a
// real STL loaded, planned (three sessions' previews, each saved as a set), saved and reloaded
// gives the same nodes, node for node and bit for bit, with the reordering on and off, and the
// reloaded project plans the same previews again. The wing is small, under walkLayoutMinFaces(),
// so "on" lowers the threshold to give it the reordered layout and "off" walks its own arrays.
#include "document_test_support.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "io/mesh_reader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <limits>

using namespace geocover;
using namespace geocover::document;
using geometry::WalkOrder;
using test::canonical;
using test::TestCriteria;

namespace {

const QString kWing = QStringLiteral(GEOCOVER_SHARED_DATA_DIR "/real/straight_wing.stl");

struct Outcome {
    QByteArray canonical;                  // the planned document, without the mesh
    std::vector<planning::Node> saved;     // every saved node, set after set
    std::vector<planning::Node> reloaded;  // the same after save and load
    std::vector<planning::Node> previews;  // both sessions' previews as planned
    std::vector<planning::Node> replanned; // both previews planned again after the reload
    bool hadLayout = false;                // the imported and the reloaded panel had the layout
};

std::vector<planning::Node> savedNodes(const Document& d) {
    std::vector<planning::Node> out;
    for (const SavedSet& set : d.sets())
        out.insert(out.end(), set.nodes->nodes.begin(), set.nodes->nodes.end());
    return out;
}

// Each session's preview in turn (a document runs one preview at a time), saved as a set when
// asked.
std::vector<planning::Node> previewNodes(Document& d, bool save) {
    std::vector<planning::Node> out;
    for (const StartSession& session : d.sessions()) {
        d.requestPreview(session.id);
        if (!d.waitForPreview() || d.preview(session.id).state != PreviewState::Ready)
            return {};
        const auto& nodes = d.preview(session.id).result->nodes;
        out.insert(out.end(), nodes.begin(), nodes.end());
        if (save)
            d.savePreview(session.id);
    }
    return out;
}

// The project text less the planning times (the one thing two equal plans may differ in).
QByteArray withoutTimes(const QByteArray& json) {
    QJsonObject project = QJsonDocument::fromJson(json).object();
    QJsonArray sets = project.value(QStringLiteral("sets")).toArray();
    for (QJsonValueRef set : sets) {
        QJsonObject s = set.toObject();
        QJsonObject stats = s.value(QStringLiteral("stats")).toObject();
        stats.remove(QStringLiteral("elapsed_ms"));
        s.insert(QStringLiteral("stats"), stats);
        set = s;
    }
    project.insert(QStringLiteral("sets"), sets);
    return QJsonDocument(project).toJson(QJsonDocument::Compact);
}

std::shared_ptr<const geometry::PanelMesh> loadWing() {
    io::ReadOptions options;
    options.units = io::LengthUnit::Metre;
    geometry::TriangleMesh mesh = io::readMeshFile(kWing.toStdString(), options).mesh;
    geometry::cleanupMesh(mesh);
    return std::make_shared<const geometry::PanelMesh>(std::move(mesh));
}

// Every panel made while it runs (the import, the reload) is reordered or not.
Outcome planSaveReload(bool reordered, TestCriteria& criteria, const QString& file) {
    geometry::setDefaultWalkOrder(reordered ? WalkOrder::Locality : WalkOrder::Input);
    geometry::setWalkLayoutMinFaces(reordered ? 0 : std::numeric_limits<std::size_t>::max());
    Outcome out;
    Document d(&criteria);
    const auto mesh = loadWing();
    out.hadLayout = mesh->walkLayout() != nullptr;
    d.importPanel(mesh, kWing, QStringLiteral("m"), {});
    const geometry::Aabb box = mesh->bounds();
    d.addSession(geometry::locateOnSurface(*mesh, box.center()));
    const SessionId second =
        d.addSession(geometry::locateOnSurface(*mesh, box.min + 0.3 * (box.max - box.min)));
    d.setCriterion(second, QStringLiteral("indirect"), {});
    d.rotateStart(second, 30.0);
    const SessionId third =
        d.addSession(geometry::locateOnSurface(*mesh, box.min + 0.7 * (box.max - box.min)));
    d.rotateStart(third, -75.0);
    out.previews = previewNodes(d, true);
    out.canonical = withoutTimes(canonical(d));
    out.saved = savedNodes(d);
    d.save(file);

    Document e(&criteria);
    e.load(file);
    out.reloaded = savedNodes(e);
    // Previews keep away from saved viewpoints: start over and plan as on the first day.
    e.clearSets();
    out.replanned = previewNodes(e, true);
    out.hadLayout = out.hadLayout && e.panelMesh()->walkLayout() != nullptr;
    geometry::setDefaultWalkOrder(WalkOrder::Locality);
    geometry::setWalkLayoutMinFaces(geometry::kWalkLayoutMinFaces);
    return out;
}

bool same(const geometry::Vec3& a, const geometry::Vec3& b) {
    return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

// Exact equality, the surface point too when both have one (saved nodes keep none).
QString compareNodes(const std::vector<planning::Node>& a, const std::vector<planning::Node>& b) {
    if (a.size() != b.size())
        return QStringLiteral("%1 nodes against %2").arg(a.size()).arg(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const planning::Node &x = a[i], &y = b[i];
        const geometry::SurfacePoint &p = x.surfacePoint, &q = y.surfacePoint;
        const bool frames = same(x.position, y.position) && same(x.normal, y.normal) &&
                            same(x.tangent, y.tangent) && same(x.binormal, y.binormal) &&
                            same(x.viewpoint.position, y.viewpoint.position) &&
                            same(x.viewpoint.axis, y.viewpoint.axis);
        const bool surface = p.face == q.face && p.u == q.u && p.v == q.v;
        if (!frames || !surface || x.index.i != y.index.i || x.index.j != y.index.j ||
            x.parent != y.parent || x.leaf != y.leaf)
            return QStringLiteral("node %1 differs").arg(i);
    }
    return {};
}

} // namespace

class TestDocumentWalkOrder : public QObject {
    Q_OBJECT

private slots:
    void projectIsTheSameWithAndWithoutReordering();

private:
    test::TestCriteria m_criteria;
};

void TestDocumentWalkOrder::projectIsTheSameWithAndWithoutReordering() {
    QVERIFY2(QFile::exists(kWing), qPrintable(kWing));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Outcome on = planSaveReload(true, m_criteria, dir.filePath(QStringLiteral("on.cppproj")));
    const Outcome off =
        planSaveReload(false, m_criteria, dir.filePath(QStringLiteral("off.cppproj")));
    QVERIFY(on.hadLayout);
    QVERIFY(!off.hadLayout);
    QVERIFY(on.previews.size() > 20);
    QCOMPARE(on.saved.size(), on.previews.size());
    QCOMPARE(on.canonical, off.canonical);
    for (const auto& [what, a, b] :
         {std::tuple{"previews", &on.previews, &off.previews},
          std::tuple{"saved", &on.saved, &off.saved},
          std::tuple{"reloaded", &on.reloaded, &off.reloaded},
          std::tuple{"replanned", &on.replanned, &off.replanned},
          std::tuple{"saved against reloaded", &on.saved, &on.reloaded},
          std::tuple{"previews against replanned", &on.previews, &on.replanned}}) {
        const QString diff = compareNodes(*a, *b);
        QVERIFY2(diff.isEmpty(), qPrintable(QStringLiteral("%1: %2").arg(what, diff)));
    }
}

QTEST_GUILESS_MAIN(TestDocumentWalkOrder)
#include "test_document_walk_order.moc"
