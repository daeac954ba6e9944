#include "project_tree.h"

#include "document/document.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"

#include <QColorDialog>
#include <QContextMenuEvent>
#include <QFileInfo>
#include <QHeaderView>
#include <QJsonArray>
#include <QLocale>
#include <QMenu>
#include <QPainter>
#include <QPixmap>

namespace geocover::gui {

namespace {

using Kind = ProjectTree::ItemKind;

/// Counts ProjectTree::m_updating up and down (the tree's own edits raise itemChanged too).
class UpdateGuard {
public:
    explicit UpdateGuard(int& counter)
        : m_counter(counter) {
        ++m_counter;
    }
    ~UpdateGuard() { --m_counter; }
    UpdateGuard(const UpdateGuard&) = delete;
    UpdateGuard& operator=(const UpdateGuard&) = delete;

private:
    int& m_counter;
};

QTreeWidgetItem* makeItem(Kind kind, int id, const QString& label, const QString& detail = {}) {
    auto* item = new QTreeWidgetItem;
    item->setData(0, ProjectTree::kKindRole, static_cast<int>(kind));
    item->setData(0, ProjectTree::kIdRole, id);
    item->setText(0, label);
    item->setText(1, detail);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

Kind kindOf(const QTreeWidgetItem* item) {
    return item ? static_cast<Kind>(item->data(0, ProjectTree::kKindRole).toInt()) : Kind::Group;
}

QIcon colourSwatch(const QColor& colour) {
    QPixmap pixmap(12, 12);
    pixmap.fill(colour.isValid() ? colour : QColor(Qt::gray));
    QPainter painter(&pixmap);
    painter.setPen(QColor(0, 0, 0, 96));
    painter.drawRect(0, 0, 11, 11);
    return QIcon(pixmap);
}

QTreeWidgetItem* childWithId(const QTreeWidgetItem* group, int id) {
    for (int i = 0; i < group->childCount(); ++i)
        if (group->child(i)->data(0, ProjectTree::kIdRole).toInt() == id)
            return group->child(i);
    return nullptr;
}

void replaceInfoChildren(QTreeWidgetItem* group, const QList<QPair<QString, QString>>& rows) {
    qDeleteAll(group->takeChildren());
    for (const auto& [label, detail] : rows)
        group->addChild(makeItem(Kind::Info, 0, label, detail));
}

QString number(double value, int decimals) {
    return QLocale().toString(value, 'f', decimals);
}

} // namespace

ProjectTree::ProjectTree(document::Document* document, QWidget* parent)
    : QTreeWidget(parent)
    , m_document(document)
    , m_panel(makeItem(Kind::Group, 0, tr("Panel")))
    , m_sessions(makeItem(Kind::Group, 0, tr("Sessions")))
    , m_sets(makeItem(Kind::Group, 0, tr("Saved sets")))
    , m_travel(makeItem(Kind::Group, 0, tr("Travel plan")))
    , m_chooseColour([](QWidget* dialogParent, const QColor& current) {
        return QColorDialog::getColor(current, dialogParent, ProjectTree::tr("Set Colour"));
    }) {
    setColumnCount(2);
    setHeaderHidden(true);
    // Both columns as wide as their text: a narrow dock scrolls sideways instead of cutting a
    // value ("11,818 mm" must never show as "11,8…" and read as metres); every value also has
    // its full text as a tooltip.
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    header()->setStretchLastSection(false);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setTextElideMode(Qt::ElideNone);
    setMinimumWidth(220);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::EditKeyPressed); // F2; a click must not start a rename
    addTopLevelItems({m_panel, m_sessions, m_sets, m_travel});
    for (QTreeWidgetItem* group : {m_panel, m_sessions, m_sets, m_travel}) {
        QFont bold = group->font(0);
        bold.setBold(true);
        group->setFont(0, bold);
    }

    connect(this, &QTreeWidget::itemChanged, this, &ProjectTree::onItemChanged);
    connect(this, &QTreeWidget::itemActivated, this,
            [this](QTreeWidgetItem* item) { onItemActivated(item); });
    connect(this, &QTreeWidget::currentItemChanged, this,
            [this](QTreeWidgetItem* current) { onCurrentItemChanged(current); });

    using document::Document;
    if (document) {
        connect(document, &Document::documentReset, this, &ProjectTree::rebuild);
        connect(document, &Document::panelChanged, this, &ProjectTree::updatePanel);
        connect(document, &Document::placementChanged, this, [this] {
            for (const document::StartSession& s : m_document->sessions())
                updateSession(s.id);
        });
        connect(document, &Document::sessionAdded, this, &ProjectTree::insertSession);
        connect(document, &Document::sessionRemoved, this,
                [this](document::SessionId id) { removeItem(sessionItem(id)); });
        connect(document, &Document::sessionChanged, this, &ProjectTree::updateSession);
        connect(document, &Document::currentSessionChanged, this,
                &ProjectTree::updateCurrentSession);
        connect(document, &Document::setAdded, this, &ProjectTree::insertSet);
        connect(document, &Document::setRemoved, this,
                [this](document::SetId id) { removeItem(setItem(id)); });
        connect(document, &Document::setChanged, this, &ProjectTree::updateSet);
        connect(document, &Document::travelSettingsChanged, this, &ProjectTree::updateTravel);
        connect(document, &QObject::destroyed, this, &ProjectTree::rebuild);
    }
    rebuild();
    expandAll();
}

QTreeWidgetItem* ProjectTree::sessionItem(document::SessionId id) const {
    return id == document::SessionId::None ? nullptr : childWithId(m_sessions, idValue(id));
}

QTreeWidgetItem* ProjectTree::setItem(document::SetId id) const {
    return id == document::SetId::None ? nullptr : childWithId(m_sets, idValue(id));
}

document::SetId ProjectTree::setOf(const QTreeWidgetItem* item) {
    return document::SetId{kindOf(item) == Kind::Set ? item->data(0, kIdRole).toInt() : 0};
}

document::SessionId ProjectTree::sessionOf(const QTreeWidgetItem* item) {
    return document::SessionId{kindOf(item) == Kind::Session ? item->data(0, kIdRole).toInt() : 0};
}

QMenu* ProjectTree::contextMenuFor(QTreeWidgetItem* item, QWidget* parent) {
    const document::SetId id = setOf(item);
    if (id == document::SetId::None || !m_document)
        return nullptr;
    auto* menu = new QMenu(parent);
    QAction* rename = menu->addAction(tr("Rename…"));
    rename->setObjectName(QStringLiteral("renameSet"));
    connect(rename, &QAction::triggered, this, [this, id] {
        if (QTreeWidgetItem* target = setItem(id)) {
            setCurrentItem(target);
            editItem(target, 0);
        }
    });
    QAction* colour = menu->addAction(tr("Colour…"));
    colour->setObjectName(QStringLiteral("recolourSet"));
    connect(colour, &QAction::triggered, this, [this, id] {
        const document::SavedSet* set = m_document ? m_document->set(id) : nullptr;
        if (!set)
            return;
        const QColor chosen = m_chooseColour(this, set->colour);
        if (chosen.isValid() && m_document && m_document->set(id))
            m_document->recolourSet(id, chosen); // undoable: "Recolour set"
    });
    QAction* remove = menu->addAction(tr("Delete"));
    remove->setObjectName(QStringLiteral("deleteSet"));
    connect(remove, &QAction::triggered, this, [this, id] {
        if (m_document && m_document->set(id))
            m_document->deleteSet(id);
    });
    return menu;
}

void ProjectTree::selectSet(document::SetId setId) {
    {
        const UpdateGuard guard(m_updating);
        setCurrentItem(setItem(setId));
    }
    m_selected = setOf(currentItem());
}

void ProjectTree::contextMenuEvent(QContextMenuEvent* event) {
    // Mouse events arrive in viewport coordinates; the menu key means the current item.
    QTreeWidgetItem* item =
        event->reason() == QContextMenuEvent::Keyboard ? currentItem() : itemAt(event->pos());
    QMenu* menu = contextMenuFor(item, this);
    if (!menu)
        return;
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(event->globalPos());
}

void ProjectTree::rebuild() {
    {
        const UpdateGuard guard(m_updating);
        qDeleteAll(m_sessions->takeChildren());
        qDeleteAll(m_sets->takeChildren());
        updatePanel();
        updateTravel();
        if (m_document) {
            for (const document::StartSession& s : m_document->sessions())
                insertSession(s.id);
            for (const document::SavedSet& s : m_document->sets())
                insertSet(s.id);
        }
    }
    onCurrentItemChanged(currentItem());
}

void ProjectTree::updatePanel() {
    const UpdateGuard guard(m_updating);
    if (!m_document || !m_document->hasPanel()) {
        m_panel->setText(1, tr("none"));
        m_panel->setToolTip(1, QString());
        replaceInfoChildren(m_panel, {});
        return;
    }
    const document::PanelData& panel = m_document->panel();
    const QString file = QFileInfo(panel.sourcePath).fileName();
    m_panel->setText(1, file);
    m_panel->setToolTip(1, panel.sourcePath);
    const auto triangles = static_cast<qlonglong>(panel.mesh->faceCount());
    replaceInfoChildren(m_panel, {{tr("File"), file},
                                  {tr("Triangles"), QLocale().toString(triangles)},
                                  {tr("Units"), panel.units}});
    m_panel->child(0)->setToolTip(1, panel.sourcePath);
}

void ProjectTree::updateTravel() {
    const UpdateGuard guard(m_updating);
    if (!m_document) {
        m_travel->setText(1, QString());
        replaceInfoChildren(m_travel, {});
        return;
    }
    const document::TravelSettings& travel = m_document->travelSettings();
    m_travel->setText(1, travel.plannerId);
    QList<QPair<QString, QString>> rows{{tr("Planner"), travel.plannerId}};
    const QJsonObject& result = travel.result;
    const auto field = [&](const char* key) { return result.value(QLatin1String(key)); };
    if (result.isEmpty()) {
        rows.append({tr("Points"), tr("not planned")});
    } else {
        const int points = result.contains(QLatin1String("order"))
                               ? static_cast<int>(field("order").toArray().size())
                               : field("viewpoints").toInt();
        rows.append({tr("Points"), QLocale().toString(points)});
        if (result.contains(QLatin1String("length_mm")))
            rows.append({tr("Length"), tr("%1 mm").arg(number(field("length_mm").toDouble(), 0))});
        if (result.contains(QLatin1String("cycle_time_s")))
            rows.append(
                {tr("Cycle time"), tr("%1 s").arg(number(field("cycle_time_s").toDouble(), 1))});
    }
    replaceInfoChildren(m_travel, rows);
}

QString ProjectTree::sessionText(const document::StartSession& session) const {
    const QString criterion =
        session.criterionId.isEmpty() ? tr("no criterion") : session.criterionId;
    return tr("Session %1 — pf %2, %3")
        .arg(idValue(session.id))
        .arg(number(session.projectionFactor, 2), criterion);
}

void ProjectTree::insertSession(document::SessionId id) {
    if (!m_document || sessionItem(id) || !m_document->session(id))
        return;
    const UpdateGuard guard(m_updating);
    auto* item = makeItem(Kind::Session, idValue(id), QString());
    const auto index = static_cast<int>(m_document->sessionIndex(id));
    m_sessions->insertChild(std::clamp(index, 0, m_sessions->childCount()), item);
    updateSession(id);
    updateCurrentSession();
}

void ProjectTree::updateSession(document::SessionId id) {
    QTreeWidgetItem* item = sessionItem(id);
    const document::StartSession* session = m_document ? m_document->session(id) : nullptr;
    if (!item || !session)
        return;
    const UpdateGuard guard(m_updating);
    item->setText(0, sessionText(*session));
    if (session->start && m_document->hasPanel()) {
        const geometry::Vec3 p = document::placePoint(
            m_document->placement(),
            geometry::surfacePosition(*m_document->panelMesh(), *session->start));
        item->setText(
            1, tr("start %1, %2, %3 mm").arg(number(p.x(), 1), number(p.y(), 1), number(p.z(), 1)));
    } else {
        item->setText(1, tr("no start point"));
    }
    item->setToolTip(1, item->text(1));
    item->setToolTip(0, tr("Start angle %1°").arg(number(session->angleDeg, 1)));
}

void ProjectTree::removeItem(QTreeWidgetItem* item) {
    if (!item)
        return;
    {
        const UpdateGuard guard(m_updating);
        delete item;
    }
    onCurrentItemChanged(currentItem());
}

void ProjectTree::updateCurrentSession() {
    const UpdateGuard guard(m_updating);
    const document::SessionId current =
        m_document ? m_document->currentSession() : document::SessionId::None;
    for (int i = 0; i < m_sessions->childCount(); ++i) {
        QTreeWidgetItem* item = m_sessions->child(i);
        QFont font = item->font(0);
        font.setBold(sessionOf(item) == current);
        item->setFont(0, font);
        item->setFont(1, font);
    }
}

void ProjectTree::insertSet(document::SetId id) {
    if (!m_document || setItem(id) || !m_document->set(id))
        return;
    const UpdateGuard guard(m_updating);
    auto* item = makeItem(Kind::Set, idValue(id), QString());
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
    const auto index = static_cast<int>(m_document->setIndex(id));
    m_sets->insertChild(std::clamp(index, 0, m_sets->childCount()), item);
    updateSet(id);
}

void ProjectTree::updateSet(document::SetId id) {
    QTreeWidgetItem* item = setItem(id);
    const document::SavedSet* set = m_document ? m_document->set(id) : nullptr;
    if (!item || !set) {
        insertSet(id);
        return;
    }
    const UpdateGuard guard(m_updating);
    item->setText(0, set->name);
    item->setIcon(0, colourSwatch(set->colour));
    item->setCheckState(0, set->visible ? Qt::Checked : Qt::Unchecked);
    const int count = static_cast<int>(set->nodeCount());
    item->setText(1, tr("%n viewpoint(s)", nullptr, count));
    const QString criterion =
        set->origin.criterionId.isEmpty() ? tr("no criterion") : set->origin.criterionId;
    item->setToolTip(0, tr("pf %1, %2").arg(number(set->origin.projectionFactor, 2), criterion));
}

void ProjectTree::onItemChanged(QTreeWidgetItem* item, int column) {
    const document::SetId id = setOf(item);
    if (m_updating > 0 || column != 0 || id == document::SetId::None || !m_document)
        return;
    const document::SavedSet* set = m_document->set(id);
    if (!set)
        return;
    try {
        const bool visible = item->checkState(0) == Qt::Checked;
        if (visible != set->visible)
            m_document->setSetVisible(id, visible);
        const QString name = item->text(0).trimmed();
        if (!name.isEmpty() && name != m_document->set(id)->name)
            m_document->renameSet(id, name);
    } catch (const InputError& e) {
        qWarning("%s", e.what()); // reaches the message log when it handles Qt messages
    }
    updateSet(id); // an empty or refused name goes back to the set's name
}

void ProjectTree::onItemActivated(QTreeWidgetItem* item) {
    const document::SessionId id = sessionOf(item);
    if (id == document::SessionId::None || !m_document || !m_document->session(id))
        return;
    m_document->setCurrentSession(id);
    emit sessionActivated(id);
}

void ProjectTree::onCurrentItemChanged(QTreeWidgetItem* current) {
    if (m_updating > 0)
        return;
    const document::SetId id = setOf(current);
    if (id == m_selected)
        return;
    m_selected = id;
    emit setSelected(id);
}

} // namespace geocover::gui
