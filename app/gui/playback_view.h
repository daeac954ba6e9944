#pragma once

#include "widgets/viewpoints_model.h"

#include <QObject>
#include <optional>

namespace geocover::document {
class Document;
}

namespace geocover::gui {

class RobotCellView;
class TravelDock;

/// Shows the Travel dock's playback in the viewport (docs/motion.md, "Playback"): the robot
/// posed at the timeline's time with the link at fault red and the camera body, and the
/// viewpoint the program is heading for or dwelling at (its frustum and footprint, through
/// viewpointReached) — FreeCAD's Gui side of the simulation.
class PlaybackView : public QObject {
    Q_OBJECT

public:
    PlaybackView(document::Document& document, TravelDock& dock, RobotCellView& robot,
                 QObject* parent = nullptr);

    /// The saved viewpoint of travel stop `stop` of the simulation shown, as the table keys it.
    std::optional<ViewpointKey> stopKey(int stop) const;

signals:
    /// The viewpoint being approached or dwelt at changed (nullopt: home, or no playback).
    void viewpointReached(std::optional<geocover::gui::ViewpointKey> key);

private:
    void update();

    document::Document& m_document;
    TravelDock& m_dock;
    RobotCellView& m_robot;
    std::optional<ViewpointKey> m_reached;
    bool m_active = false;
};

} // namespace geocover::gui
