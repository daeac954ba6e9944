#pragma once

#include "document/project_data.h"

#include <QUndoCommand>

namespace geocover::document {

class Document;

/// Replaces one of the document's settings values (camera, planning settings, travel, export)
/// through the matching Document::apply... member.
template <class Value> class SetValueCommand : public QUndoCommand {
public:
    using Apply = void (Document::*)(const Value&);

    SetValueCommand(Document& document, Apply apply, Value before, Value after, const QString& text)
        : QUndoCommand(text)
        , m_document(document)
        , m_apply(apply)
        , m_before(std::move(before))
        , m_after(std::move(after)) {}

    void redo() override { (m_document.*m_apply)(m_after); }
    void undo() override { (m_document.*m_apply)(m_before); }

protected:
    const Value& before() const { return m_before; }
    const Value& after() const { return m_after; }
    /// A merged edit's new end value (see mergeWith in the subclasses that merge).
    void setAfter(Value after) { m_after = std::move(after); }

private:
    Document& m_document;
    Apply m_apply;
    Value m_before, m_after;
};

using SetCameraCommand = SetValueCommand<planning::CameraModel>;
using SetPlanningSettingsCommand = SetValueCommand<PlanningSettings>;
using SetTravelSettingsCommand = SetValueCommand<TravelSettings>;
using SetExportSettingsCommand = SetValueCommand<ExportSettings>;

} // namespace geocover::document
