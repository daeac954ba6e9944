#pragma once

#include "document/background_task.h"
#include "document/project_data.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <QThreadPool>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

namespace geocover::document {
class CriterionProvider;
}
namespace geocover::host {
class PluginManager;
}

namespace geocover::gui {

/// What a background load produced: a panel ready for Document::importPanel, or a whole
/// project for Document::adopt, or the one-line reason it failed.
struct LoadOutcome {
    enum class Kind { Panel, Project, Failed, Cancelled };
    Kind kind = Kind::Failed;
    QString path; ///< the file (or "sample:NAME")
    std::shared_ptr<const geometry::PanelMesh> mesh;
    QString units, sha256;
    QStringList warnings; ///< import warnings for the Messages dock
    std::optional<document::ProjectData> project;
    QString error;
    std::size_t triangles = 0;
};

/// Loads panels and projects off the GUI thread (file reading, STEP tessellation, clean-up,
/// topology and the Embree scene), so the window stays responsive on a 5-million-triangle
/// file. One load at a time; a new one cancels the old. Cancel frees the GUI at once; the load
/// itself stops at the importer's next check (the STEP/IGES importer polls it while it reads and
/// meshes, reporting its progress in stageChanged) or, for readers that cannot be interrupted
/// (assimp), finishes in the background and its result is dropped.
///
/// A large panel's geodesic walk layout is built after the panel is delivered, as a background
/// job of low priority (one at a time, on a thread of its own): the panel is shown that much
/// sooner, and a trace that comes first builds the layout itself (once: PanelMesh waits for one
/// build). The next load or the loader's end drop a job that has not yet begun (cancelling a
/// load leaves the panel on show, and so its job, alone).
class PanelLoader : public QObject {
    Q_OBJECT
public:
    PanelLoader(const host::PluginManager& plugins,
                const document::CriterionProvider* criteria, QObject* parent = nullptr);
    ~PanelLoader() override;

    /// A mesh file in `units` (formats without units), through the importer plugins.
    void loadMesh(const QString& path, const QString& units);
    /// A built-in reference panel.
    void loadSample(const QString& name);
    /// A .cppproj.
    void loadProject(const QString& path);
    void cancel();
    bool isRunning() const { return m_running; }
    /// Waits for the running load and delivers it (tests, screenshot mode). False on timeout.
    bool waitForFinished(int timeoutMs = -1);
    /// Waits for the walk layout job of the last panel, if any (tests). False on timeout.
    bool waitForWalkLayout(int timeoutMs = -1);

signals:
    void stageChanged(const QString& stage);
    void finished(const geocover::gui::LoadOutcome& outcome);
    /// The walk layout of the panel last delivered is built (also sent for a panel too small
    /// to have one, so that the job's end is always told).
    void walkLayoutReady();

private:
    using LoadTask = document::BackgroundTask<LoadOutcome>;
    /// Runs `work` as the one load (document/background_task.h); `what` names it in messages.
    void start(const QString& path, const QString& what,
               std::function<LoadOutcome(const document::CancelToken&)> work);
    void deliver(const std::shared_ptr<LoadTask>& task, const QString& path);
    /// Queues the walk layout of `panel` on m_layoutPool, dropping a job not yet begun.
    void prepareWalkLayoutLater(const std::shared_ptr<const geometry::PanelMesh>& panel);
    void dropWalkLayoutJob();

    const host::PluginManager& m_plugins;
    const document::CriterionProvider* m_criteria;
    std::shared_ptr<LoadTask> m_task; ///< the running load; null when none
    bool m_running = false;
    QThreadPool m_pool; ///< its own, so the destructor can wait for a dropped load too
    QThreadPool m_layoutPool; ///< one thread: walk layouts one at a time
    /// Set to drop the queued walk layout job (it checks before it begins).
    std::shared_ptr<std::atomic<bool>> m_layoutDropped;
};

} // namespace geocover::gui
