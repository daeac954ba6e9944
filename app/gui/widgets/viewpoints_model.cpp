#include "viewpoints_model.h"

#include "document/cell_reachability.h"
#include "document/document.h"
#include "document/placement.h"
#include "widgets/reach_text.h"

#include <QLocale>

namespace geocover::gui {

namespace {

/// The node vector inside `owner`, sharing its ownership (the nodes are immutable snapshots).
template <class Owner>
std::shared_ptr<const std::vector<planning::Node>> nodesOf(const std::shared_ptr<Owner>& owner) {
    if (!owner)
        return {};
    return {owner, &owner->nodes};
}

} // namespace

ViewpointsModel::ViewpointsModel(document::Document* document, QObject* parent)
    : QAbstractTableModel(parent)
    , m_document(document) {
    using document::Document;
    rebuild();
    if (!document)
        return;
    connect(document, &Document::documentReset, this, [this] {
        beginResetModel();
        rebuild();
        endResetModel();
    });
    connect(document, &Document::setAdded, this, &ViewpointsModel::onSetAdded);
    connect(document, &Document::setRemoved, this, &ViewpointsModel::onSetRemoved);
    connect(document, &Document::setChanged, this, &ViewpointsModel::onSetChanged);
    connect(document, &Document::previewStateChanged, this, &ViewpointsModel::refreshPreview);
    connect(document, &Document::previewReady, this, &ViewpointsModel::refreshPreview);
    connect(document, &Document::currentSessionChanged, this, &ViewpointsModel::refreshPreview);
    connect(document, &Document::placementChanged, this, &ViewpointsModel::onPlacementChanged);
    connect(document, &Document::reachabilityChanged, this,
            &ViewpointsModel::onReachabilityChanged);
    connect(document, &QObject::destroyed, this, [this] {
        beginResetModel();
        m_segments.assign(1, Segment{});
        endResetModel();
    });
}

int ViewpointsModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid())
        return 0;
    int rows = 0;
    for (const Segment& s : m_segments)
        rows += s.size();
    return rows;
}

int ViewpointsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ViewpointsModel::data(const QModelIndex& index, int role) const {
    const std::optional<ViewpointKey> key = keyAt(index.row());
    if (!key || index.column() < 0 || index.column() >= ColumnCount)
        return {};
    const Segment& segment = m_segments[static_cast<std::size_t>(segmentIndex(key->set))];
    const planning::Node& node = (*segment.nodes)[static_cast<std::size_t>(key->index)];
    const int column = index.column();
    if (column == ReachColumn)
        return reachData(*key, role);
    if (role == Qt::TextAlignmentRole)
        return column == SetColumn ? QVariant() : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::DecorationRole)
        return column == SetColumn && segment.colour.isValid() ? QVariant(segment.colour)
                                                               : QVariant();
    if (role != Qt::DisplayRole && role != Qt::EditRole && role != Qt::ToolTipRole)
        return {};
    const bool text = role != Qt::EditRole;
    if (column == SetColumn)
        return segment.name;
    if (column == IColumn || column == JColumn) {
        const int grid = column == IColumn ? node.index.i : node.index.j;
        return text ? QVariant(QLocale().toString(grid)) : QVariant(grid);
    }
    const bool point = column <= ZColumn;
    const bool camera = column >= CameraXColumn && column <= CameraZColumn;
    const geometry::Vec3 world =
        point    ? document::placePoint(m_placement, node.position)
        : camera ? document::placePoint(m_placement, node.viewpoint.position)
                 : document::placeDirection(m_placement, node.normal);
    const int axis = point ? column - XColumn : camera ? column - CameraXColumn : column - NxColumn;
    const bool position = point || camera;
    const double value = world[axis];
    return text ? QVariant(QLocale().toString(value, 'f', position ? 1 : 3)) : QVariant(value);
}

QVariant ViewpointsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || (role != Qt::DisplayRole && role != Qt::ToolTipRole))
        return QAbstractTableModel::headerData(section, orientation, role);
    if (role == Qt::ToolTipRole) {
        if (section >= XColumn && section <= ZColumn)
            return tr("The point on the panel the camera looks at (world frame, mm)");
        if (section >= CameraXColumn && section <= CameraZColumn)
            return tr("Where the camera stands: the point plus the stand-off along the normal "
                      "(world frame, mm) — what the robot program moves to");
        if (section >= NxColumn && section <= NzColumn)
            return tr("The panel's outward normal at the point (world frame)");
        if (section == IColumn || section == JColumn)
            return tr("Grid position from the set's start node (0, 0)");
        if (section == ReachColumn)
            return tr("Whether the cell's robot reaches the viewpoint, or why not (Robot dock, "
                      "Check Reachability)");
        return {};
    }
    switch (section) {
    case SetColumn:
        return tr("Set");
    case IColumn:
        return tr("i");
    case JColumn:
        return tr("j");
    case XColumn:
        return tr("Point X (mm)");
    case YColumn:
        return tr("Point Y (mm)");
    case ZColumn:
        return tr("Point Z (mm)");
    case CameraXColumn:
        return tr("Camera X (mm)");
    case CameraYColumn:
        return tr("Camera Y (mm)");
    case CameraZColumn:
        return tr("Camera Z (mm)");
    case NxColumn:
        return tr("Nx");
    case NyColumn:
        return tr("Ny");
    case NzColumn:
        return tr("Nz");
    case ReachColumn:
        return tr("Reach");
    default:
        return {};
    }
}

std::optional<ViewpointKey> ViewpointsModel::keyAt(int row) const {
    if (row < 0)
        return std::nullopt;
    for (const Segment& s : m_segments) {
        if (row < s.size())
            return ViewpointKey{s.set, row};
        row -= s.size();
    }
    return std::nullopt;
}

int ViewpointsModel::rowOf(const ViewpointKey& key) const {
    const std::ptrdiff_t at = segmentIndex(key.set);
    if (at < 0 || key.index < 0 || key.index >= m_segments[std::size_t(at)].size())
        return -1;
    return firstRow(std::size_t(at)) + key.index;
}

const planning::Node* ViewpointsModel::nodeAt(int row) const {
    const std::optional<ViewpointKey> key = keyAt(row);
    if (!key)
        return nullptr;
    return &(*m_segments[std::size_t(segmentIndex(key->set))].nodes)[std::size_t(key->index)];
}

ViewpointsModel::Segment ViewpointsModel::previewSegment() const {
    Segment segment;
    segment.name = tr("Preview");
    if (!m_document || m_document->currentSession() == document::SessionId::None)
        return segment;
    segment.nodes = nodesOf(m_document->preview(m_document->currentSession()).result);
    return segment;
}

ViewpointsModel::Segment ViewpointsModel::setSegment(document::SetId id) const {
    Segment segment;
    segment.set = id;
    if (const document::SavedSet* set = m_document ? m_document->set(id) : nullptr) {
        segment.name = set->name;
        segment.colour = set->colour;
        segment.nodes = nodesOf(set->nodes);
    }
    return segment;
}

int ViewpointsModel::firstRow(std::size_t segment) const {
    int row = 0;
    for (std::size_t s = 0; s < segment; ++s)
        row += m_segments[s].size();
    return row;
}

std::ptrdiff_t ViewpointsModel::segmentIndex(document::SetId id) const {
    for (std::size_t s = 0; s < m_segments.size(); ++s)
        if (m_segments[s].set == id)
            return std::ptrdiff_t(s);
    return -1;
}

void ViewpointsModel::replaceSegment(std::size_t at, Segment segment) {
    const int first = firstRow(at);
    const int before = m_segments[at].size();
    const int after = segment.size();
    if (before == after) {
        m_segments[at] = std::move(segment);
        if (after > 0)
            emit dataChanged(index(first, 0), index(first + after - 1, ColumnCount - 1));
        return;
    }
    if (before > 0) {
        beginRemoveRows({}, first, first + before - 1);
        m_segments[at].nodes.reset();
        endRemoveRows();
    }
    if (after > 0)
        beginInsertRows({}, first, first + after - 1);
    m_segments[at] = std::move(segment);
    if (after > 0)
        endInsertRows();
}

void ViewpointsModel::rebuild() {
    m_segments.assign(1, previewSegment());
    if (!m_document)
        return;
    m_placement = m_document->placement();
    for (const document::SavedSet& set : m_document->sets())
        m_segments.push_back(setSegment(set.id));
}

void ViewpointsModel::refreshPreview() {
    Segment segment = previewSegment();
    if (segment.nodes == m_segments.front().nodes)
        return;
    replaceSegment(0, std::move(segment));
}

void ViewpointsModel::onSetAdded(document::SetId id) {
    if (!m_document || segmentIndex(id) >= 0)
        return;
    // Every other set is cached in the document's order, so the new one goes where the
    // document put it.
    const std::ptrdiff_t documentIndex = m_document->setIndex(id);
    if (documentIndex < 0)
        return;
    const std::size_t at = std::min(m_segments.size(), std::size_t(documentIndex) + 1);
    Segment segment = setSegment(id);
    const int first = firstRow(at);
    const int count = segment.size();
    if (count > 0)
        beginInsertRows({}, first, first + count - 1);
    m_segments.insert(m_segments.begin() + std::ptrdiff_t(at), std::move(segment));
    if (count > 0)
        endInsertRows();
}

void ViewpointsModel::onSetRemoved(document::SetId id) {
    const std::ptrdiff_t at = segmentIndex(id);
    if (at <= 0) // 0 is the preview, never a set
        return;
    const int first = firstRow(std::size_t(at));
    const int count = m_segments[std::size_t(at)].size();
    if (count > 0)
        beginRemoveRows({}, first, first + count - 1);
    m_segments.erase(m_segments.begin() + at);
    if (count > 0)
        endRemoveRows();
}

void ViewpointsModel::onSetChanged(document::SetId id) {
    const std::ptrdiff_t at = segmentIndex(id);
    if (at <= 0) {
        onSetAdded(id);
        return;
    }
    replaceSegment(std::size_t(at), setSegment(id));
}

QVariant ViewpointsModel::reachData(const ViewpointKey& key, int role) const {
    const auto reach = m_document ? m_document->reachability() : nullptr;
    const bool saved = key.set != document::SetId{}; // the preview is never checked
    const robot::ViewpointReach* r =
        reach && saved ? reach->find(key.set, std::size_t(key.index)) : nullptr;
    if (!r)
        return {};
    switch (role) {
    case Qt::DisplayRole:
        return ReachText::status(r->status);
    case Qt::EditRole:
        return static_cast<int>(r->status);
    case Qt::ToolTipRole:
        return ReachText::toolTip(*reach->robot.model, *r);
    case Qt::ForegroundRole:
        return ReachText::colour(r->status);
    default:
        return {};
    }
}

void ViewpointsModel::onReachabilityChanged() {
    const int rows = rowCount();
    if (rows > 0)
        emit dataChanged(index(0, ReachColumn), index(rows - 1, ReachColumn));
}

void ViewpointsModel::onPlacementChanged() {
    if (!m_document)
        return;
    m_placement = m_document->placement();
    const int rows = rowCount();
    if (rows > 0)
        emit dataChanged(index(0, XColumn), index(rows - 1, NzColumn));
}

} // namespace geocover::gui
