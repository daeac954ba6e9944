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
#include <QThread>

namespace geocover::gui {
namespace {

/// Builds the ray index now, on the loader's worker, so the first click on the panel does not
/// stall on a big mesh (a panel made WithPanel has it already; a project's is built here). The
/// walk layout follows after delivery (prepareWalkLayoutLater).
void prepareForPlanning(const geometry::PanelMesh& panel) {
    panel.rayCaster();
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
    , m_criteria(criteria)
    , m_layoutDropped(std::make_shared<std::atomic<bool>>(false)) {
    m_layoutPool.setMaxThreadCount(1);
}

PanelLoader::~PanelLoader() {
    // A load still running (or cancelled but not yet ended) may use the plugin manager, which
    // the window destroys after this: wait for it.
    m_pool.waitForDone();
    dropWalkLayoutJob();
    m_layoutPool.waitForDone(); // a build that has begun cannot stop: it ends first
}

void PanelLoader::dropWalkLayoutJob() {
    m_layoutDropped->store(true);
    m_layoutPool.clear();
}

void PanelLoader::prepareWalkLayoutLater(const std::shared_ptr<const geometry::PanelMesh>& panel) {
    dropWalkLayoutJob();
    if (!panel)
        return;
    auto dropped = std::make_shared<std::atomic<bool>>(false);
    m_layoutDropped = dropped;
    // Weak: a panel the user has replaced meanwhile is not kept alive to be laid out (nor is
    // its end told: walkLayoutReady() is for a panel somebody holds).
    std::weak_ptr<const geometry::PanelMesh> weak = panel;
    m_layoutPool.start([this, weak, dropped] {
        const std::shared_ptr<const geometry::PanelMesh> mesh = weak.lock();
        if (!mesh || dropped->load())
            return;
        QThread::currentThread()->setPriority(QThread::LowestPriority);
        mesh->prepareWalkLayout();
        QThread::currentThread()->setPriority(QThread::NormalPriority);
        document::postToThreadOf(this, [this, dropped] {
            if (!dropped->load())
                emit walkLayoutReady();
        });
    });
}

bool PanelLoader::waitForWalkLayout(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (!m_layoutPool.waitForDone(0)) {
        if (timeoutMs >= 0 && timer.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    QCoreApplication::processEvents(); // the walkLayoutReady posted at the job's end
    return true;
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
    dropWalkLayoutJob(); // the last panel's layout is not wanted once another is on its way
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
    if (outcome.succeeded()) {
        // Queued first: a receiver of finished() may start the next load, which drops it.
        const LoadOutcome& result = *outcome.result;
        if (result.mesh)
            prepareWalkLayoutLater(result.mesh);
        else if (result.project && result.project->panel.mesh)
            prepareWalkLayoutLater(result.project->panel.mesh);
        emit finished(result);
    } else if (outcome.cancelled)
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
