#include "viewpoints_view.h"

#include <QHeaderView>
#include <QItemSelectionModel>

namespace geocover::gui {

ViewpointsView::ViewpointsView(document::Document* document, QWidget* parent)
    : QTableView(parent)
    , m_model(new ViewpointsModel(document, this)) {
    setModel(m_model);
    setSortingEnabled(false);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setAlternatingRowColors(true);
    setWordWrap(false);
    verticalHeader()->setVisible(false);
    verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    // Columns as wide as their content (headers included), not Nz stretched over half the
    // dock; the user can still drag them. Sized again when rows come or go.
    horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    horizontalHeader()->setStretchLastSection(false);
    horizontalHeader()->setResizeContentsPrecision(200); // the first rows are representative
    const auto fit = [this] { resizeColumnsToContents(); };
    connect(m_model, &QAbstractItemModel::rowsInserted, this, fit);
    connect(m_model, &QAbstractItemModel::modelReset, this, fit);
    connect(m_model, &QAbstractItemModel::dataChanged, this, fit);
    fit();
    connect(selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &ViewpointsView::selectionMaybeChanged);
    // Removing or resetting rows can drop the selection without selectionChanged (reset).
    connect(m_model, &QAbstractItemModel::rowsRemoved, this,
            &ViewpointsView::selectionMaybeChanged);
    connect(m_model, &QAbstractItemModel::modelReset, this, &ViewpointsView::selectionMaybeChanged);
}

std::optional<ViewpointKey> ViewpointsView::selectedViewpoint() const {
    const QModelIndexList rows = selectionModel()->selectedRows();
    if (rows.isEmpty())
        return std::nullopt;
    return m_model->keyAt(rows.front().row());
}

void ViewpointsView::selectViewpoint(std::optional<ViewpointKey> key) {
    const int row = key ? m_model->rowOf(*key) : -1;
    m_selecting = true;
    if (row < 0) {
        selectionModel()->clear();
    } else {
        const QModelIndex index = m_model->index(row, 0);
        selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect |
                                                     QItemSelectionModel::Rows);
        scrollTo(index);
    }
    m_selecting = false;
    m_reported = selectedViewpoint();
}

void ViewpointsView::rowsAboutToBeRemoved(const QModelIndex& parent, int start, int end) {
    const int current = currentIndex().row();
    if (current >= start && current <= end)
        selectionModel()->clear();
    QTableView::rowsAboutToBeRemoved(parent, start, end);
}

void ViewpointsView::selectionMaybeChanged() {
    if (m_selecting)
        return;
    const std::optional<ViewpointKey> now = selectedViewpoint();
    if (now == m_reported)
        return;
    m_reported = now;
    emit viewpointSelected(now);
}

} // namespace geocover::gui
