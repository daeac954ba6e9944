#pragma once

#include <QObject>
#include <QString>
#include <memory>

class QWidget;

namespace geocover::document {
class Document;
}
namespace geocover::host {
class PluginManager;
class PluginRobotProvider;
} // namespace geocover::host
namespace geocover::viewport {
class Viewport;
}

namespace geocover::gui {

class RobotCellView;
class RobotDock;
class ViewpointsView;

/// The workstation's robot cell in one place, so the main window only docks it: the Document's
/// RobotProvider (the robot library, the robots folder of Preferences, the kinematics plugins),
/// the Robot dock and the cell's view in the viewport. Destroyed after the document (a child of
/// the window, whose document goes with its members), so the provider outlives its robot jobs.
class RobotCellUi : public QObject {
    Q_OBJECT

public:
    RobotCellUi(document::Document& document, const host::PluginManager& plugins,
                viewport::Viewport& viewport, ViewpointsView& viewpoints, QObject* parent);
    ~RobotCellUi() override;

    /// The dock's content: the Robot dock in a scroll area.
    QWidget* dockContent() const { return m_content; }
    RobotDock& dock() const { return *m_dock; }
    RobotCellView& view() const { return *m_view; }
    /// A user folder of URDF files searched before the library (Preferences); empty: none.
    void setRobotsFolder(const QString& folder);

private:
    /// Says in the dock's messages which link meshes of a newly chosen robot cannot be drawn.
    void reportMeshProblems();

    document::Document& m_document;
    std::unique_ptr<host::PluginRobotProvider> m_provider;
    QWidget* m_content = nullptr;
    RobotDock* m_dock = nullptr;
    RobotCellView* m_view = nullptr;
    QString m_folder;
    QString m_meshesChecked; ///< the robot (id or file) whose meshes were last looked at
};

} // namespace geocover::gui
