#pragma once

#include <QList>
#include <QPair>
#include <QString>

class QAction;
class QActionGroup;
class QMainWindow;
class QMenu;
class QToolBar;
class QUndoStack;

namespace geocover::gui {

/// Every command of the main window, made once and shared by menus, toolbars and shortcuts
/// (the main window connects them). Names follow the menus: File, Edit, View, Plan, Travel, Help.
struct WindowActions {
    // File
    QAction* newProject = nullptr;
    QAction* open = nullptr;
    QMenu* recentMenu = nullptr;
    QMenu* importMenu = nullptr; ///< "All supported…" first, then one entry per format
    QMenu* sampleMenu = nullptr; ///< the built-in reference panels
    QAction* importAny = nullptr;
    QAction* save = nullptr;
    QAction* saveAs = nullptr;
    QAction* exportProgram = nullptr;
    QAction* exportReport = nullptr; ///< the inspection plan report (PDF or HTML)
    QAction* quit = nullptr;
    // Edit
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    QAction* preferences = nullptr;
    // View
    QMenu* docksMenu = nullptr;
    QAction* viewFront = nullptr;
    QAction* viewTop = nullptr;
    QAction* viewSide = nullptr;
    QAction* viewIso = nullptr;
    QAction* fitToPanel = nullptr;
    QAction* showGrid = nullptr;
    QAction* showAxes = nullptr;
    QAction* showFootprints = nullptr;
    QAction* showCameras = nullptr;
    QAction* xrayCameras = nullptr; ///< cameras drawn through the panel
    QAction* showGeodesics = nullptr;
    QAction* showHeatMap = nullptr;
    // Plan
    QAction* pickStart = nullptr; ///< checkable: the next left click on the panel places it
    QAction* newSession = nullptr;
    QAction* generatePreview = nullptr;
    QAction* saveSet = nullptr;
    QAction* pfUp = nullptr;
    QAction* pfDown = nullptr;
    QMenu* criterionMenu = nullptr;
    QActionGroup* criterionGroup = nullptr; ///< one checkable action per criterion, data = id
    QAction* autoCoverage = nullptr;
    QAction* fillGaps = nullptr;
    QAction* optimiseCoverage = nullptr;
    QAction* reachableOnly = nullptr; ///< checkable: the three above keep to the robot's reach
    QAction* evaluateCoverage = nullptr;
    QAction* editZone = nullptr;
    QAction* flipOuterSide = nullptr;
    // Travel
    QAction* planPath = nullptr;
    QAction* simulate = nullptr; ///< the robot's program over the travel path (Travel dock)
    QAction* simulationSettings = nullptr; ///< the cell's simulation settings (a dialog)
    QMenu* plannerMenu = nullptr;
    QActionGroup* plannerGroup = nullptr; ///< data = planner id
    QMenu* postMenu = nullptr;
    QActionGroup* postGroup = nullptr; ///< data = post-processor id
    // Help
    QAction* shortcuts = nullptr;
    QAction* aboutPlugins = nullptr;
    QAction* about = nullptr;
    QAction* aboutQt = nullptr;

    /// The actions with a single-key shortcut (P, G, H, F, 0–3, +, −): the keys work only
    /// while the 3-D view has the focus (ViewportShortcuts), so a key typed elsewhere by
    /// mistake changes nothing unseen.
    QList<QAction*> viewportKeys;

    /// Every action with a shortcut or in a menu, grouped by menu title (Help → Keyboard
    /// shortcuts lists them).
    QList<QPair<QString, QList<QAction*>>> byMenu;
};

/// Makes the actions, the menu bar and the toolbars of `window`; Undo and Redo come from the
/// undo stack (their text names the command: "Undo Move start point"). The import, sample,
/// criterion, planner and post-processor entries are filled in by the main window from what is
/// loaded.
WindowActions createWindowActions(QMainWindow& window, QUndoStack& undoStack);

/// Adds a checkable entry with `data` to a menu and its exclusive group.
QAction* addChoice(QMenu* menu, QActionGroup* group, const QString& text, const QString& data);

} // namespace geocover::gui
