#include "gui/playback_view.h"

#include "document/cell_simulation.h"
#include "document/document.h"
#include "gui/robot_cell_view.h"
#include "widgets/travel_dock.h"

namespace geocover::gui {

PlaybackView::PlaybackView(document::Document& document, TravelDock& dock, RobotCellView& robot,
                           QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_dock(dock)
    , m_robot(robot) {
    connect(&dock, &TravelDock::playbackChanged, this, &PlaybackView::update);
}

std::optional<ViewpointKey> PlaybackView::stopKey(int stop) const {
    const auto& shown = m_dock.shown();
    if (!shown || stop < 0 || static_cast<std::size_t>(stop) >= shown->stops.size())
        return std::nullopt;
    const planning::TravelStop& s = shown->stops[static_cast<std::size_t>(stop)];
    // TravelStop::set counts the visible sets in order (the travel path plans those).
    int visible = -1;
    for (const document::SavedSet& set : m_document.sets()) {
        if (!set.visible || ++visible != s.set)
            continue;
        for (std::size_t n = 0; n < set.nodes->nodes.size(); ++n)
            if (set.nodes->nodes[n].index == s.index)
                return ViewpointKey{set.id, static_cast<int>(n)};
        return std::nullopt;
    }
    return std::nullopt;
}

void PlaybackView::update() {
    const std::optional<motion::PlaybackState> state = m_dock.playbackState();
    if (!state) {
        if (m_active)
            m_robot.setPlaybackPose(std::nullopt);
        m_active = false;
    } else {
        m_active = true;
        m_robot.setPlaybackPose(RobotCellView::PlaybackPose{
            state->joints, state->colliding ? state->collidingLink : std::string()});
    }
    std::optional<ViewpointKey> reached;
    if (state && state->move >= 0)
        reached = stopKey(m_dock.shown()->result.moves[std::size_t(state->move)].to);
    if (reached != m_reached) {
        m_reached = reached;
        emit viewpointReached(reached);
    }
}

} // namespace geocover::gui
