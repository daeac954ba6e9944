#pragma once

#include <QDialog>

class QTableWidget;

namespace geocover::host {
class PluginManager;
}

namespace geocover::gui {

/// Help › About plugins: every plugin file the manager found, loaded or not, with the reason
/// it was not (rows of plugins that are not loaded are marked), and the folders searched.
class AboutPluginsDialog : public QDialog {
    Q_OBJECT

public:
    enum Column {
        IdColumn,
        NameColumn,
        KindColumn,
        VersionColumn,
        StateColumn,
        ErrorColumn,
        FileColumn,
        ColumnCount
    };

    /// A snapshot of the manager's records now.
    explicit AboutPluginsDialog(const host::PluginManager& plugins, QWidget* parent = nullptr);

    QTableWidget* table() const { return m_table; }

private:
    QTableWidget* m_table;
};

} // namespace geocover::gui
