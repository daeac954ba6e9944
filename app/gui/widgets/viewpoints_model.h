#pragma once

#include "document/project_data.h"

#include <QAbstractTableModel>
#include <QMetaType>
#include <QPointer>
#include <memory>
#include <optional>
#include <vector>

namespace geocover::document {
class Document;
}

namespace geocover::gui {

/// One viewpoint of the document: node `index` of saved set `set`, or of the current session's
/// preview when `set` is 0.
struct ViewpointKey {
    document::SetId set = document::SetId::None;
    int index = -1;
    bool operator==(const ViewpointKey&) const = default;
};

/// Every viewpoint of a Document as a table: first the current session's preview (while it has
/// a result, also a stale one), then each saved set's nodes in the document's order. Columns:
/// set name, grid i and j, the surface point X Y Z the camera looks at, the camera position
/// X Y Z and the surface normal Nx Ny Nz, in world coordinates (the document's placement
/// applied); the headers say which is which, their tooltips say more. Kept up to date from the document's signals with row
/// insertions and removals, so selections in views survive unrelated changes.
class ViewpointsModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column {
        SetColumn,
        IColumn,
        JColumn,
        XColumn,
        YColumn,
        ZColumn,
        CameraXColumn,
        CameraYColumn,
        CameraZColumn,
        NxColumn,
        NyColumn,
        NzColumn,
        ReachColumn, ///< the robot cell's answer (empty before a reachability check)
        ColumnCount
    };

    /// The document must outlive the model or be destroyed with it.
    explicit ViewpointsModel(document::Document* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    /// Display: formatted text; EditRole: the number (double, or int for i and j);
    /// DecorationRole on the set column: the set's colour.
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    /// The viewpoint shown in `row`; nullopt outside the table.
    std::optional<ViewpointKey> keyAt(int row) const;
    /// The row showing the viewpoint; -1 if it is not in the table.
    int rowOf(const ViewpointKey& key) const;
    /// The node of a row (panel coordinates, as stored); null outside the table.
    const planning::Node* nodeAt(int row) const;

private:
    /// The rows of one set (or of the preview, id 0), with the nodes they were built from:
    /// what the model shows is this snapshot, changed only between begin/end calls.
    struct Segment {
        document::SetId set = document::SetId::None;
        QString name;
        QColor colour;
        std::shared_ptr<const std::vector<planning::Node>> nodes;
        int size() const { return nodes ? static_cast<int>(nodes->size()) : 0; }
    };

    Segment previewSegment() const;
    Segment setSegment(document::SetId id) const;
    int firstRow(std::size_t segment) const;
    std::ptrdiff_t segmentIndex(document::SetId id) const;
    /// Replaces segment `at`: rows removed and inserted, or dataChanged when the count stays.
    void replaceSegment(std::size_t at, Segment segment);

    /// The Reach column: status text, status number, tooltip, colour.
    QVariant reachData(const ViewpointKey& key, int role) const;
    void rebuild();
    void refreshPreview();
    void onSetAdded(document::SetId id);
    void onSetRemoved(document::SetId id);
    void onSetChanged(document::SetId id);
    void onPlacementChanged();
    void onReachabilityChanged();

    QPointer<document::Document> m_document;
    std::vector<Segment> m_segments; ///< [0] is the preview (possibly empty), then the sets
    Eigen::Matrix4d m_placement = Eigen::Matrix4d::Identity(); ///< the document's, cached
};

} // namespace geocover::gui

Q_DECLARE_METATYPE(geocover::gui::ViewpointKey)
Q_DECLARE_METATYPE(std::optional<geocover::gui::ViewpointKey>)
