#pragma once

#include "widgets/viewpoints_model.h"

#include <QTableView>
#include <optional>

namespace geocover::gui {

/// The viewpoint table (for a dock): a ViewpointsModel over the document, not sortable (rows
/// stay in planning order), whole rows, one at a time. Reports the user's selection and
/// follows selections made elsewhere (the viewport) without echoing them back.
class ViewpointsView : public QTableView {
    Q_OBJECT

public:
    /// Makes its own model over `document`.
    explicit ViewpointsView(document::Document* document, QWidget* parent = nullptr);

    ViewpointsModel* viewpointsModel() const { return m_model; }
    /// The selected viewpoint; nullopt when none.
    std::optional<ViewpointKey> selectedViewpoint() const;

public slots:
    /// Selects and scrolls to the viewpoint (nullopt or one not in the table: clears the
    /// selection) without emitting viewpointSelected.
    void selectViewpoint(std::optional<geocover::gui::ViewpointKey> key);

signals:
    /// The selected viewpoint changed other than through selectViewpoint(): the user picked a
    /// row, or the selected row went away (nullopt).
    void viewpointSelected(std::optional<geocover::gui::ViewpointKey> key);

protected:
    /// QAbstractItemView moves a single selection to a neighbour when its row goes away; here
    /// the selection is cleared instead (a set deleted is no reason to pick another viewpoint).
    void rowsAboutToBeRemoved(const QModelIndex& parent, int start, int end) override;

private:
    void selectionMaybeChanged();

    ViewpointsModel* m_model;
    std::optional<ViewpointKey> m_reported; ///< the last selection reported or set
    bool m_selecting = false;
};

} // namespace geocover::gui
