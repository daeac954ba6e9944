#pragma once

#include "document/project_data.h"
#include "viewport/view_types.h"
#include "widgets/viewpoints_model.h"

#include <QObject>
#include <QUuid>
#include <map>
#include <optional>

namespace geocover::document {
class Document;
}
namespace geocover::planning {
struct CoverageResult;
}
namespace geocover::viewport {
class Viewport;
}

namespace geocover::gui {

/// Keeps the viewport's view objects in step with the document (FreeCAD's ViewProviders): one
/// view per saved set, the current session's start frame and preview, the travel path and the
/// coverage heat map, each rebuilt from the document's fine-grained signals. The viewport never
/// sees the document and owns none of its data.
///
/// Everything is drawn in the panel frame (the frame the mesh, start points and nodes are kept
/// in); the travel path, which the planner makes in the world frame, is moved back into it.
class DocumentBinder : public QObject {
    Q_OBJECT
public:
    DocumentBinder(document::Document& document, viewport::Viewport& viewport,
                   QObject* parent = nullptr);

    /// Length of each geodesic preview line at the start point (paper §2.2).
    void setPreviewLineLength(double mm);
    double previewLineLength() const { return m_lineLengthMm; }

    /// true: every saved set in the paper's yellow (§2.5); false (default): each in its own
    /// colour, as the Project tree and the Viewpoints table show it.
    void setPaperYellowSets(bool on);
    bool paperYellowSets() const { return m_paperYellow; }

    /// Shows a coverage evaluation as the heat map (one colour per face); nullptr clears it.
    void showCoverage(const planning::CoverageResult* coverage);

    /// Translation between the viewport's references and the document's viewpoint keys.
    std::optional<viewport::ViewpointRef> refFor(const ViewpointKey& address) const;
    std::optional<ViewpointKey> keyFor(const viewport::ViewpointRef& ref) const;

    /// Everything again from scratch (after documentReset, or on demand).
    void rebuild();

private:
    void updatePanel();
    void updateStartFrame();
    void updatePreview();
    void updateSet(document::SetId id);
    /// A changed set: redrawn only when its nodes changed (not for a rename or visibility).
    void setChanged(document::SetId id);
    void removeSet(document::SetId id);
    void updateTravelPath();
    bool isCurrent(document::SessionId sessionId) const;
    std::optional<QColor> drawnColour(const document::SavedSet& set) const;

    document::Document& m_document;
    viewport::Viewport& m_viewport;
    std::map<document::SetId, QUuid> m_setViews;
    std::map<document::SetId, const void*> m_drawnNodes; ///< the SetNodes each view was made of
    std::map<document::SetId, QColor> m_drawnColours;     ///< the colour each view was drawn in
    /// The preview result that was just saved as a set: not drawn again in green on top of its
    /// yellow copy while the preview is recomputed.
    const void* m_savedResult = nullptr;
    double m_lineLengthMm = 200.0;
    bool m_paperYellow = false;
};

} // namespace geocover::gui
