#include "shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace geocover::gui {

namespace {

QString shortcutText(const QAction* action) {
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts())
        if (!key.isEmpty())
            keys << key.toString(QKeySequence::NativeText);
    return keys.join(QStringLiteral(", "));
}

/// Text without any '&' or ellipsis, spaces simplified: how QAction derives a default tooltip.
QString plain(QString text) {
    text.remove(QLatin1Char('&'));
    text.remove(QStringLiteral("..."));
    text.remove(QChar(0x2026));
    return text.simplified();
}

QTreeWidgetItem* actionItem(const QAction* action) {
    const QString text = ShortcutsDialog::withoutMnemonic(action->text());
    // QAction::toolTip() falls back to the text: only a real tooltip is worth a column.
    const QString tip = action->toolTip();
    const bool ownTip = plain(tip) != plain(action->text());
    auto* item = new QTreeWidgetItem({text, shortcutText(action), ownTip ? tip : QString()});
    item->setIcon(0, action->icon());
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

} // namespace

ShortcutsDialog::ShortcutsDialog(const ActionGroups& groups, QWidget* parent)
    : QDialog(parent)
    , m_tree(new QTreeWidget(this))
    , m_filter(new QLineEdit(this)) {
    setWindowTitle(tr("Keyboard Shortcuts"));
    m_filter->setObjectName(QStringLiteral("filter"));
    m_filter->setPlaceholderText(tr("Filter"));
    m_filter->setClearButtonEnabled(true);
    connect(m_filter, &QLineEdit::textChanged, this, &ShortcutsDialog::setFilter);

    m_tree->setObjectName(QStringLiteral("shortcuts"));
    m_tree->setColumnCount(3);
    m_tree->setHeaderLabels({tr("Action"), tr("Shortcut"), tr("Description")});
    m_tree->setRootIsDecorated(!(groups.size() == 1 && groups.front().first.isEmpty()));
    m_tree->setEditTriggers(QAbstractItemView::NoEditTriggers);
    for (const auto& [title, actions] : groups) {
        QTreeWidgetItem* parentItem = m_tree->invisibleRootItem();
        if (!title.isEmpty()) {
            parentItem = new QTreeWidgetItem(m_tree, {withoutMnemonic(title)});
            parentItem->setFlags(Qt::ItemIsEnabled);
            QFont bold = parentItem->font(0);
            bold.setBold(true);
            parentItem->setFont(0, bold);
        }
        for (const QAction* action : actions)
            if (action && !action->isSeparator() && !action->text().isEmpty())
                parentItem->addChild(actionItem(action));
    }
    m_tree->expandAll();
    m_tree->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_filter);
    layout->addWidget(m_tree);
    layout->addWidget(buttons);
    resize(640, 520);
}

void ShortcutsDialog::addControls(const QString& title,
                                  const QList<QPair<QString, QString>>& controls) {
    auto* group = new QTreeWidgetItem(m_tree, {title});
    group->setFlags(Qt::ItemIsEnabled);
    QFont bold = group->font(0);
    bold.setBold(true);
    group->setFont(0, bold);
    for (const auto& [what, how] : controls) {
        auto* item = new QTreeWidgetItem(group, {what, how});
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    }
    group->setExpanded(true);
    m_tree->setRootIsDecorated(true);
}

ShortcutsDialog::ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent)
    : ShortcutsDialog(ActionGroups{{QString(), actions}}, parent) {}

void ShortcutsDialog::setFilter(const QString& text) {
    const QString needle = text.trimmed();
    const auto matches = [&](const QTreeWidgetItem* item) {
        for (int column = 0; column < 3; ++column)
            if (item->text(column).contains(needle, Qt::CaseInsensitive))
                return true;
        return false;
    };
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* top = m_tree->topLevelItem(i);
        if (top->childCount() == 0 && top->flags().testFlag(Qt::ItemIsSelectable)) {
            top->setHidden(!matches(top)); // an action without a group
            continue;
        }
        int shown = 0;
        for (int c = 0; c < top->childCount(); ++c) {
            const bool show = matches(top->child(c));
            top->child(c)->setHidden(!show);
            shown += show ? 1 : 0;
        }
        top->setHidden(shown == 0);
    }
}

QString ShortcutsDialog::withoutMnemonic(const QString& text) {
    QString result;
    result.reserve(text.size());
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] != QLatin1Char('&')) {
            result += text[i];
        } else if (i + 1 < text.size() && text[i + 1] == QLatin1Char('&')) {
            result += QLatin1Char('&'); // "&&" is a literal ampersand
            ++i;
        }
    }
    return result;
}

} // namespace geocover::gui
