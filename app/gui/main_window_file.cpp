// MainWindow: projects and panel files, export, preferences (File and Edit menus).
#include "gui/main_window.h"

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/travel_staleness.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "gui/document_binder.h"
#include "gui/panel_loader.h"
#include "gui/recent_files.h"
#include "gui/robot_cell_ui.h"
#include "gui/report_exporter.h"
#include "gui/task_progress.h"
#include "gui/travel_runner.h"
#include "host/plugin_manager.h"
#include "io/mesh_reader.h"
#include "pluginapi/criterion_plugin.h"
#include "pluginapi/importer_plugin.h"
#include "report/plugin_entries.h"
#include "samples/samples.h"
#include "viewport/viewport.h"
#include "widgets/message_log.h"
#include "widgets/preferences_dialog.h"
#include "widgets/travel_dock.h"

#include <QActionGroup>
#include <algorithm>
#include <QApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QMenu>
#include <QStatusBar>
#include <QUndoStack>

namespace geocover::gui {
namespace {

const char* const kProjectFilter = QT_TRANSLATE_NOOP("MainWindow", "GeoCover projects (*.cppproj)");

/// The Document's simulation of its travel path, run now when there is none (progress in the
/// status bar, Cancel stops it). Returns why there is none after all (failed, cancelled), or
/// empty. Throws InputError when the simulation cannot start.
QString ensureSimulation(document::Document& document, TaskProgress& progress) {
    if (document.simulation())
        return {};
    if (progress.isRunning())
        return QCoreApplication::translate("MainWindow", "%1 is running: export when it is done")
            .arg(progress.title());
    QEventLoop loop;
    bool done = false;
    QString message;
    const auto step = QObject::connect(&document, &document::Document::simulationProgress,
                                       &progress, [&](double f) { progress.setProgress(f); });
    const auto end = QObject::connect(&document, &document::Document::simulationFinished, &loop,
                                      [&](bool, const QString& why) {
                                          done = true;
                                          message = why;
                                          loop.quit();
                                      });
    progress.begin(QCoreApplication::translate("MainWindow", "Simulating the robot program"),
                   [&document] { document.cancelSimulation(); });
    try {
        document.requestSimulation();
        if (!done)
            loop.exec();
    } catch (...) {
        progress.finish();
        QObject::disconnect(step);
        QObject::disconnect(end);
        throw;
    }
    progress.finish();
    QObject::disconnect(step);
    QObject::disconnect(end);
    if (document.simulation())
        return {};
    return message.isEmpty() ? QCoreApplication::translate("MainWindow", "cancelled") : message;
}

QString patterns(const QStringList& extensions) {
    QStringList list;
    for (const QString& e : extensions)
        list << QStringLiteral("*.") + e.toLower();
    return list.join(' ');
}

struct ImportFormat {
    QString name;
    QStringList extensions;
};

/// Where a format goes in File → Import Panel: the formats panels come in (STL, STEP/IGES,
/// OBJ, PLY, 3MF, glTF) in this order, -1 for the rest ("Other Formats", by name).
int importRank(const ImportFormat& format) {
    static const QList<QStringList> kFirst{{"stl"},        {"step", "stp", "iges", "igs"},
                                           {"obj"},        {"ply"},
                                           {"3mf"},        {"gltf", "glb"}};
    for (qsizetype k = 0; k < kFirst.size(); ++k)
        for (const QString& e : format.extensions)
            if (kFirst[k].contains(e.toLower()))
                return static_cast<int>(k);
    return -1;
}

/// The built-in formats, one entry each, glTF's two extensions in one entry; then the
/// importer plugins'.
std::vector<ImportFormat> importFormats(const host::PluginManager& plugins) {
    std::vector<ImportFormat> formats;
    QStringList gltf;
    for (const std::string& e : io::readableExtensions()) {
        const QString ext = QString::fromStdString(e);
        if (ext == QLatin1String("gltf") || ext == QLatin1String("glb"))
            gltf << ext;
        else
            formats.push_back({ext.toUpper(), {ext}});
    }
    if (!gltf.isEmpty())
        formats.push_back({QStringLiteral("glTF"), gltf});
    for (const auto& [record, importer] : plugins.instancesOf<pluginapi::ImporterPlugin>())
        formats.push_back({importer->formatName(), importer->fileExtensions()});
    return formats;
}

} // namespace

void MainWindow::fillPluginMenus() {
    // Import: the engineer's formats first, in a fixed order; every other one under "Other
    // Formats" (assimp reads some seventy).
    std::vector<ImportFormat> formats = importFormats(*m_plugins);
    std::stable_sort(formats.begin(), formats.end(),
                     [](const ImportFormat& a, const ImportFormat& b) {
                         const int ra = importRank(a), rb = importRank(b);
                         if ((ra < 0) != (rb < 0))
                             return rb < 0;
                         return ra >= 0 ? ra < rb : a.name.localeAwareCompare(b.name) < 0;
                     });
    QMenu* others = nullptr;
    QStringList all;
    for (const ImportFormat& format : formats) {
        QMenu* menu = m_actions.importMenu;
        if (importRank(format) < 0) {
            if (!others)
                others = m_actions.importMenu->addMenu(tr("Other Formats"));
            menu = others;
        }
        const QString filter = tr("%1 files (%2)").arg(format.name, patterns(format.extensions));
        QAction* action = menu->addAction(tr("%1…").arg(format.name));
        action->setStatusTip(tr("Import a %1 panel").arg(format.name));
        connect(action, &QAction::triggered, this, [this, filter] { importDialog(filter); });
        all << format.extensions;
    }
    if (others)
        others->setObjectName(QStringLiteral("otherImportFormats"));
    const QString anyFilter = tr("Panels (%1)").arg(patterns(all));
    connect(m_actions.importAny, &QAction::triggered, this,
            [this, anyFilter] { importDialog(anyFilter); });

    for (const samples::SampleInfo& sample : samples::sampleCatalog()) {
        const QString name = QString::fromStdString(sample.name);
        QAction* action = m_actions.sampleMenu->addAction(name);
        action->setStatusTip(QString::fromStdString(sample.description));
        connect(action, &QAction::triggered, this, [this, name] { openSample(name); });
    }
    for (const auto& [record, plugin] : m_plugins->instancesOf<pluginapi::CriterionPlugin>())
        addChoice(m_actions.criterionMenu, m_actions.criterionGroup, record->meta.displayName,
                  record->meta.id);
    for (const PluginChoice& c : travelPlanners(*m_plugins))
        addChoice(m_actions.plannerMenu, m_actions.plannerGroup, c.name, c.id);
    for (const PluginChoice& c : postProcessors(*m_plugins))
        addChoice(m_actions.postMenu, m_actions.postGroup, c.name, c.id);
}

void MainWindow::connectFileActions() {
    const WindowActions& a = m_actions;
    connect(a.newProject, &QAction::triggered, this, &MainWindow::newProject);
    connect(a.open, &QAction::triggered, this, &MainWindow::openDialog);
    connect(a.save, &QAction::triggered, this, &MainWindow::save);
    connect(a.saveAs, &QAction::triggered, this, &MainWindow::saveAs);
    connect(a.exportProgram, &QAction::triggered, this, &MainWindow::exportProgramDialog);
    connectReportExport();
    connect(a.quit, &QAction::triggered, this, &MainWindow::close);
    connect(a.preferences, &QAction::triggered, this, &MainWindow::showPreferences);
    connect(m_loader, &PanelLoader::finished, this, &MainWindow::loadFinished);
    connect(m_loader, &PanelLoader::stageChanged, this,
            [this](const QString& stage) { m_progress->setProgress(-1.0, stage); });
}

void MainWindow::updateTitle() {
    const QString path = m_document->filePath();
    const QString name = path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
    setWindowFilePath(path);
    // "[*]" is where Qt puts the modified mark.
    setWindowTitle(tr("%1[*] — GeoCover").arg(name));
    setWindowModified(m_document->isModified());
}

bool MainWindow::maybeKeepChanges() {
    if (!m_document->isModified())
        return true;
    const auto answer = m_prompts.ask(
        this, tr("Unsaved changes"),
        tr("The project has unsaved changes. Save them before closing it?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newProject() {
    if (!maybeKeepChanges())
        return;
    m_loader->cancel();
    m_document->discardRecoveryFile();
    m_document->clear();
}

void MainWindow::openDialog() {
    const QString path = m_prompts.chooseFile(
        this, {UserPrompts::FileMode::Open, tr("Open Project or Panel"),
               tr(kProjectFilter) + QStringLiteral(";;") + tr("All files (*)"),
               m_settings.value("lastDirectory").toString()});
    if (!path.isEmpty())
        openPath(path);
}

void MainWindow::importDialog(const QString& filter) {
    const QString path = m_prompts.chooseFile(
        this, {UserPrompts::FileMode::Open, tr("Import Panel"),
               filter + QStringLiteral(";;") + tr("All files (*)"),
               m_settings.value("lastDirectory").toString()});
    if (!path.isEmpty())
        openPath(path);
}

bool MainWindow::openPath(const QString& path) {
    const QFileInfo info(path);
    m_settings.setValue("lastDirectory", info.absolutePath());
    if (info.suffix().compare(QLatin1String("cppproj"), Qt::CaseInsensitive) == 0) {
        if (!maybeKeepChanges())
            return false;
        startLoad([this, path] { m_loader->loadProject(path); }, tr("Opening project"));
    } else {
        // A panel import is an undoable edit of the open project: no prompt.
        const QString units = m_settings.value("preferences/importUnits", "mm").toString();
        startLoad([this, path, units] { m_loader->loadMesh(path, units); },
                  tr("Importing panel"));
    }
    return true;
}

void MainWindow::openSample(const QString& name) {
    startLoad([this, name] { m_loader->loadSample(name); }, tr("Building sample panel"));
}

void MainWindow::startLoad(const std::function<void()>& begin, const QString& title) {
    m_progress->begin(title, [this] { m_loader->cancel(); });
    begin();
}

void MainWindow::loadFinished(const LoadOutcome& outcome) {
    m_progress->finish();
    switch (outcome.kind) {
    case LoadOutcome::Kind::Cancelled:
        statusBar()->showMessage(tr("Loading cancelled"), 5000);
        m_pendingStart.reset();
        return;
    case LoadOutcome::Kind::Failed:
        m_pendingStart.reset();
        fail(tr("Cannot open"), outcome.error);
        return;
    case LoadOutcome::Kind::Panel:
        if (!importLoadedPanel(outcome)) {
            m_pendingStart.reset();
            return;
        }
        for (const QString& w : outcome.warnings)
            m_messages->append(MessageLog::Level::Warning, w);
        m_messages->append(MessageLog::Level::Info,
                           tr("Imported %1: %2 triangles").arg(outcome.path).arg(outcome.triangles));
        if (!outcome.path.startsWith(QLatin1String("sample:")))
            m_recent->add(outcome.path);
        break;
    case LoadOutcome::Kind::Project:
        m_document->adopt(std::move(*LoadOutcome(outcome).project), outcome.path);
        m_messages->append(MessageLog::Level::Info, tr("Opened %1").arg(outcome.path));
        m_recent->add(outcome.path);
        break;
    }
    if (m_pendingStart) {
        const GuiOptions options = *m_pendingStart;
        m_pendingStart.reset();
        applyStartOptions(options);
    }
}

bool MainWindow::importLoadedPanel(const LoadOutcome& outcome) {
    document::SetsOnImport policy = document::SetsOnImport::Reproject;
    std::size_t nodes = 0;
    for (const document::SavedSet& set : m_document->sets())
        nodes += set.nodeCount();
    if (nodes > 0) {
        const QLocale locale;
        const int choice =
            m_prompts.choose
                ? m_prompts.choose(
                      this, tr("Import Panel"),
                      tr("The project has %n saved set(s) with %1 viewpoints on the current "
                         "panel.\n\nKeep them: each viewpoint is moved onto the new panel; "
                         "those farther than %2 mm from it are dropped.\nStart over: the "
                         "saved sets are deleted.\n\nEither can be undone.",
                         nullptr, static_cast<int>(m_document->sets().size()))
                          .arg(locale.toString(qulonglong(nodes)))
                          .arg(locale.toString(document::kReprojectToleranceMm)),
                      {tr("Keep Sets"), tr("Start Over")})
                : -1;
        if (choice < 0) {
            statusBar()->showMessage(tr("Import cancelled: the panel was not replaced"), 5000);
            return false;
        }
        if (choice == 1)
            policy = document::SetsOnImport::Discard;
    }
    const document::ImportReport report =
        m_document->importPanel(outcome.mesh, outcome.path, outcome.units, outcome.sha256, policy);
    if (nodes > 0 && policy == document::SetsOnImport::Reproject)
        m_messages->append(report.droppedNodes > 0 ? MessageLog::Level::Warning
                                                   : MessageLog::Level::Info,
                           tr("Saved sets moved onto the new panel: %1 viewpoints kept, %2 "
                              "dropped (farther than %3 mm), %4 set(s) left empty and deleted")
                               .arg(report.keptNodes)
                               .arg(report.droppedNodes)
                               .arg(QLocale().toString(document::kReprojectToleranceMm))
                               .arg(report.droppedSets));
    return true;
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    try {
        m_document->save();
        m_recent->add(m_document->filePath());
        statusBar()->showMessage(tr("Saved %1").arg(m_document->filePath()), 5000);
        return true;
    } catch (const InputError& e) {
        fail(tr("Cannot save"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::saveAs() {
    QString path = m_prompts.chooseFile(
        this, {UserPrompts::FileMode::Save, tr("Save Project As"), tr(kProjectFilter),
               m_document->filePath().isEmpty() ? m_settings.value("lastDirectory").toString()
                                                : m_document->filePath()});
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".cppproj");
    try {
        m_document->save(path);
        m_recent->add(path);
        m_settings.setValue("lastDirectory", QFileInfo(path).absolutePath());
        statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
        return true;
    } catch (const InputError& e) {
        fail(tr("Cannot save"), QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::exportProgramDialog() {
    try {
        const auto stored = [this] {
            return document::travelFromJson(m_document->travelSettings().result,
                                            tr("travel plan"));
        };
        // No path yet, or one out of date (the panel moved, other viewpoints than the saved
        // ones): plan it first.
        const auto current = [&] {
            return !m_document->travelSettings().result.isEmpty() &&
                   document::travelStaleness(*m_document, stored()) ==
                       document::TravelStaleness::Current;
        };
        if (!current()) {
            const document::TravelStaleness why =
                m_document->travelSettings().result.isEmpty()
                    ? document::TravelStaleness::Current
                    : document::travelStaleness(*m_document, stored());
            planPath();
            if (!current())
                return; // planning failed and was reported
            if (why != document::TravelStaleness::Current)
                m_messages->append(MessageLog::Level::Info,
                                   tr("Export Program: the travel path was out of date (%1); "
                                      "planned it again")
                                       .arg(TravelDock::stalenessMessage(why)));
        }
        const document::TravelResult travel = stored();
        // A project with a robot cell: the program the cell runs (simulated first, when it is
        // not yet), refused when it cannot run unless the user exports anyway.
        std::optional<host::RobotProgram> robot;
        QString forced;
        if (m_document->cell()) {
            const QString why = ensureSimulation(*m_document, *m_progress);
            if (!why.isEmpty()) {
                fail(tr("Cannot export"), tr("The robot program was not simulated: %1").arg(why));
                return;
            }
            robot = documentRobotProgram(*m_document, travel);
            if (robot->refused()) {
                const QString text =
                    tr("The robot cannot run this program as it is: %1 unreachable "
                       "viewpoint(s), %2 colliding move(s) (%3). Export it anyway, without the "
                       "configuration of those viewpoints?")
                        .arg(robot->unreachable.size())
                        .arg(robot->collisions.size())
                        .arg(host::problemList(*robot).join(QStringLiteral("; ")));
                if (m_prompts.choose(this, tr("Export Program"), text, {tr("Export Anyway")}) != 0)
                    return;
                forced = tr("Exported anyway: %1").arg(host::refusalText(*robot));
            }
        }
        const QString postId = m_document->exportSettings().postId;
        const QString suffix = programSuffix(*m_plugins, postId);
        const QString path = m_prompts.chooseFile(
            this, {UserPrompts::FileMode::Save, tr("Export Program (%1)").arg(postId),
                   tr("%1 programs (*.%2)").arg(postId, suffix),
                   m_settings.value("lastDirectory").toString()});
        if (path.isEmpty())
            return;
        const QStringList written =
            exportProgram(*m_document, *m_plugins, travel, path, robot ? &*robot : nullptr);
        // The project keeps what was handed on (the report checks the files against it).
        m_document->recordExportedPrograms(
            written, postId, m_document->cell() ? m_document->cell()->robotName() : QString());
        m_messages->append(MessageLog::Level::Info,
                           tr("Exported %1 file(s): %2").arg(written.size()).arg(written.join(", ")));
        if (!forced.isEmpty())
            m_messages->append(MessageLog::Level::Warning, forced);
        statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
    } catch (const InputError& e) {
        fail(tr("Cannot export"), QString::fromStdString(e.what()));
    }
}

void MainWindow::connectReportExport() {
    auto* reports = new ReportExporter(*m_document, report::pluginEntries(m_plugins->plugins()),
                                       *m_progress, this);
    connect(m_actions.exportReport, &QAction::triggered, reports, [this, reports] {
        const QString path = m_prompts.chooseFile(
            this, {UserPrompts::FileMode::Save, tr("Export Report"),
                   tr("PDF report (*.pdf);;HTML report (*.html)"),
                   m_settings.value("lastDirectory").toString()});
        if (!path.isEmpty())
            reports->start(path);
    });
    connect(reports, &ReportExporter::failed, this,
            [this](const QString& message) { fail(tr("Cannot export the report"), message); });
    connect(reports, &ReportExporter::written, this, [this](const QString& path) {
        m_messages->append(MessageLog::Level::Info, tr("Report written: %1").arg(path));
        statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
    });
}

void MainWindow::showPreferences() {
    PreferencesDialog dialog(this);
    dialog.setPreferences(Preferences::load(m_settings));
    if (dialog.exec() != QDialog::Accepted)
        return;
    const Preferences before = Preferences::load(m_settings);
    dialog.preferences().save(m_settings);
    applyPreferences();
    if (dialog.preferences().language != before.language)
        statusBar()->showMessage(tr("The new language applies when GeoCover is started again"),
                                 8000);
}

void MainWindow::applyPreferences() {
    const Preferences p = Preferences::load(m_settings);
    m_document->setAutosaveInterval(p.autosaveMinutes * 60 * 1000);
    m_document->setAutoPreview(p.autoPreview);
    m_binder->setPreviewLineLength(p.previewLineLengthMm);
    m_binder->setPaperYellowSets(p.paperYellowSets);
    m_robotCell->setRobotsFolder(p.robotsFolder);
}

void MainWindow::offerRecovery() {
    const std::vector<document::RecoveryFile> found = document::Document::findRecoveryFiles();
    if (found.empty())
        return;
    const document::RecoveryFile& newest = found.front();
    const auto answer = m_prompts.ask(
        this, tr("Recover unsaved work"),
        tr("GeoCover found unsaved work from %1. Recover it?")
            .arg(QLocale().toString(newest.modified, QLocale::ShortFormat)),
        QMessageBox::Yes | QMessageBox::No);
    try {
        if (answer == QMessageBox::Yes)
            m_document->recover(newest.path);
        else
            QFile::remove(newest.path);
    } catch (const InputError& e) {
        fail(tr("Cannot recover"), QString::fromStdString(e.what()));
    }
}

} // namespace geocover::gui
