#pragma once

#include <QObject>
#include <QStringList>

class QMenu;
class QSettings;

namespace geocover::gui {

/// The File → Open Recent list, kept in QSettings ("recentFiles"), newest first, at most
/// kMaxEntries, files that no longer exist dropped when the menu is shown.
class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxEntries = 8;

    RecentFiles(QSettings& settings, QMenu* menu, QObject* parent = nullptr);
    /// Puts `path` first (absolute, no duplicates) and saves the list.
    void add(const QString& path);
    QStringList files() const { return m_files; }

signals:
    void fileChosen(const QString& path);

private:
    void rebuildMenu();
    void save();

    QSettings& m_settings;
    QMenu* m_menu;
    QStringList m_files;
};

} // namespace geocover::gui
