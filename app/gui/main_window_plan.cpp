// MainWindow: the semi-automatic workflow of paper §2 (Plan menu), travel and help.
#include "gui/main_window.h"

#include "document/coverage_plan.h"
#include "document/document.h"
#include "document/path_json.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "gui/document_binder.h"
#include "gui/panel_loader.h"
#include "gui/task_progress.h"
#include "gui/travel_runner.h"
#include "host/plugin_manager.h"
#include "planning/cancel.h"
#include "planning/inspection_zone.h"
#include "pluginapi/coverage_planner_plugin.h"
#include "pluginapi/criterion_plugin.h"
#include "viewport/viewport.h"
#include "widgets/about_plugins_dialog.h"
#include "widgets/message_log.h"
#include "widgets/shortcuts_dialog.h"

#include <QActionGroup>
#include <QApplication>
#include <QMenu>
#include <QMessageBox>
#include <QDoubleSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <algorithm>
#include <cmath>

namespace geocover::gui {
namespace {

/// The viewport's mouse gestures (Viewport's navigation and picking), for Help → Keyboard
/// Shortcuts: {what it does, how}.
QList<QPair<QString, QString>> mouseControls() {
    return {
        {MainWindow::tr("Orbit"), MainWindow::tr("Left drag")},
        {MainWindow::tr("Pan"), MainWindow::tr("Middle drag, or Shift + left drag")},
        {MainWindow::tr("Zoom at the cursor"), MainWindow::tr("Wheel")},
        {MainWindow::tr("Place the start point"), MainWindow::tr("Right click on the panel")},
        {MainWindow::tr("Turn the start direction 5°"),
         MainWindow::tr("Wheel with the right button held")},
        {MainWindow::tr("Select a camera (and its row)"), MainWindow::tr("Left click on it")},
        {MainWindow::tr("Single-key shortcuts (P, G, H, F, 0–3, +, −)"),
         MainWindow::tr("Work while the 3-D view has the focus: click it first")},
    };
}

// What keeping to the robot's reach cost, for the Messages dock.
QString reachableSummary(const planning::AdmissibleCoverage& r) {
    const double coverable = std::max(r.coverableAreaMm2, 1e-9);
    return MainWindow::tr("Reachable viewpoints only: %1 % of the coverable zone is out of the "
                          "robot's reach; %2 % of the reachable part seen")
        .arg(100.0 * r.unreachableAreaMm2() / coverable, 0, 'f', 1)
        .arg(100.0 * r.admissibleCoverage(), 0, 'f', 2);
}

} // namespace

void MainWindow::connectPlanActions() {
    const WindowActions& a = m_actions;
    connect(m_viewport, &viewport::Viewport::startPointPicked, this, &MainWindow::pickStart);
    connect(m_viewport, &viewport::Viewport::panelClicked, this,
            [this](const geometry::SurfacePoint& p) {
                if (!m_actions.pickStart->isChecked())
                    return;
                m_actions.pickStart->setChecked(false);
                pickStart(p);
            });
    connect(a.pickStart, &QAction::toggled, this, [this](bool on) {
        if (on)
            statusBar()->showMessage(tr("Click on the panel to place the start point"));
        else
            statusBar()->clearMessage();
    });
    connect(m_viewport, &viewport::Viewport::startDirectionRotated, this,
            &MainWindow::rotateStart);
    connect(a.newSession, &QAction::triggered, this, [this] {
        m_document->addSession();
        statusBar()->showMessage(tr("New start session: right-click the panel to place it"),
                                 5000);
    });
    connect(a.generatePreview, &QAction::triggered, this, &MainWindow::generatePreview);
    connect(a.saveSet, &QAction::triggered, this, &MainWindow::saveSet);
    connect(a.pfUp, &QAction::triggered, this, [this] { stepPf(+1); });
    connect(a.pfDown, &QAction::triggered, this, [this] { stepPf(-1); });
    connect(a.criterionGroup, &QActionGroup::triggered, this,
            [this](QAction* action) { chooseCriterion(action->data().toString()); });
    // The three actions run the coverage planner plugins (the same ones `geocover-cli auto
    // --planner` runs): Fill Gaps is the geodesic planner without new grids.
    connect(a.autoCoverage, &QAction::triggered, this, [this] {
        startAutoCoverage(QLatin1String(document::kGeodesicPlannerId), {},
                          tr("Automatic coverage"));
    });
    connect(a.fillGaps, &QAction::triggered, this, [this] {
        startAutoCoverage(QLatin1String(document::kGeodesicPlannerId),
                          {{QLatin1String(document::kGeodesicGridsParameter), false}},
                          tr("Filling gaps"));
    });
    connect(a.optimiseCoverage, &QAction::triggered, this, [this] {
        startAutoCoverage(QStringLiteral("optimise"), {}, tr("Optimising coverage"));
    });
    // Only Reachable Viewpoints needs a cell; a cell's change may enable or disable it.
    connect(m_document.get(), &document::Document::cellChanged, this,
            [this] { syncPlanMenus(); });
    addFurtherCoveragePlanners();
    addTargetCoverageBox();
    connect(a.evaluateCoverage, &QAction::triggered, this, &MainWindow::startCoverageEvaluation);
    connect(m_document.get(), &document::Document::coverageProgress, this,
            [this](double fraction) { m_progress->setProgress(fraction); });
    connect(m_document.get(), &document::Document::coverageEvaluationFinished, this,
            &MainWindow::coverageFinished);
    connect(a.flipOuterSide, &QAction::triggered, this, [this](bool flipped) {
        if (m_document->hasPanel())
            m_document->setOuterSideFlipped(flipped);
        else
            syncPlanMenus();
    });
    connect(m_document.get(), &document::Document::autoCoverageProgress, this,
            [this](double fraction, double coverage) {
                m_progress->setProgress(
                    fraction,
                    coverage < 0.0
                        ? QString()
                        : tr("%1 % of the coverable zone").arg(coverage * 100.0, 0, 'f', 1));
            });
    connect(m_document.get(), &document::Document::autoCoverageFinished, this,
            [this](bool finished, const QString& message) {
                m_progress->finish();
                const auto& outcome = m_document->lastAutoCoverage();
                m_messages->append(
                    finished ? MessageLog::Level::Info : MessageLog::Level::Warning,
                    finished ? tr("Coverage planning: %1 sets added, %2 % of the coverable zone "
                                  "seen, %3 % of the zone (%4)")
                                   .arg(outcome.setsAdded)
                                   .arg(outcome.coverage.coverableCoverage * 100.0, 0, 'f', 2)
                                   .arg(outcome.coverage.coverage * 100.0, 0, 'f', 2)
                                   .arg(message)
                             : tr("Coverage planning stopped: %1").arg(message));
                if (finished && outcome.reachable)
                    m_messages->append(MessageLog::Level::Info,
                                       reachableSummary(*outcome.reachable));
                if (finished && outcome.lowerBound > 0)
                    m_messages->append(MessageLog::Level::Info,
                                       tr("Optimiser: no plan from its candidates needs fewer "
                                          "than %1 viewpoints (LP lower bound)")
                                           .arg(std::ceil(outcome.lowerBound - 1e-6), 0, 'f', 0));
            });
}

void MainWindow::connectTravelAndHelpActions() {
    const WindowActions& a = m_actions;
    connect(a.planPath, &QAction::triggered, this, &MainWindow::planPath);
    connect(a.plannerGroup, &QActionGroup::triggered, this, [this](QAction* action) {
        document::TravelSettings settings = m_document->travelSettings();
        if (settings.plannerId == action->data().toString())
            return;
        settings.plannerId = action->data().toString();
        settings.parameters = {}; // the new planner's defaults
        settings.result = {};     // a path of the old planner is not this planner's
        m_document->setTravelSettings(settings);
    });
    connect(a.postGroup, &QActionGroup::triggered, this, [this](QAction* action) {
        document::ExportSettings settings = m_document->exportSettings();
        if (settings.postId == action->data().toString())
            return;
        settings.postId = action->data().toString();
        settings.parameters = {};
        m_document->setExportSettings(settings);
    });
    connect(a.shortcuts, &QAction::triggered, this, [this] {
        ShortcutsDialog dialog(m_actions.byMenu, this);
        dialog.addControls(tr("Mouse in the 3-D view"), mouseControls());
        dialog.exec();
    });
    connect(a.aboutPlugins, &QAction::triggered, this, [this] {
        AboutPluginsDialog dialog(*m_plugins, this);
        dialog.exec();
    });
    connect(a.about, &QAction::triggered, this, [this] {
        QMessageBox::about(
            this, tr("About GeoCover"),
            tr("<h3>GeoCover %1</h3><p>Camera viewpoints and robot paths for the "
               "non-destructive inspection of curved panels, after Chatterjee and Issac "
               "(Applied Sciences, 2024), with straightest geodesics on the triangle "
               "mesh.</p>")
                .arg(QStringLiteral(GEOCOVER_VERSION)));
    });
    connect(a.aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
}

document::SessionId MainWindow::ensureSession() {
    if (m_document->session(m_document->currentSession()))
        return m_document->currentSession();
    return m_document->addSession();
}

void MainWindow::pickStart(const geometry::SurfacePoint& point) {
    if (!m_document->hasPanel())
        return;
    const document::SessionId id = ensureSession();
    try {
        m_document->setStartPoint(id, point);
    } catch (const InputError& e) {
        report(QString::fromStdString(e.what()));
    }
}

void MainWindow::rotateStart(double deltaDeg) {
    const document::StartSession* session = m_document->session(m_document->currentSession());
    if (session && session->start)
        m_document->rotateStart(session->id, deltaDeg);
}

void MainWindow::generatePreview() {
    const document::StartSession* session = m_document->session(m_document->currentSession());
    if (!session || !session->start) {
        report(tr("Place a start point first: right-click on the panel"));
        return;
    }
    if (!m_document->requestPreview(session->id))
        report(tr("Preview: %1").arg(m_document->preview(session->id).error));
}

void MainWindow::saveSet() {
    try {
        const document::SetId id = m_document->savePreview(m_document->currentSession());
        statusBar()->showMessage(tr("Saved %1").arg(m_document->set(id)->name), 5000);
    } catch (const InputError& e) {
        report(QString::fromStdString(e.what()));
    }
}

void MainWindow::stepPf(int steps) {
    if (m_document->session(m_document->currentSession()))
        m_document->stepProjectionFactor(m_document->currentSession(), steps);
}

void MainWindow::chooseCriterion(const QString& id) {
    try {
        m_document->setCriterion(ensureSession(), id, {});
    } catch (const InputError& e) {
        report(QString::fromStdString(e.what()));
        syncPlanMenus();
    }
}

void MainWindow::addTargetCoverageBox() {
    // The target was a hidden setting: it stands beside the Automatic Coverage button now.
    auto* toolBar = findChild<QToolBar*>(QStringLiteral("planToolBar"));
    if (!toolBar)
        return;
    m_targetCoverage = new QDoubleSpinBox(toolBar);
    m_targetCoverage->setObjectName(QStringLiteral("targetCoverage"));
    m_targetCoverage->setRange(10.0, 100.0);
    m_targetCoverage->setDecimals(1);
    m_targetCoverage->setSingleStep(0.5);
    m_targetCoverage->setPrefix(tr("to "));
    m_targetCoverage->setSuffix(tr(" %"));
    m_targetCoverage->setToolTip(tr("Automatic Coverage, Fill Gaps and Optimise Coverage plan "
                                    "until this much of the coverable zone is seen"));
    m_targetCoverage->setValue(
        100.0 * std::clamp(m_settings.value("preferences/targetCoverage", 0.995).toDouble(), 0.1,
                           1.0));
    connect(m_targetCoverage, &QDoubleSpinBox::valueChanged, this, [this](double percent) {
        m_settings.setValue("preferences/targetCoverage", percent / 100.0);
    });
    toolBar->addWidget(m_targetCoverage);
}

void MainWindow::startAutoCoverage(const QString& plannerId, const QVariantMap& parameters,
                                   const QString& title) {
    if (!m_document->hasPanel() || m_progress->isRunning())
        return;
    document::AutoCoverageRequest request;
    request.plannerId = plannerId;
    request.plannerParameters = parameters;
    if (const auto* s = m_document->session(m_document->currentSession())) {
        request.criterionId = s->criterionId;
        request.criterionParameters = s->criterionParameters;
        request.projectionFactor = s->projectionFactor;
    } else {
        const auto criteria = m_plugins->instancesOf<pluginapi::CriterionPlugin>();
        if (criteria.empty())
            return fail(tr("Automatic coverage"), tr("No criterion plugin is loaded"));
        request.criterionId = criteria.front().first->meta.id;
        request.projectionFactor = m_document->camera().projectionFactor;
    }
    request.targetCoverage = m_settings.value("preferences/targetCoverage", 0.995).toDouble();
    request.reachableOnly =
        m_actions.reachableOnly->isEnabled() && m_actions.reachableOnly->isChecked();
    try {
        m_document->requestAutoCoverage(request);
        m_progress->begin(request.reachableOnly ? tr("%1, reachable viewpoints only").arg(title)
                                                : title,
                          [this] { m_document->cancelAutoCoverage(); });
    } catch (const InputError& e) {
        fail(tr("Automatic coverage"), QString::fromStdString(e.what()));
    }
}

// A coverage planner added as a plugin folder gets its own entry in the Plan menu, after the
// built-in ones (geodesic: Automatic Coverage and Fill Gaps; optimise: Optimise Coverage).
void MainWindow::addFurtherCoveragePlanners() {
    QMenu* menu = nullptr;
    for (QObject* o : m_actions.optimiseCoverage->associatedObjects())
        if (auto* m = qobject_cast<QMenu*>(o))
            menu = m;
    if (!menu)
        return;
    for (const auto& [record, plugin] :
         m_plugins->instancesOf<pluginapi::CoveragePlannerPlugin>()) {
        const QString id = record->meta.id;
        if (id == QLatin1String("geodesic") || id == QLatin1String("optimise"))
            continue;
        const QString name = record->meta.displayName.isEmpty() ? id : record->meta.displayName;
        auto* action = new QAction(tr("Automatic Coverage: %1").arg(name), this);
        action->setStatusTip(record->meta.description);
        action->setData(id);
        menu->insertAction(m_actions.evaluateCoverage, action);
        connect(action, &QAction::triggered, this,
                [this, id, name] { startAutoCoverage(id, {}, name); });
    }
}

void MainWindow::startCoverageEvaluation() {
    if (!m_document->hasPanel() || m_progress->isRunning())
        return;
    try {
        m_document->requestCoverageEvaluation();
    } catch (const InputError& e) {
        return report(QString::fromStdString(e.what()));
    }
    m_progress->begin(tr("Evaluating coverage"),
                      [this] { m_document->cancelCoverageEvaluation(); });
}

void MainWindow::coverageFinished(bool finished, const QString& message) {
    m_progress->finish();
    if (!finished) {
        if (message == document::Document::tr("cancelled"))
            statusBar()->showMessage(tr("Coverage evaluation cancelled"), 5000);
        else
            report(tr("Coverage: %1").arg(message));
        return;
    }
    const auto& result = *coverage();
    m_messages->append(MessageLog::Level::Info,
                       tr("Coverage %1 %, mean overlap %2, %3 uncovered regions")
                           .arg(result.coverage * 100.0, 0, 'f', 1)
                           .arg(result.meanOverlap, 0, 'f', 2)
                           .arg(result.uncovered.size()));
}

void MainWindow::planPath() {
    try {
        const document::TravelResult travel = planDocumentTravel(*m_document, *m_plugins);
        document::TravelSettings settings = m_document->travelSettings();
        settings.parameters = QJsonObject::fromVariantMap(travel.parameters);
        settings.result = document::travelToJson(travel);
        m_document->setTravelSettings(settings, tr("Plan path"));
        m_messages->append(MessageLog::Level::Info,
                           tr("Travel path (%1): %2 viewpoints, %3 mm, %4 s")
                               .arg(travel.planner)
                               .arg(travel.path.order.size())
                               .arg(travel.path.lengthMm, 0, 'f', 0)
                               .arg(travel.path.cycleTimeS, 0, 'f', 1));
        if (travel.path.blockedLinks > 0)
            report(tr("%1 link(s) of the travel path still cross the panel")
                       .arg(travel.path.blockedLinks));
    } catch (const InputError& e) {
        fail(tr("Travel"), QString::fromStdString(e.what()));
    } catch (const planning::Cancelled&) {
    }
}

void MainWindow::syncPlanMenus() {
    const document::StartSession* session = m_document->session(m_document->currentSession());
    for (QAction* action : m_actions.criterionGroup->actions())
        action->setChecked(session && action->data().toString() == session->criterionId);
    for (QAction* action : m_actions.plannerGroup->actions())
        action->setChecked(action->data().toString() == m_document->travelSettings().plannerId);
    for (QAction* action : m_actions.postGroup->actions())
        action->setChecked(action->data().toString() == m_document->exportSettings().postId);
    m_actions.flipOuterSide->setChecked(m_document->outerSideFlipped());
    m_actions.reachableOnly->setEnabled(m_document->cell().has_value());
}

void MainWindow::applyStartOptions(const GuiOptions& options) {
    if (m_loader->isRunning()) {
        m_pendingStart = options; // applied by loadFinished()
        return;
    }
    if (!m_document->hasPanel())
        return;
    const geometry::PanelMesh& mesh = *m_document->panelMesh();
    const document::StartSession* current = m_document->session(m_document->currentSession());
    if (options.start) {
        pickStart(geometry::locateOnSurface(mesh, *options.start));
    } else if (options.preview && !(current && current->start)) {
        // The paper's first start: the panel's top, straight above the middle of its footprint.
        const geometry::Vec3 c = mesh.bounds().center();
        pickStart(geometry::locateOnSurface(mesh, {c.x(), c.y(), mesh.bounds().max.z() + 1.0}));
    }
    if (options.angleDeg)
        if (const auto* s = m_document->session(m_document->currentSession()))
            m_document->setStartAngle(s->id, *options.angleDeg);
    if (options.preview)
        generatePreview();
}

} // namespace geocover::gui
