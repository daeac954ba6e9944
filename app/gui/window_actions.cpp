#include "gui/window_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>
#include <QUndoStack>

namespace geocover::gui {
namespace {

/// Collects a menu's actions for the shortcut list while making them.
class MenuBuilder {
public:
    MenuBuilder(QMainWindow& window, WindowActions& actions, const QString& title)
        : m_window(window), m_actions(actions), m_menu(window.menuBar()->addMenu(title)),
          m_title(title) {}
    ~MenuBuilder() { m_actions.byMenu.append({QString(m_title).remove('&'), m_list}); }
    MenuBuilder(const MenuBuilder&) = delete;
    MenuBuilder& operator=(const MenuBuilder&) = delete;

    QAction* add(const QString& text, const QString& tip, const QKeySequence& key = {},
                 const QString& icon = {}) {
        auto* action = new QAction(text, &m_window);
        action->setToolTip(key.isEmpty() ? tip
                                         : QStringLiteral("%1 (%2)").arg(
                                               tip, key.toString(QKeySequence::NativeText)));
        action->setStatusTip(tip);
        if (!key.isEmpty())
            action->setShortcut(key);
        if (!icon.isEmpty())
            action->setIcon(QIcon::fromTheme(icon));
        return add(action);
    }
    QAction* add(QAction* action) {
        m_menu->addAction(action);
        m_list.append(action);
        return action;
    }
    QAction* toggle(const QString& text, const QString& tip, const QKeySequence& key = {},
                    bool on = true) {
        QAction* action = add(text, tip, key);
        action->setCheckable(true);
        action->setChecked(on);
        return action;
    }
    QMenu* submenu(const QString& title) { return m_menu->addMenu(title); }
    void separator() { m_menu->addSeparator(); }
    QMenu* menu() const { return m_menu; }

private:
    QMainWindow& m_window;
    WindowActions& m_actions;
    QMenu* m_menu;
    QString m_title;
    QList<QAction*> m_list;
};

void createFileMenu(QMainWindow& w, WindowActions& a) {
    MenuBuilder m(w, a, QObject::tr("&File"));
    a.newProject = m.add(QObject::tr("&New"), QObject::tr("Start an empty project"),
                         QKeySequence::New, "document-new");
    a.open = m.add(QObject::tr("&Open…"), QObject::tr("Open a project or a panel file"),
                   QKeySequence::Open, "document-open");
    a.recentMenu = m.submenu(QObject::tr("Open &Recent"));
    a.importMenu = m.submenu(QObject::tr("&Import Panel"));
    a.importAny = new QAction(QObject::tr("All Supported Formats…"), &w);
    a.importAny->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    a.importAny->setStatusTip(QObject::tr("Import a panel mesh or CAD file (STL, OBJ, PLY, STEP…)"));
    a.importMenu->addAction(a.importAny);
    a.importMenu->addSeparator();
    a.sampleMenu = m.submenu(QObject::tr("Import Sa&mple Panel"));
    m.separator();
    a.save = m.add(QObject::tr("&Save"), QObject::tr("Save the project"), QKeySequence::Save,
                   "document-save");
    a.saveAs = m.add(QObject::tr("Save &As…"), QObject::tr("Save the project under a new name"),
                     QKeySequence::SaveAs, "document-save-as");
    a.exportProgram =
        m.add(QObject::tr("&Export Program…"),
              QObject::tr("Write the robot or machine program of the travel path"),
              QKeySequence(Qt::CTRL | Qt::Key_E), "document-export");
    a.exportReport = m.add(QObject::tr("Export Repor&t…"),
                           QObject::tr("Write the inspection plan report (PDF or HTML)"),
                           QKeySequence(), "document-print");
    m.separator();
    a.quit = m.add(QObject::tr("&Quit"), QObject::tr("Quit GeoCover"), QKeySequence::Quit,
                   "application-exit");
}

void createEditMenu(QMainWindow& w, WindowActions& a, QUndoStack& undo) {
    MenuBuilder m(w, a, QObject::tr("&Edit"));
    a.undo = m.add(undo.createUndoAction(&w, QObject::tr("&Undo")));
    a.undo->setShortcut(QKeySequence::Undo);
    a.undo->setIcon(QIcon::fromTheme("edit-undo"));
    a.redo = m.add(undo.createRedoAction(&w, QObject::tr("&Redo")));
    // Ctrl+Y as well as the platform's Redo (Ctrl+Shift+Z here): both are what people type.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
        redoKeys.append(QKeySequence(Qt::CTRL | Qt::Key_Y));
    a.redo->setShortcuts(redoKeys);
    a.redo->setIcon(QIcon::fromTheme("edit-redo"));
    m.separator();
    a.preferences = m.add(QObject::tr("&Preferences…"),
                          QObject::tr("Language, autosave and preview settings"),
                          QKeySequence::Preferences, "preferences-system");
    a.preferences->setMenuRole(QAction::PreferencesRole);
}

void createViewMenu(QMainWindow& w, WindowActions& a) {
    MenuBuilder m(w, a, QObject::tr("&View"));
    a.docksMenu = m.submenu(QObject::tr("&Docks"));
    m.separator();
    a.viewFront = m.add(QObject::tr("&Front"), QObject::tr("Look along +Y"), Qt::Key_1);
    a.viewTop = m.add(QObject::tr("&Top"), QObject::tr("Look down −Z"), Qt::Key_2);
    a.viewSide = m.add(QObject::tr("&Side"), QObject::tr("Look along −X"), Qt::Key_3);
    a.viewIso = m.add(QObject::tr("&Isometric"), QObject::tr("Look from +X, −Y, +Z"), Qt::Key_0);
    a.fitToPanel = m.add(QObject::tr("Fit to &Panel"), QObject::tr("Frame the whole panel"),
                         Qt::Key_F, "zoom-fit-best");
    m.separator();
    a.showGrid = m.toggle(QObject::tr("&Grid"), QObject::tr("Show the floor grid"), Qt::Key_G);
    a.showAxes = m.toggle(QObject::tr("&Axes"), QObject::tr("Show the X/Y/Z axes"));
    a.showFootprints = m.toggle(QObject::tr("F&ootprints"),
                                QObject::tr("Show the camera footprints on the panel"));
    a.showCameras = m.toggle(QObject::tr("&Cameras"), QObject::tr("Show the camera frusta"));
    a.xrayCameras = m.toggle(QObject::tr("&X-ray Cameras"),
                             QObject::tr("Show the cameras through the panel, also those under "
                                         "it"),
                             QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_X), false);
    a.showGeodesics = m.toggle(QObject::tr("G&eodesics"),
                               QObject::tr("Show the geodesics that reached the nodes"), {},
                               false);
    a.showHeatMap = m.toggle(QObject::tr("Coverage &Heat Map"),
                             QObject::tr("Colour the panel by how many viewpoints see it"),
                             Qt::Key_H);
}

void createPlanMenu(QMainWindow& w, WindowActions& a) {
    MenuBuilder m(w, a, QObject::tr("&Plan"));
    a.pickStart = m.toggle(QObject::tr("&Pick Start Point"),
                           QObject::tr("Click on the panel to place the start point (a right "
                                       "click places it at any time)"),
                           Qt::Key_P, false);
    a.newSession = m.add(QObject::tr("&New Start Session"),
                         QObject::tr("Start another set from a new start point"),
                         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    a.generatePreview = m.add(QObject::tr("&Generate Preview"),
                              QObject::tr("Run node insertion from the start point"),
                              QKeySequence::Refresh, "view-refresh");
    a.saveSet = m.add(QObject::tr("&Save Set"), QObject::tr("Keep the preview as a saved set"),
                      QKeySequence(Qt::CTRL | Qt::Key_Return), "list-add");
    a.pfUp = m.add(QObject::tr("pf &+0.05"),
                   QObject::tr("Projection factor up: fewer viewpoints, less overlap"),
                   Qt::Key_Plus);
    a.pfDown = m.add(QObject::tr("pf &−0.05"),
                     QObject::tr("Projection factor down: more viewpoints, more overlap"),
                     Qt::Key_Minus);
    a.criterionMenu = m.submenu(QObject::tr("Stoppage &Criterion"));
    a.criterionGroup = new QActionGroup(&w);
    m.separator();
    a.autoCoverage = m.add(QObject::tr("&Automatic Coverage"),
                           QObject::tr("Add grids and gap-filling viewpoints until the target "
                                       "share of the coverable zone is seen"),
                           QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    a.fillGaps = m.add(QObject::tr("F&ill Gaps"),
                       QObject::tr("Add single viewpoints where the saved sets leave the "
                                   "coverable zone unseen, up to the target"),
                       QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G));
    a.optimiseCoverage = m.add(QObject::tr("&Optimise Coverage"),
                               QObject::tr("Choose the fewest viewpoints from grid and normal "
                                           "candidates (set cover), with a lower bound"),
                               QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    a.reachableOnly = m.toggle(QObject::tr("Only &Reachable Viewpoints"),
                               QObject::tr("Automatic Coverage, Fill Gaps and Optimise Coverage "
                                           "place only viewpoints the robot cell reaches, "
                                           "collision-free (needs a robot in the Robot dock)"),
                               {}, false);
    a.reachableOnly->setObjectName(QStringLiteral("reachableOnly"));
    a.evaluateCoverage = m.add(QObject::tr("&Evaluate Coverage"),
                               QObject::tr("Compute the coverage of the saved sets (heat map)"),
                               QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    a.editZone = m.toggle(QObject::tr("Edit Inspection &Zone"),
                          QObject::tr("Choose the faces that must be seen: patches, brush, box "
                                      "(the Inspection Zone dock)"),
                          Qt::Key_Z, false);
    a.flipOuterSide = m.toggle(QObject::tr("&Flip Outer Side"),
                               QObject::tr("Inspect the side opposite to the face normals"), {},
                               false);
}

void createTravelAndHelpMenus(QMainWindow& w, WindowActions& a) {
    {
        MenuBuilder m(w, a, QObject::tr("&Travel"));
        a.planPath = m.add(QObject::tr("&Plan Path"),
                           QObject::tr("Order the saved viewpoints and plan the moves"),
                           QKeySequence(Qt::CTRL | Qt::Key_T));
        a.simulate = m.add(QObject::tr("&Simulate Robot"),
                           QObject::tr("Simulate the robot's program over the travel path: "
                                       "collisions, flips and cycle time (the Travel dock)"));
        a.simulationSettings =
            m.add(QObject::tr("Si&mulation Settings…"),
                  QObject::tr("How the robot's program is simulated: collision margin, floor, "
                              "camera body, home pose, joint speed, trigger time"));
        a.plannerMenu = m.submenu(QObject::tr("Pla&nner"));
        a.plannerGroup = new QActionGroup(&w);
        a.postMenu = m.submenu(QObject::tr("P&ost-Processor"));
        a.postGroup = new QActionGroup(&w);
    }
    MenuBuilder m(w, a, QObject::tr("&Help"));
    a.shortcuts = m.add(QObject::tr("&Keyboard Shortcuts"), QObject::tr("List every shortcut"),
                        QKeySequence::HelpContents);
    a.aboutPlugins = m.add(QObject::tr("About &Plugins"),
                           QObject::tr("Every plugin found, its state and any error"));
    a.about = m.add(QObject::tr("&About GeoCover"), QObject::tr("Version and licence"));
    a.about->setMenuRole(QAction::AboutRole);
    a.aboutQt = m.add(QObject::tr("About &Qt"), QObject::tr("The Qt version in use"));
    a.aboutQt->setMenuRole(QAction::AboutQtRole);
}

void createToolBars(QMainWindow& w, const WindowActions& a) {
    QToolBar* file = w.addToolBar(QObject::tr("File"));
    file->setObjectName("fileToolBar");
    file->addActions({a.newProject, a.open, a.save});
    QToolBar* plan = w.addToolBar(QObject::tr("Plan"));
    plan->setObjectName("planToolBar");
    plan->addActions({a.pickStart, a.generatePreview, a.pfDown, a.pfUp, a.saveSet,
                      a.autoCoverage, a.fillGaps});
    QToolBar* view = w.addToolBar(QObject::tr("View"));
    view->setObjectName("viewToolBar");
    view->addActions({a.viewFront, a.viewTop, a.viewSide, a.viewIso, a.fitToPanel});
}

} // namespace

QAction* addChoice(QMenu* menu, QActionGroup* group, const QString& text, const QString& data) {
    QAction* action = menu->addAction(text);
    action->setCheckable(true);
    action->setData(data);
    group->addAction(action);
    return action;
}

WindowActions createWindowActions(QMainWindow& window, QUndoStack& undoStack) {
    WindowActions actions;
    createFileMenu(window, actions);
    createEditMenu(window, actions, undoStack);
    createViewMenu(window, actions);
    createPlanMenu(window, actions);
    createTravelAndHelpMenus(window, actions);
    createToolBars(window, actions);
    const WindowActions& a = actions;
    actions.viewportKeys = {a.viewFront, a.viewTop,  a.viewSide, a.viewIso, a.fitToPanel,
                            a.showGrid,  a.showHeatMap, a.pickStart, a.pfUp, a.pfDown};
    for (QAction* action : actions.viewportKeys)
        action->setToolTip(QObject::tr("%1 — the key works in the 3-D view")
                               .arg(action->toolTip()));
    return actions;
}

} // namespace geocover::gui
