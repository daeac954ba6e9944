#include "gui/panel_loader.h"

#include "document/file_hash.h"
#include "document/project_json.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "host/panel_import.h"
#include "io/units.h"
#include "planning/cancel.h"
#include "samples/samples.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>

namespace geocover::gui {
namespace {

/// Builds everything the planning needs from the mesh now (topology, ray caster), so the first
/// click on the panel does not stall the GUI thread on a big mesh.
std::shared_ptr<const geometry::PanelMesh> finishPanel(geometry::TriangleMesh mesh) {
    auto panel = std::make_shared<const geometry::PanelMesh>(std::move(mesh));
    panel->rayCaster();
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
    : QObject(parent), m_plugins(plugins), m_criteria(criteria) {}

PanelLoader::~PanelLoader() {
    // A load still running (or cancelled but not yet ended) may use the plugin manager, which
    // the window destroys after this: wait for it.
    m_pool.waitForDone();
}

void PanelLoader::loadMesh(const QString& path, const QString& units) {
    const host::PluginManager& plugins = m_plugins;
    const QString fileName = QFileInfo(path).fileName();
    emit stageChanged(tr("Importing %1").arg(fileName));
    start([this, &plugins, path, units, fileName](const std::atomic_bool& cancelled) {
        host::PanelImportOptions options;
        options.units = io::parseLengthUnit(units.toStdString());
        // Polled by the importer (OpenCASCADE's mesher from its own threads): Cancel now stops
        // a STEP import within its current step instead of letting it run to the end.
        options.monitor.cancelled = [&cancelled] { return cancelled.load(); };
        options.monitor.progress = [this, &cancelled, fileName,
                                    percent = std::make_shared<int>(-1)](double fraction) {
            const int now = static_cast<int>(100.0 * fraction);
            if (now == *percent)
                return;
            *percent = now;
            const std::atomic_bool* load = &cancelled;
            // To the GUI thread; a load cancelled or replaced meanwhile shows nothing more.
            QMetaObject::invokeMethod(
                this,
                [this, load, text = tr("Importing %1: %2 %").arg(fileName).arg(now)] {
                    if (m_running && m_cancelled.get() == load && !*m_cancelled)
                        emit stageChanged(text);
                },
                Qt::QueuedConnection);
        };
        host::PanelImportResult imported = host::importPanel(path, plugins, options);
        if (cancelled)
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
    });
}

void PanelLoader::loadSample(const QString& name) {
    emit stageChanged(tr("Building the %1 panel").arg(name));
    start([name](const std::atomic_bool&) {
        geometry::TriangleMesh mesh = samples::makeSample(name.toStdString());
        geometry::cleanupMesh(mesh);
        LoadOutcome outcome;
        outcome.kind = LoadOutcome::Kind::Panel;
        outcome.path = QStringLiteral("sample:") + name;
        outcome.units = QStringLiteral("mm");
        outcome.triangles = mesh.triangles.size();
        outcome.mesh = finishPanel(std::move(mesh));
        return outcome;
    });
}

void PanelLoader::loadProject(const QString& path) {
    const document::CriterionProvider* criteria = m_criteria;
    emit stageChanged(tr("Opening %1").arg(QFileInfo(path).fileName()));
    start([criteria, path](const std::atomic_bool&) {
        LoadOutcome outcome;
        outcome.kind = LoadOutcome::Kind::Project;
        outcome.path = path;
        outcome.project = document::readProjectFile(path, criteria);
        if (outcome.project->panel.mesh) {
            outcome.project->panel.mesh->rayCaster();
            outcome.triangles = outcome.project->panel.mesh->faceCount();
        }
        return outcome;
    });
}

void PanelLoader::start(std::function<LoadOutcome(const std::atomic_bool&)> work) {
    cancel();
    m_cancelled = std::make_shared<std::atomic_bool>(false);
    auto* watcher = new QFutureWatcher<LoadOutcome>(this);
    m_watcher = watcher;
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] { deliver(watcher); });
    m_running = true;
    const std::shared_ptr<std::atomic_bool> flag = m_cancelled;
    m_watcher->setFuture(QtConcurrent::run(&m_pool, [work = std::move(work), flag]() -> LoadOutcome {
        try {
            return work(*flag);
        } catch (const planning::Cancelled&) {
            return outcomeOf(LoadOutcome::Kind::Cancelled, {});
        } catch (const InputError& e) {
            return outcomeOf(LoadOutcome::Kind::Failed, {}, QString::fromStdString(e.what()));
        } catch (const std::bad_alloc&) {
            return outcomeOf(LoadOutcome::Kind::Failed, {}, QCoreApplication::translate(
                                  "PanelLoader", "not enough memory to load this file"));
        } catch (const std::exception& e) {
            return outcomeOf(LoadOutcome::Kind::Failed, {}, QString::fromStdString(e.what()));
        }
    }));
}

void PanelLoader::deliver(QFutureWatcher<LoadOutcome>* watcher) {
    watcher->deleteLater();
    if (watcher != m_watcher)
        return; // a cancelled load that finished after all: dropped
    m_watcher = nullptr;
    m_running = false;
    LoadOutcome outcome = watcher->result();
    if (m_cancelled && *m_cancelled)
        outcome.kind = LoadOutcome::Kind::Cancelled;
    emit finished(outcome);
}

void PanelLoader::cancel() {
    if (!m_running)
        return;
    *m_cancelled = true;
    m_running = false;
    // Detach: its result is dropped in deliver(); the watcher deletes itself when it ends.
    m_watcher = nullptr;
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
