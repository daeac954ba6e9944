#include "document/commands/set_commands.h"

#include "document/document.h"

namespace geocover::document {

AddSetCommand::AddSetCommand(Document& document, SavedSet set, QUndoCommand* parent,
                             SessionId savedPreviewOf)
    : QUndoCommand(QObject::tr("Save set \"%1\"").arg(set.name), parent)
    , m_document(document)
    , m_set(std::move(set))
    , m_savedPreviewOf(savedPreviewOf) {}

void AddSetCommand::redo() {
    m_document.applyInsertSet(m_document.sets().size(), m_set);
    if (m_savedPreviewOf != SessionId::None)
        m_document.applyPreviewSaved(m_savedPreviewOf, true);
}
void AddSetCommand::undo() {
    m_document.applyRemoveSet(m_set.id);
    if (m_savedPreviewOf != SessionId::None)
        m_document.applyPreviewSaved(m_savedPreviewOf, false);
}

RemoveSetCommand::RemoveSetCommand(Document& document, SetId id, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Delete set \"%1\"").arg(document.set(id)->name), parent)
    , m_document(document) {
    m_set.id = id;
}

void RemoveSetCommand::redo() {
    // Captured now, not at construction: in a clear, each removal sees the sets before it gone.
    m_set = *m_document.set(m_set.id);
    m_index = static_cast<std::size_t>(m_document.setIndex(m_set.id));
    m_document.applyRemoveSet(m_set.id);
}

void RemoveSetCommand::undo() {
    m_document.applyInsertSet(m_index, m_set);
}

EditSetCommand::EditSetCommand(Document& document, SavedSet before, SavedSet after,
                               const QString& text)
    : QUndoCommand(text)
    , m_document(document)
    , m_before(std::move(before))
    , m_after(std::move(after)) {}

void EditSetCommand::redo() {
    m_document.applySet(m_after);
}
void EditSetCommand::undo() {
    m_document.applySet(m_before);
}

} // namespace geocover::document
