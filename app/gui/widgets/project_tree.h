#pragma once

#include "document/project_data.h"

#include <QPointer>
#include <functional>
#include <QTreeWidget>

class QMenu;

namespace geocover::document {
class Document;
}

namespace geocover::gui {

/// The project at a glance, over a Document: Panel (file, triangles, units), Sessions (one
/// item each, the current one bold; activating one makes it current), Saved sets (check box =
/// visible, colour swatch, inline rename with F2, context menu Rename…/Delete) and Travel plan
/// (planner, points). Every change goes through the document's user actions, so it is
/// undoable; the tree follows the document's signals item by item.
class ProjectTree : public QTreeWidget {
    Q_OBJECT

public:
    /// What an item stands for (Qt::UserRole of column 0); its id is in Qt::UserRole + 1.
    enum class ItemKind { Group, Info, Session, Set };
    static constexpr int kKindRole = Qt::UserRole;
    static constexpr int kIdRole = Qt::UserRole + 1;

    explicit ProjectTree(document::Document* document, QWidget* parent = nullptr);

    QTreeWidgetItem* panelItem() const { return m_panel; }
    QTreeWidgetItem* sessionsItem() const { return m_sessions; }
    QTreeWidgetItem* setsItem() const { return m_sets; }
    QTreeWidgetItem* travelItem() const { return m_travel; }
    /// The item of a session or set; null if there is none.
    QTreeWidgetItem* sessionItem(document::SessionId id) const;
    QTreeWidgetItem* setItem(document::SetId id) const;
    /// The set an item stands for; 0 for any other item.
    static document::SetId setOf(const QTreeWidgetItem* item);
    static document::SessionId sessionOf(const QTreeWidgetItem* item);

    /// The context menu of an item (Rename…, Colour…, Delete for a set; null for others),
    /// parented to `parent`. contextMenuEvent shows it; tests trigger its actions.
    QMenu* contextMenuFor(QTreeWidgetItem* item, QWidget* parent);

    /// Asks for a set's new colour (given the current one); an invalid colour: cancelled.
    /// The default is QColorDialog; tests replace it.
    using ColourChooser = std::function<QColor(QWidget* parent, const QColor& current)>;
    void setColourChooser(ColourChooser chooser) { m_chooseColour = std::move(chooser); }

public slots:
    /// Makes the set's item current (null id: none) without emitting setSelected.
    void selectSet(document::SetId setId);

signals:
    /// The current item became a set's (its id), or something else (0).
    void setSelected(geocover::document::SetId setId);
    /// The user activated a session (it is now the document's current session).
    void sessionActivated(geocover::document::SessionId sessionId);

protected:
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    void rebuild();
    void updatePanel();
    void updateTravel();
    void insertSession(document::SessionId id);
    void updateSession(document::SessionId id);
    void removeItem(QTreeWidgetItem* item);
    void updateCurrentSession();
    void insertSet(document::SetId id);
    void updateSet(document::SetId id);
    QString sessionText(const document::StartSession& session) const;

    void onItemChanged(QTreeWidgetItem* item, int column);
    void onItemActivated(QTreeWidgetItem* item);
    void onCurrentItemChanged(QTreeWidgetItem* current);

    QPointer<document::Document> m_document;
    QTreeWidgetItem* m_panel;
    QTreeWidgetItem* m_sessions;
    QTreeWidgetItem* m_sets;
    QTreeWidgetItem* m_travel;
    int m_updating = 0;             ///< > 0 while the tree changes items itself
    document::SetId m_selected = document::SetId::None; ///< the set last reported by setSelected
    ColourChooser m_chooseColour;
};

} // namespace geocover::gui
