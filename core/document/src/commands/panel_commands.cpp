#include "document/commands/panel_commands.h"

#include "document/document.h"

namespace geocover::document {

ImportPanelCommand::ImportPanelCommand(Document& document, PanelData panel,
                                       const Eigen::Matrix4d& placement, bool outerSideFlipped,
                                       std::vector<StartSession> relocatedSessions,
                                       std::vector<SavedSet> sets, TravelSettings travel,
                                       const QString& text)
    : QUndoCommand(text)
    , m_document(document)
    , m_before{document.panel(),    document.placement(), document.outerSideFlipped(),
               document.sessions(), document.sets(),      document.travelSettings()}
    , m_after{std::move(panel),        placement,       outerSideFlipped,
              std::move(relocatedSessions), std::move(sets), std::move(travel)} {}

void ImportPanelCommand::apply(const State& state) {
    m_document.applyPlacement(state.placement);
    m_document.applyOuterSide(state.outerSideFlipped);
    // The sets before the panel: the panel change then redraws every set once, on the new mesh.
    m_document.applySets(state.sets);
    m_document.applyPanel(state.panel, state.sessions);
    if (!(state.travel == m_document.travelSettings()))
        m_document.applyTravelSettings(state.travel);
}

void ImportPanelCommand::redo() {
    apply(m_after);
}
void ImportPanelCommand::undo() {
    apply(m_before);
}

SetPlacementCommand::SetPlacementCommand(Document& document, const Eigen::Matrix4d& placement)
    : QUndoCommand(QObject::tr("Move panel"))
    , m_document(document)
    , m_before(document.placement())
    , m_after(placement) {}

void SetPlacementCommand::redo() {
    m_document.applyPlacement(m_after);
}
void SetPlacementCommand::undo() {
    m_document.applyPlacement(m_before);
}

SetOuterSideCommand::SetOuterSideCommand(Document& document, bool flipped)
    : QUndoCommand(QObject::tr("Flip inspected side"))
    , m_document(document)
    , m_after(flipped) {}

void SetOuterSideCommand::redo() {
    m_document.applyOuterSide(m_after);
}
void SetOuterSideCommand::undo() {
    m_document.applyOuterSide(!m_after);
}

} // namespace geocover::document
