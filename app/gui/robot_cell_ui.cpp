#include "gui/robot_cell_ui.h"

#include "document/document.h"
#include "gui/robot_cell_view.h"
#include "gui/robot_meshes.h"
#include "host/plugin_lookup.h"
#include "host/robot_loading.h"
#include "pluginapi/kinematics_plugin.h"
#include "widgets/robot_dock.h"

#include <QCoreApplication>
#include <QScrollArea>

namespace geocover::gui {

RobotCellUi::RobotCellUi(document::Document& document, const host::PluginManager& plugins,
                         viewport::Viewport& viewport, ViewpointsView& viewpoints, QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_provider(std::make_unique<host::PluginRobotProvider>(
          plugins, host::robotDirs(QCoreApplication::applicationDirPath()))) {
    document.setRobotProvider(m_provider.get());
    auto* scroll = new QScrollArea;
    m_dock = new RobotDock(&document, host::pluginIds<pluginapi::KinematicsPlugin>(plugins));
    scroll->setWidget(m_dock);
    scroll->setWidgetResizable(true);
    scroll->setObjectName(QStringLiteral("robotDockScroll"));
    m_content = scroll;
    m_view = new RobotCellView(document, viewport, viewpoints, this);
    connect(&document, &document::Document::cellChanged, this, &RobotCellUi::reportMeshProblems);
    connect(&document, &document::Document::documentReset, this, &RobotCellUi::reportMeshProblems);
}

void RobotCellUi::reportMeshProblems() {
    const auto& cell = m_document.cell();
    const QString robot = cell ? cell->robotId + QLatin1Char('|') + cell->robotFile : QString();
    if (robot == m_meshesChecked)
        return; // the same robot: its meshes were looked at
    m_meshesChecked = robot;
    if (!cell)
        return;
    try {
        if (const auto model = m_provider->load(*cell).model)
            for (const QString& problem : meshProblems(*model))
                emit m_dock->problem(problem);
    } catch (const std::exception&) {
        // A robot that cannot be loaded: the dock says so when it is checked.
    }
}

RobotCellUi::~RobotCellUi() = default;

void RobotCellUi::setRobotsFolder(const QString& folder) {
    if (folder == m_folder)
        return;
    m_folder = folder;
    m_provider->setDirs(host::robotDirs(QCoreApplication::applicationDirPath(),
                                        folder.isEmpty() ? QStringList{} : QStringList{folder}));
    m_dock->refreshRobots();
    m_view->refresh();
}

} // namespace geocover::gui
