#include "gui/panel_loader.h"

#include "document/file_hash.h"
#include "document/project_json.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "host/panel_import.h"
#include "io/units.h"
#include "samples/samples.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>

namespace geocover::gui {
namespace {

/// Builds everything the planning needs from the panel now, on the loader's worker (ray caster,
/// and on a large panel the geodesic walk's layout), so neither the first click on the panel
/// nor the first preview stalls on a big mesh: each is built once, here.
void prepareForPlanning(const geometry::PanelMesh& panel) {
    panel.rayCaster();
    panel.prepareWalkLayout();
}

std::shared_ptr<const geometry::PanelMesh> finishPanel(geometry::TriangleMesh mesh) {
    // The ray index beside the topology: faster to open, and a lower peak on a large panel.
    auto panel = std::make_shared<const geometry::PanelMesh>(std::move(mesh),
                                                             geometry::RayIndexBuild::WithPanel);
    prepareForPlanning(*panel);
    return panel;
}

LoadOutcome outcomeOf(LoadOutcome::Kind kind, const QString& path, const QString& error = {}) {
    LoadOutcome outcome;
    outcome.kind = kind;
    outcome.path = path;
    outcome.error = error;
    return outcome;
}

} // namespace

PanelLoader::PanelLoader(const host::PluginManager& plugins,
                         const document::CriterionProvider* criteria, QObject* parent)
    : QObject(parent)
    , m_plugins(plugins)
    , m_criteria(criteria) {}

PanelLoader::~PanelLoader() {
    // A load still running (or cancelled but not yet ended) may use the plugin manager, which
    // the window destroys after this: wait for it.
    m_pool.waitForDone();
}

void PanelLoader::loadMesh(const QString& path, const QString& units) {
    const host::PluginManager& plugins = m_plugins;
    const QString fileName = QFileInfo(path).fileName();
    emit stageChanged(tr("Importing %1").arg(fileName));
    auto work = [this, &plugins, path, units, fileName](const document::CancelToken& token) {
        host::PanelImportOptions options;
        options.units = io::parseLengthUnit(units.toStdString());
        // Polled by the importer (OpenCASCADE's mesher from its own threads): Cancel now
        // stops a STEP import within its current step instead of letting it run to the end.
        options.monitor.cancelled = [token] { return token.isCancelled(); };
        options.monitor.progress = [this, token, fileName,
                                    percent = std::make_shared<int>(-1)](double fraction) {
            const int now = static_cast<int>(100.0 * fraction);
            if (now == *percent)
                return;
            *percent = now;
            // To the GUI thread; a load cancelled or replaced meanwhile shows nothing more.
            document::postToThreadOf(
                this, [this, token, text = tr("Importing %1: %2 %").arg(fileName).arg(now)] {
                    if (m_running && !token.isCancelled())
                        emit stageChanged(text);
                });
        };
        host::PanelImportResult imported = host::importPanel(path, plugins, options);
        if (token.isCancelled())
            return outcomeOf(LoadOutcome::Kind::Cancelled, path);
        LoadOutcome outcome;
        outcome.kind = LoadOutcome::Kind::Panel;
        outcome.path = path;
        outcome.units = imported.unitsFromFile ? QStringLiteral("mm") : units;
        outcome.sha256 = document::sha256OfFile(path);
        outcome.warnings = imported.warnings;
        outcome.triangles = imported.mesh.triangles.size();
        outcome.mesh = finishPanel(std::move(imported.mesh));
        return outcome;
    };
    start(path, tr("loading %1").arg(fileName), std::move(work));
}

void PanelLoader::loadSample(const QString& name) {
    emit stageChanged(tr("Building the %1 panel").arg(name));
    auto work = [name](const document::CancelToken&) {
        geometry::TriangleMesh mesh = samples::makeSample(name.toStdString());
        geometry::cleanupMesh(mesh);
        LoadOutcome outcome;
        outcome.kind = LoadOutcome::Kind::Panel;
        outcome.path = QStringLiteral("sample:") + name;
        outcome.units = QStringLiteral("mm");
        outcome.triangles = mesh.triangles.size();
        outcome.mesh = finishPanel(std::move(mesh));
        return outcome;
    };
    start(QStringLiteral("sample:") + name, tr("building the %1 panel").arg(name), std::move(work));
}

void PanelLoader::loadProject(const QString& path) {
    const document::CriterionProvider* criteria = m_criteria;
    const QString fileName = QFileInfo(path).fileName();
    emit stageChanged(tr("Opening %1").arg(fileName));
    start(path, tr("opening %1").arg(fileName), [criteria, path](const document::CancelToken&) {
        LoadOutcome outcome;
        outcome.kind = LoadOutcome::Kind::Project;
        outcome.path = path;
        outcome.project = document::readProjectFile(path, criteria);
        if (outcome.project->panel.mesh) {
            prepareForPlanning(*outcome.project->panel.mesh);
            outcome.triangles = outcome.project->panel.mesh->faceCount();
        }
        return outcome;
    });
}

void PanelLoader::start(const QString& path, const QString& what,
                        std::function<LoadOutcome(const document::CancelToken&)> work) {
    cancel();
    auto task = std::make_shared<LoadTask>(what);
    m_task = task;
    m_running = true;
    document::runInBackground(
        m_pool, this, task, [work = std::move(work)](LoadTask& t) { return work(t.token()); },
        [this, path](const std::shared_ptr<LoadTask>& t) { deliver(t, path); });
}

void PanelLoader::deliver(const std::shared_ptr<LoadTask>& task, const QString& path) {
    if (task != m_task)
        return; // a cancelled load that finished after all: dropped
    m_task.reset();
    m_running = false;
    document::TaskOutcome<LoadOutcome>& outcome = task->outcome();
    if (outcome.succeeded())
        emit finished(*outcome.result);
    else if (outcome.cancelled)
        emit finished(outcomeOf(LoadOutcome::Kind::Cancelled, path));
    else
        emit finished(outcomeOf(LoadOutcome::Kind::Failed, path, outcome.error));
}

void PanelLoader::cancel() {
    if (!m_running)
        return;
    m_task->cancel();
    m_running = false;
    // Detach: its result is dropped in deliver().
    m_task.reset();
    emit finished(outcomeOf(LoadOutcome::Kind::Cancelled, {}));
}

bool PanelLoader::waitForFinished(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (m_running) {
        if (timeoutMs >= 0 && timer.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return true;
}

} // namespace geocover::gui
