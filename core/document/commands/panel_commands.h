#pragma once

#include "document/project_data.h"

#include <QUndoCommand>

namespace geocover::document {

class Document;

/// Imports or replaces the panel: the panel, its placement and outer side, the sessions'
/// start points moved onto the new mesh, the saved sets as they are on it (re-projected or
/// gone) and the travel settings (a plan of changed sets dropped).
class ImportPanelCommand : public QUndoCommand {
public:
    ImportPanelCommand(Document& document, PanelData panel, const Eigen::Matrix4d& placement,
                       bool outerSideFlipped, std::vector<StartSession> relocatedSessions,
                       std::vector<SavedSet> sets, TravelSettings travel, const QString& text);
    void redo() override;
    void undo() override;

private:
    struct State {
        PanelData panel;
        Eigen::Matrix4d placement;
        bool outerSideFlipped;
        std::vector<StartSession> sessions;
        std::vector<SavedSet> sets;
        TravelSettings travel;
    };
    void apply(const State& state);

    Document& m_document;
    State m_before, m_after;
};

/// Moves the panel in the world (a new placement transform).
class SetPlacementCommand : public QUndoCommand {
public:
    SetPlacementCommand(Document& document, const Eigen::Matrix4d& placement);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    Eigen::Matrix4d m_before, m_after;
};

/// Chooses which side of the panel is inspected.
class SetOuterSideCommand : public QUndoCommand {
public:
    SetOuterSideCommand(Document& document, bool flipped);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    bool m_after;
};

} // namespace geocover::document
