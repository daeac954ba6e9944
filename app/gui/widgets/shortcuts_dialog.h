#pragma once

#include <QDialog>
#include <QList>
#include <QPair>
#include <QString>

class QAction;
class QLineEdit;
class QTreeWidget;

namespace geocover::gui {

/// Help › Keyboard shortcuts: each action's text (without the '&' of its mnemonic), its
/// shortcuts in the platform's notation and its tooltip, grouped by menu, with a filter.
class ShortcutsDialog : public QDialog {
    Q_OBJECT

public:
    /// Menu title → its actions, in menu order. Separators and actions without text are left
    /// out. A snapshot: later changes to the actions are not followed.
    using ActionGroups = QList<QPair<QString, QList<QAction*>>>;

    explicit ShortcutsDialog(const ActionGroups& groups, QWidget* parent = nullptr);
    /// One group without a title.
    explicit ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent = nullptr);

    /// A group of controls that are no actions (mouse gestures): {what it does, how}.
    void addControls(const QString& title, const QList<QPair<QString, QString>>& controls);

    QTreeWidget* tree() const { return m_tree; }
    /// Shows only actions whose text, shortcut or tooltip contains `text` (any case).
    void setFilter(const QString& text);

    /// "&Open…" → "Open…", "Save && Close" → "Save & Close".
    static QString withoutMnemonic(const QString& text);

private:
    QTreeWidget* m_tree;
    QLineEdit* m_filter;
};

} // namespace geocover::gui
