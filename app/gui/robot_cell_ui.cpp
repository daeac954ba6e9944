#include "gui/robot_cell_ui.h"

#include "document/document.h"
#include "gui/robot_cell_view.h"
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
