#include "gui/main_window.h"

#include "document/document.h"
#include "geometry/panel_mesh.h"
#include "gui/connect_all.h"
#include "gui/document_binder.h"
#include "gui/panel_loader.h"
#include "gui/parameters_dock.h"
#include "gui/recent_files.h"
#include "gui/playback_view.h"
#include "gui/robot_cell_ui.h"
#include "gui/task_progress.h"
#include "gui/viewport_shortcuts.h"
#include "gui/zone_editor.h"
#include "host/plugin_coverage_planner_provider.h"
#include "host/plugin_criterion_provider.h"
#include "host/plugin_manager.h"
#include "viewport/viewport.h"
#include "widgets/coverage_regions_view.h"
#include "widgets/heatmap_legend.h"
#include "widgets/message_log.h"
#include "widgets/project_tree.h"
#include "widgets/robot_dock.h"
#include "widgets/travel_dock.h"
#include "widgets/viewpoints_model.h"
#include "widgets/viewpoints_view.h"
#include "widgets/zone_tools.h"

#include <QCloseEvent>
#include <QCoreApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QMenu>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

namespace geocover::gui {

void MainWindow::showHeatmap(const planning::CoverageResult* coverage) {
    if (!m_zoneEditor || !m_zoneEditor->isActive()) // while editing, the panel shows the zone
        m_binder->showCoverage(coverage);
    m_legend->showCoverage(coverage);
    m_regions->setCoverage(coverage);
}

void MainWindow::createZoneEditor(QDockWidget* history) {
    m_zoneTools = new ZoneTools(this);
    QDockWidget* dock =
        addDock(m_zoneTools, tr("Inspection Zone"), "zoneDock", Qt::RightDockWidgetArea);
    // A tab beside History: the whole height of the side, so its text is never cut.
    tabifyDockWidget(history, dock);
    dock->hide();
    m_zoneEditor = new ZoneEditor(*m_document, *m_viewport, *m_zoneTools, this);
    // The Plan menu's toggle and the dock go together: editing is on while the dock is shown.
    connect(m_actions.editZone, &QAction::toggled, dock, [dock](bool on) {
        dock->setVisible(on);
        if (on)
            dock->raise();
    });
    connect(dock, &QDockWidget::visibilityChanged, this, [this, dock](bool) {
        const bool editing = !dock->isHidden();
        m_actions.editZone->setChecked(editing);
        if (editing && m_actions.pickStart->isChecked())
            m_actions.pickStart->setChecked(false); // the left button belongs to the zone tool
        m_zoneEditor->setActive(editing);
    });
    connect(m_zoneEditor, &ZoneEditor::restoreColours, this,
            [this] { showHeatmap(coverage() ? &*coverage() : nullptr); });
    connect(m_zoneEditor, &ZoneEditor::failed, this,
            [this](const QString& message) { report(tr("Inspection zone: %1").arg(message)); });
}

void MainWindow::flyToRegion(const geometry::Vec3& centroid, int seedFace) {
    const auto mesh = m_document->panelMesh();
    if (!mesh || seedFace < 0 || static_cast<std::size_t>(seedFace) >= mesh->faceCount())
        return;
    // From the inspected side, along the region's normal, far enough to see it whole.
    const double side = m_document->outerSideFlipped() ? -1.0 : 1.0;
    const geometry::Vec3 n = side * mesh->faceNormal(seedFace);
    const geometry::Vec3 up =
        std::abs(n.z()) > 0.9 ? geometry::Vec3::UnitY() : geometry::Vec3::UnitZ();
    m_viewport->lookAt(centroid + 4.0 * m_document->camera().standoffMm * n, centroid, up);
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_plugins(std::make_unique<host::PluginManager>()) {
    setObjectName("mainWindow");
    m_plugins->discover();
    m_criteria = std::make_unique<host::PluginCriterionProvider>(*m_plugins);
    m_document = std::make_unique<document::Document>(m_criteria.get());
    m_coveragePlanners = std::make_unique<host::PluginCoveragePlannerProvider>(*m_plugins);
    m_document->setCoveragePlannerProvider(m_coveragePlanners.get());
    m_document->setAutoPreview(true);

    // The viewport with the heat map's legend under it (a widget beside, not over, the Qt 3D
    // window: a native window would cover an overlay).
    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    m_viewport = new viewport::Viewport(centre);
    m_viewport->setObjectName("viewport");
    m_legend = new HeatmapLegend(centre);
    centreLayout->addWidget(m_viewport, 1);
    centreLayout->addWidget(m_legend);
    setCentralWidget(centre);
    m_binder = new DocumentBinder(*m_document, *m_viewport, this);
    m_loader = new PanelLoader(*m_plugins, m_criteria.get(), this);

    m_actions = createWindowActions(*this, *m_document->undoStack());
    createDocks();
    createStatusBar();
    fillPluginMenus();
    m_recent = new RecentFiles(m_settings, m_actions.recentMenu, this);
    connect(m_recent, &RecentFiles::fileChosen, this, [this](const QString& f) { openPath(f); });

    connectFileActions();
    connectViewActions();
    connectPlanActions();
    connectTravelAndHelpActions();
    connectDocument();
    connectSelection();
    applyPreferences();
    restoreWindowState();
    updateTitle();
    updateStatus();
    syncPlanMenus();
    for (const host::PluginRecord& record : m_plugins->plugins())
        if (record.state != host::PluginRecord::State::Loaded)
            m_messages->append(MessageLog::Level::Warning,
                               tr("Plugin %1 not loaded: %2").arg(record.file, record.error));
    if (!m_viewport->hasRendering())
        m_messages->append(MessageLog::Level::Warning,
                           tr("No 3-D view: %1").arg(m_viewport->renderingUnavailableReason()));
}

const std::optional<planning::CoverageResult>& MainWindow::coverage() const {
    return m_document->coverage();
}

MainWindow::~MainWindow() {
    // Stop background work before the document and the plugins it uses go away.
    m_document->cancelAllPreviews();
    m_document->cancelAutoCoverage();
    m_document->cancelCoverageEvaluation();
    m_document->cancelRobotJob();
    m_document->cancelSimulation();
    delete m_loader;
    m_loader = nullptr;
    delete m_binder;
    m_binder = nullptr;
}

QDockWidget* MainWindow::addDock(QWidget* content, const QString& title, const char* name,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(QString::fromLatin1(name)); // saveState() keys docks by object name
    dock->setWidget(content);
    addDockWidget(area, dock);
    m_actions.docksMenu->addAction(dock->toggleViewAction());
    return dock;
}

void MainWindow::createDocks() {
    m_projectTree = new ProjectTree(m_document.get(), this);
    QDockWidget* project = addDock(m_projectTree, tr("Project"), "projectDock",
                                   Qt::LeftDockWidgetArea);
    m_parameters = new ParametersPanel(*m_document, *m_plugins, this);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(m_parameters);
    scroll->setWidgetResizable(true);
    QDockWidget* parameters =
        addDock(scroll, tr("Parameters"), "parametersDock", Qt::LeftDockWidgetArea);
    tabifyDockWidget(project, parameters);
    project->raise();
    m_viewpoints = new ViewpointsView(m_document.get(), this);
    QDockWidget* viewpoints =
        addDock(m_viewpoints, tr("Viewpoints"), "viewpointsDock", Qt::BottomDockWidgetArea);
    m_regions = new CoverageRegionsView(this);
    QDockWidget* regions =
        addDock(m_regions, tr("Coverage Regions"), "regionsDock", Qt::BottomDockWidgetArea);
    tabifyDockWidget(viewpoints, regions);
    connect(m_regions, &CoverageRegionsView::regionChosen, this, &MainWindow::flyToRegion);
    m_history = new QUndoView(m_document->undoStack(), this);
    m_history->setEmptyLabel(tr("<empty project>"));
    QDockWidget* history =
        addDock(m_history, tr("History"), "historyDock", Qt::RightDockWidgetArea);
    createZoneEditor(history);
    m_robotCell = new RobotCellUi(*m_document, *m_plugins, *m_viewport, *m_viewpoints, this);
    QDockWidget* robot = addDock(m_robotCell->dockContent(), tr("Robot"), "robotDock",
                                 Qt::RightDockWidgetArea);
    tabifyDockWidget(history, robot);
    connect(&m_robotCell->dock(), &RobotDock::problem, this, &MainWindow::report);
    createTravelDock(history);
    history->raise(); // the tab in front at first, whatever was tabified beside it last
    m_messages = new MessageLog(this);
    QDockWidget* messages =
        addDock(m_messages, tr("Messages"), "messagesDock", Qt::BottomDockWidgetArea);
    tabifyDockWidget(viewpoints, messages);
    viewpoints->raise();
    // The viewport is the work area: side and bottom docks start narrow (restoreState may
    // override with the user's own layout).
    resizeDocks({viewpoints}, {170}, Qt::Vertical);
    resizeDocks({project, findChild<QDockWidget*>("historyDock")}, {330, 220}, Qt::Horizontal);
    // The Project dock grows with its values (a start at "-11,818.0, 20,475.5, 1,313.3 mm")
    // up to two fifths of the window, so they are read whole rather than scrolled to; beyond
    // that the tree scrolls sideways and never cuts a value.
    const auto fitProject = [this, project] {
        // QTreeView hides sizeHintForColumn; the item view's public one dispatches to it.
        const QAbstractItemView* tree = m_projectTree;
        const int wanted = tree->sizeHintForColumn(0) + tree->sizeHintForColumn(1) +
                           2 * tree->frameWidth() + tree->verticalScrollBar()->sizeHint().width() +
                           8;
        const int limit = 2 * width() / 5;
        if (!project->isHidden() && !project->isFloating() && wanted > project->width())
            resizeDocks({project}, {std::min(wanted, limit)}, Qt::Horizontal);
    };
    // Queued: the tree's texts are final once the change that added or edited them is done.
    const auto fitLater = [this, fitProject] {
        QMetaObject::invokeMethod(this, fitProject, Qt::QueuedConnection);
    };
    connect(m_projectTree->model(), &QAbstractItemModel::dataChanged, this, fitLater);
    connect(m_projectTree->model(), &QAbstractItemModel::rowsInserted, this, fitLater);
    connect(m_parameters, &ParametersPanel::problem, this, &MainWindow::report);
}

void MainWindow::createTravelDock(QDockWidget* beside) {
    m_travel = new TravelDock(m_document.get(), this);
    QDockWidget* travel =
        addDock(m_travel, tr("Travel"), "travelDock", Qt::RightDockWidgetArea);
    tabifyDockWidget(beside, travel);
    connect(m_travel, &TravelDock::problem, this, &MainWindow::report);
    connect(m_actions.simulate, &QAction::triggered, this, [this, travel] {
        travel->show();
        travel->raise();
        m_travel->simulate();
    });
    connect(m_actions.simulationSettings, &QAction::triggered, m_travel,
            &TravelDock::editSimulationSettings);
    m_playback = new PlaybackView(*m_document, *m_travel, m_robotCell->view(), this);
    connect(m_playback, &PlaybackView::viewpointReached, this,
            [this](std::optional<ViewpointKey> key) {
                m_viewport->setHighlightedViewpoint(key ? m_binder->refFor(*key)
                                                        : std::nullopt);
            });
}

void MainWindow::createStatusBar() {
    m_cursorLabel = new QLabel(this);
    m_cursorLabel->setToolTip(tr("Panel point under the cursor"));
    m_nodesLabel = new QLabel(this);
    m_nodesLabel->setToolTip(tr("Viewpoints in the preview and in the saved sets"));
    m_coverageLabel = new QLabel(this);
    m_coverageLabel->setToolTip(tr("Coverage of the saved sets at the last evaluation"));
    m_unitsLabel = new QLabel(this);
    m_unitsLabel->setToolTip(tr("Unit of all lengths (the panel was converted to it on import)"));
    m_progress = new TaskProgress(this);
    statusBar()->addWidget(m_cursorLabel, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_nodesLabel);
    statusBar()->addPermanentWidget(m_coverageLabel);
    statusBar()->addPermanentWidget(m_unitsLabel);
    connect(m_viewport, &viewport::Viewport::cursorOnPanel, this,
            [this](std::optional<geometry::Vec3> p) {
                const QLocale locale;
                m_cursorLabel->setText(p ? tr("X %1  Y %2  Z %3 mm")
                                               .arg(locale.toString(p->x(), 'f', 1),
                                                    locale.toString(p->y(), 'f', 1),
                                                    locale.toString(p->z(), 'f', 1))
                                         : QString());
            });
}

void MainWindow::connectViewActions() {
    const WindowActions& a = m_actions;
    viewport::Viewport* v = m_viewport;
    connect(a.viewFront, &QAction::triggered, v, &viewport::Viewport::viewFront);
    connect(a.viewTop, &QAction::triggered, v, &viewport::Viewport::viewTop);
    connect(a.viewSide, &QAction::triggered, v, &viewport::Viewport::viewSide);
    connect(a.viewIso, &QAction::triggered, v, &viewport::Viewport::viewIso);
    connect(a.fitToPanel, &QAction::triggered, v, &viewport::Viewport::fitToPanel);
    connect(a.showGrid, &QAction::toggled, v, &viewport::Viewport::setGridVisible);
    connect(a.showAxes, &QAction::toggled, v, &viewport::Viewport::setAxesVisible);
    connect(a.showFootprints, &QAction::toggled, v, &viewport::Viewport::setFootprintsVisible);
    connect(a.showCameras, &QAction::toggled, v, &viewport::Viewport::setCamerasVisible);
    connect(a.showGeodesics, &QAction::toggled, v, &viewport::Viewport::setGeodesicsVisible);
    connect(a.showHeatMap, &QAction::toggled, v, &viewport::Viewport::setHeatMapVisible);
    connect(a.xrayCameras, &QAction::toggled, v, &viewport::Viewport::setXray);
    v->setGeodesicsVisible(a.showGeodesics->isChecked());
    auto* guard = new ViewportShortcuts(*v, a.viewportKeys, this);
    connect(guard, &ViewportShortcuts::refused, this, [this](QAction* action) {
        statusBar()->showMessage(
            tr("%1 works in the 3-D view: click the view first")
                .arg(action->shortcut().toString(QKeySequence::NativeText)),
            5000);
    });
}

void MainWindow::connectDocument() {
    using document::Document;
    Document* d = m_document.get();
    connect(d, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(d, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(d, &Document::autosaveFailed, this, &MainWindow::report);
    connect(d, &Document::previewFailed, this,
            [this](document::SessionId, const QString& message) { report(tr("Preview: %1").arg(message)); });
    connectAll(d, this, [this] { updateStatus(); }, &Document::previewStateChanged,
               &Document::setAdded, &Document::setRemoved, &Document::setChanged,
               &Document::documentReset, &Document::panelChanged,
               &Document::currentSessionChanged);
    // The Document drops its coverage evaluation when what it was computed on changes.
    connect(d, &Document::coverageChanged, this, [this] {
        showHeatmap(coverage() ? &*coverage() : nullptr);
        updateStatus();
    });
    connectAll(d, this, [this] { syncPlanMenus(); }, &Document::documentReset,
               &Document::sessionChanged, &Document::currentSessionChanged,
               &Document::outerSideChanged, &Document::travelSettingsChanged,
               &Document::exportSettingsChanged);
}

void MainWindow::connectSelection() {
    connect(m_viewpoints, &ViewpointsView::viewpointSelected, this,
            [this](std::optional<ViewpointKey> key) {
                m_viewport->setHighlightedViewpoint(key ? m_binder->refFor(*key) : std::nullopt);
            });
    connect(m_viewport, &viewport::Viewport::viewpointClicked, this,
            [this](viewport::ViewpointRef ref) { showViewpoint(m_binder->keyFor(ref)); });
}

void MainWindow::showViewpoint(const std::optional<ViewpointKey>& key) {
    m_viewport->setHighlightedViewpoint(key ? m_binder->refFor(*key) : std::nullopt);
    m_viewpoints->selectViewpoint(key);
}

void MainWindow::updateStatus() {
    const document::Document& d = *m_document;
    std::size_t saved = 0;
    for (const auto& set : d.sets())
        saved += set.nodeCount();
    const document::Preview& preview = d.preview(d.currentSession());
    const std::size_t previewNodes = preview.result ? preview.result->nodes.size() : 0;
    m_nodesLabel->setText(tr("Preview %1 · saved %2 in %3 sets")
                              .arg(previewNodes)
                              .arg(saved)
                              .arg(d.sets().size()));
    const auto& coverage = d.coverage();
    m_coverageLabel->setText(
        coverage ? tr("Coverage %1 %").arg(QLocale().toString(coverage->coverage * 100.0, 'f', 1))
                 : tr("Coverage —"));
    m_unitsLabel->setText(tr("Units: mm"));
    if (d.hasPanel() && d.panel().units != QLatin1String("mm"))
        m_unitsLabel->setText(tr("Units: mm (imported from %1)").arg(d.panel().units));
}

QString MainWindow::statusSummary() const {
    return QStringList{m_cursorLabel->text(), m_nodesLabel->text(), m_coverageLabel->text(),
                       m_unitsLabel->text()}
        .join(QStringLiteral(" | "));
}

void MainWindow::report(const QString& message) {
    m_messages->append(MessageLog::Level::Warning, message);
    statusBar()->showMessage(message, 8000);
}

void MainWindow::fail(const QString& title, const QString& message) {
    m_messages->append(MessageLog::Level::Error, message);
    m_prompts.showError(this, title, message);
}

void MainWindow::restoreWindowState() {
    resize(1400, 900);
    restoreGeometry(m_settings.value("window/geometry").toByteArray());
    restoreState(m_settings.value("window/state").toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeKeepChanges()) {
        event->ignore();
        return;
    }
    m_settings.setValue("window/geometry", saveGeometry());
    m_settings.setValue("window/state", saveState());
    m_document->discardRecoveryFile(); // the user chose: saved, or discarded on purpose
    event->accept();
}

bool MainWindow::waitForIdle(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    const auto left = [&] {
        return timeoutMs < 0 ? -1 : std::max<int>(0, timeoutMs - int(timer.elapsed()));
    };
    if (!m_loader->waitForFinished(left()))
        return false;
    while (m_document->isPreviewRunning() || m_document->isAutoCoverageRunning() ||
           m_document->isCoverageEvaluationRunning()) {
        if (timeoutMs >= 0 && timer.elapsed() > timeoutMs)
            return false;
        m_document->waitForPreview(50);
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    // Auto preview is coalesced through the event loop: let a queued request start and finish.
    QCoreApplication::processEvents();
    return m_document->waitForPreview(left());
}

} // namespace geocover::gui
