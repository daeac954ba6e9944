#pragma once

#include "gui/gui_options.h"
#include "gui/user_prompts.h"
#include "gui/window_actions.h"
#include "geometry/surface_point.h"
#include "document/planning_jobs.h"
#include "document/project_data.h"
#include "planning/coverage.h"

#include <QMainWindow>
#include <QSettings>
#include <functional>
#include <memory>
#include <optional>

class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QUndoView;

namespace geocover::document {
class Document;
}
namespace geocover::host {
class PluginCoveragePlannerProvider;
class PluginCriterionProvider;
class PluginManager;
}
namespace geocover::viewport {
class Viewport;
}

namespace geocover::gui {

class DocumentBinder;
class CoverageRegionsView;
class HeatmapLegend;
class MessageLog;
class PanelLoader;
class ParametersPanel;
class ProjectTree;
class RecentFiles;
class RobotCellUi;
class PlaybackView;
class TravelDock;
class TaskProgress;
class ViewpointsView;
class ZoneEditor;
class ZoneTools;
struct LoadOutcome;
struct ViewpointKey;

/// The workstation window: the Qt 3D viewport in the middle, the Project, Parameters,
/// Viewpoints, History and Messages docks around it, menus and toolbars over one Document.
/// Every user action goes through the Document's undoable API; views follow its signals.
///
/// The public members beyond Qt's are for the program's start-up (command-line options) and
/// for tests, which drive the window through its own actions with the prompts replaced.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    document::Document& document() const { return *m_document; }
    viewport::Viewport& viewport() const { return *m_viewport; }
    const WindowActions& actions() const { return m_actions; }
    const host::PluginManager& plugins() const { return *m_plugins; }
    DocumentBinder& binder() const { return *m_binder; }
    ParametersPanel& parametersPanel() const { return *m_parameters; }
    ViewpointsView& viewpointsView() const { return *m_viewpoints; }
    ProjectTree& projectTree() const { return *m_projectTree; }
    MessageLog& messages() const { return *m_messages; }
    TaskProgress& taskProgress() const { return *m_progress; }
    ZoneTools& zoneTools() const { return *m_zoneTools; }
    /// The robot cell: provider, Robot dock and the cell in the viewport (robot_cell_ui.h).
    RobotCellUi& robotCell() const { return *m_robotCell; }
    /// The Travel dock: Simulate, the cycle time and the moves, the playback timeline.
    TravelDock& travelDock() const { return *m_travel; }
    PlaybackView& playbackView() const { return *m_playback; }
    /// The document's coverage evaluation (heat map, status bar); empty when there is none.
    const std::optional<planning::CoverageResult>& coverage() const;

    /// Replaces the dialogs that ask for files and confirmations.
    void setPrompts(UserPrompts prompts) { m_prompts = std::move(prompts); }

    /// Opens a project (.cppproj) or imports a panel file in the background (after the
    /// modified-document prompt for a project). False when nothing was started.
    bool openPath(const QString& path);
    /// Imports a built-in reference panel in the background.
    void openSample(const QString& name);
    /// Applies --start, --angle and --preview once the file or sample is loaded.
    void applyStartOptions(const GuiOptions& options);
    /// Waits until no load, preview, coverage or automatic coverage runs (tests, screenshots).
    bool waitForIdle(int timeoutMs = 60000);
    /// The status bar's text fields, joined (tests).
    QString statusSummary() const;
    /// Offers the newest autosave of an untitled document left by a crash (at start-up).
    void offerRecovery();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    // construction
    void createDocks();
    QDockWidget* addDock(QWidget* content, const QString& title, const char* name,
                         Qt::DockWidgetArea area);
    void createStatusBar();
    /// The Travel dock beside `beside`, its Simulate action and the playback in the viewport.
    void createTravelDock(QDockWidget* beside);
    void fillPluginMenus();
    void connectFileActions();
    void connectViewActions();
    void connectPlanActions();
    void connectTravelAndHelpActions();
    void connectDocument();
    void connectSelection();
    void restoreWindowState();
    // file (main_window_file.cpp)
    void newProject();
    void openDialog();
    void importDialog(const QString& filter);
    bool save();
    bool saveAs();
    bool maybeKeepChanges(); ///< the modified-document prompt; false: the user cancelled
    void startLoad(const std::function<void()>& begin, const QString& title);
    void loadFinished(const LoadOutcome& outcome);
    /// Imports a loaded panel, asking first what becomes of saved sets; false: cancelled.
    bool importLoadedPanel(const LoadOutcome& outcome);
    void updateTitle();
    void exportProgramDialog();
    void connectReportExport(); ///< File → Export Report (report_exporter.h)
    void showPreferences();
    // plan and travel (main_window_plan.cpp)
    document::SessionId ensureSession();
    void pickStart(const geometry::SurfacePoint& point);
    void rotateStart(double deltaDeg);
    void generatePreview();
    void saveSet();
    void stepPf(int steps);
    void chooseCriterion(const QString& id);
    void addFurtherCoveragePlanners();
    /// Runs the coverage planner plugin `plannerId` with `parameters` (defaults for the rest).
    void startAutoCoverage(const QString& plannerId, const QVariantMap& parameters,
                           const QString& title);
    void addTargetCoverageBox();
    void startCoverageEvaluation();
    /// The heat map in the viewport and its legend (nullptr hides both).
    void showHeatmap(const planning::CoverageResult* coverage);
    /// Points the view at a coverage region (from the Coverage Regions dock).
    void flyToRegion(const geometry::Vec3& centroid, int seedFace);
    /// The Inspection Zone dock and its editor (Plan → Edit Inspection Zone).
    void createZoneEditor(QDockWidget* history);
    void coverageFinished(bool finished, const QString& message);
    void planPath();
    void syncPlanMenus();
    void updateStatus();
    void showViewpoint(const std::optional<ViewpointKey>& address);
    // messages
    void report(const QString& message);
    void fail(const QString& title, const QString& message);
    void applyPreferences();

    QSettings m_settings;
    UserPrompts m_prompts = UserPrompts::dialogs();
    std::unique_ptr<host::PluginManager> m_plugins;
    std::unique_ptr<host::PluginCriterionProvider> m_criteria;
    std::unique_ptr<host::PluginCoveragePlannerProvider> m_coveragePlanners;
    std::unique_ptr<document::Document> m_document;
    viewport::Viewport* m_viewport = nullptr;
    DocumentBinder* m_binder = nullptr;
    HeatmapLegend* m_legend = nullptr;
    CoverageRegionsView* m_regions = nullptr;
    ZoneTools* m_zoneTools = nullptr;
    ZoneEditor* m_zoneEditor = nullptr;
    RobotCellUi* m_robotCell = nullptr;
    TravelDock* m_travel = nullptr;
    PlaybackView* m_playback = nullptr;
    PanelLoader* m_loader = nullptr;
    WindowActions m_actions;
    ParametersPanel* m_parameters = nullptr;
    ViewpointsView* m_viewpoints = nullptr;
    ProjectTree* m_projectTree = nullptr;
    MessageLog* m_messages = nullptr;
    QUndoView* m_history = nullptr;
    RecentFiles* m_recent = nullptr;
    TaskProgress* m_progress = nullptr;
    QLabel* m_cursorLabel = nullptr;
    QLabel* m_nodesLabel = nullptr;
    QLabel* m_coverageLabel = nullptr;
    QLabel* m_unitsLabel = nullptr;
    QDoubleSpinBox* m_targetCoverage = nullptr; ///< Plan toolbar, beside Automatic Coverage
    std::optional<GuiOptions> m_pendingStart; ///< applied when the running load has finished
};

} // namespace geocover::gui
