#pragma once

#include "document/project_data.h"

#include <QUndoCommand>

namespace geocover::document {

class Document;

/// Adds a saved set at the end (a saved preview, or one set of automatic coverage). With
/// `savedPreviewOf`, the set is that session's preview: the preview is marked saved (empty)
/// while the set exists, and shown again when the save is undone.
class AddSetCommand : public QUndoCommand {
public:
    AddSetCommand(Document& document, SavedSet set, QUndoCommand* parent = nullptr,
                  SessionId savedPreviewOf = SessionId::None);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    SavedSet m_set;
    SessionId m_savedPreviewOf;
};

/// Deletes a saved set; as a child of a parent command it is one of several (clear).
class RemoveSetCommand : public QUndoCommand {
public:
    RemoveSetCommand(Document& document, SetId id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    SavedSet m_set;
    std::size_t m_index = 0;
};

/// Renames, recolours, hides or shows a set: the set before and after (nodes are shared).
class EditSetCommand : public QUndoCommand {
public:
    EditSetCommand(Document& document, SavedSet before, SavedSet after, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    SavedSet m_before, m_after;
};

} // namespace geocover::document
