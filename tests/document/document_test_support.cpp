#include "document_test_support.h"

#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "planning/viewpoint.h"
#include "pluginapi/criterion_plugin.h"
#include "pluginapi/parameter_schema.h"
#include "samples/samples.h"

#include <QJsonDocument>
#include <QUndoStack>
#include <chrono>
#include <map>

namespace geocover::document::test {
namespace {

class GateCriterion final : public planning::StoppageCriterion {
public:
    planning::Verdict evaluate(const planning::Node&,
                               const planning::CriterionContext&) const override {
        Gate& gate = TestCriteria::gate();
        if (gate.calls.fetch_add(1) == 0) {
            std::unique_lock lock(gate.mutex);
            gate.entered = true;
            gate.cv.notify_all();
            gate.cv.wait(lock, [&] { return gate.released; });
        }
        return planning::Verdict::Continue;
    }
};

} // namespace

void Gate::reset() {
    std::lock_guard lock(mutex);
    entered = false;
    released = false;
    calls = 0;
}

void Gate::release() {
    std::lock_guard lock(mutex);
    released = true;
    cv.notify_all();
}

bool Gate::waitEntered(int timeoutMs) {
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return entered; });
}

TestCriteria::TestCriteria()
    : m_plugins(QStringList{QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins")}) {
    m_plugins.discover();
}

TestPlanners::TestPlanners()
    : m_plugins(QStringList{QStringLiteral(GEOCOVER_BIN_DIR "/../lib/geocover/plugins")}) {
    m_plugins.discover();
}

Gate& TestCriteria::gate() {
    static Gate g;
    return g;
}

const pluginapi::CriterionPlugin& TestCriteria::plugin(const QString& id) const {
    for (const auto& [record, plugin] : m_plugins.instancesOf<pluginapi::CriterionPlugin>())
        if (record->meta.id == id)
            return *plugin;
    throw InputError(("unknown criterion '" + id + "'").toStdString());
}

QStringList TestCriteria::ids() const {
    QStringList ids{QStringLiteral("gate")};
    for (const auto& [record, plugin] : m_plugins.instancesOf<pluginapi::CriterionPlugin>())
        ids << record->meta.id;
    ids.sort();
    return ids;
}

QVariantMap TestCriteria::validate(const QString& id, const QVariantMap& values) const {
    if (id == QLatin1String("gate"))
        return pluginapi::validateParameters({}, values, id);
    return pluginapi::validateParameters(plugin(id).parameters(), values, id);
}

std::unique_ptr<planning::StoppageCriterion> TestCriteria::create(const QString& id,
                                                                  const QVariantMap& values) const {
    if (id == QLatin1String("gate"))
        return std::make_unique<GateCriterion>();
    return plugin(id).create(values);
}

std::shared_ptr<const geometry::PanelMesh> samplePanel(const char* name, double density) {
    static std::map<std::pair<std::string, double>, std::shared_ptr<const geometry::PanelMesh>>
        cache;
    auto& slot = cache[{name, density}];
    if (!slot) {
        samples::SampleOptions options;
        options.density = density;
        geometry::TriangleMesh mesh = samples::makeSample(name, options);
        geometry::cleanupMesh(mesh);
        slot = std::make_shared<const geometry::PanelMesh>(std::move(mesh));
    }
    return slot;
}

QByteArray canonical(const Document& document) {
    ProjectJsonOptions options;
    options.embedMesh = false;
    return QJsonDocument(document.toJson(options)).toJson(QJsonDocument::Compact);
}

SavedSet syntheticSet(int count, double offsetMm, const QString& name) {
    auto nodes = std::make_shared<SetNodes>();
    const int columns = 7;
    for (int k = 0; k < count; ++k) {
        planning::Node n;
        n.index = {k % columns, k / columns};
        n.position = geometry::Vec3(offsetMm + 100.0 * n.index.i, 60.0 * n.index.j, 0.0);
        n.normal = geometry::Vec3::UnitZ();
        n.tangent = geometry::Vec3::UnitX();
        n.binormal = geometry::Vec3::UnitY();
        n.active = false;
        n.leaf = k % 5 == 4;
        n.viewpoint = planning::viewpointAt(n.position, n.normal, n.tangent, n.binormal, 300.0);
        nodes->nodes.push_back(n);
    }
    SavedSet set;
    set.name = name;
    set.origin.startPosition =
        nodes->nodes.empty() ? geometry::Vec3::Zero() : nodes->nodes.front().position;
    set.origin.criterionId = QStringLiteral("direct");
    set.origin.criterionParameters = {{"rmin", 0.8}, {"rmax", 1.2}};
    set.nodes = std::move(nodes);
    set.stats.nodes = static_cast<std::size_t>(count);
    return set;
}

void makeRichDocument(Document& d) {
    const auto mesh = samplePanel("flat-plate", 0.25);
    d.importPanel(mesh, QStringLiteral("/data/panels/flat-plate.stl"), QStringLiteral("mm"),
                  QString(64, QLatin1Char('a')));
    const SessionId first =
        d.addSession(geometry::locateOnSurface(*mesh, geometry::Vec3(-200.0, -100.0, 0.0)));
    const SessionId second =
        d.addSession(geometry::locateOnSurface(*mesh, geometry::Vec3(250.0, 150.0, 0.0)));
    d.setCriterion(second, QStringLiteral("indirect"), {});
    d.rotateStart(second, 30.0);
    d.requestPreview(first);
    d.waitForPreview();
    d.savePreview(first, QStringLiteral("first"));
    d.addSet(syntheticSet(9, 2000.0, QStringLiteral("far away")));
    d.requestPreview(first);
    d.waitForPreview();
    TravelSettings travel;
    travel.plannerId = QStringLiteral("tsp");
    travel.parameters = QJsonObject{{"speed_mm_s", 250.0}};
    travel.result = QJsonObject{{"length_mm", 1234.5}};
    d.setTravelSettings(travel);
    ExportSettings post;
    post.postId = QStringLiteral("gcode");
    post.parameters = QJsonObject{{"feed", 1200}};
    d.setExportSettings(post);
    d.undoStack()->clear();
}

} // namespace geocover::document::test
