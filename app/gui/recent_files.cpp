#include "gui/recent_files.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace geocover::gui {

RecentFiles::RecentFiles(QSettings& settings, QMenu* menu, QObject* parent)
    : QObject(parent), m_settings(settings), m_menu(menu),
      m_files(settings.value("recentFiles").toStringList()) {
    connect(m_menu, &QMenu::aboutToShow, this, &RecentFiles::rebuildMenu);
    rebuildMenu();
}

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    m_files.removeAll(absolute);
    m_files.prepend(absolute);
    while (m_files.size() > kMaxEntries)
        m_files.removeLast();
    save();
    rebuildMenu();
}

void RecentFiles::rebuildMenu() {
    m_files.erase(std::remove_if(m_files.begin(), m_files.end(),
                                 [](const QString& f) { return !QFileInfo::exists(f); }),
                  m_files.end());
    m_menu->clear();
    for (int k = 0; k < m_files.size(); ++k) {
        const QString& file = m_files[k];
        // &1 … &8: the number is the keyboard accelerator.
        QAction* action = m_menu->addAction(
            QStringLiteral("&%1 %2").arg(k + 1).arg(QFileInfo(file).fileName()));
        action->setToolTip(file);
        action->setStatusTip(file);
        connect(action, &QAction::triggered, this, [this, file] { emit fileChosen(file); });
    }
    if (m_files.isEmpty()) {
        m_menu->addAction(tr("No recent files"))->setEnabled(false);
        return;
    }
    m_menu->addSeparator();
    connect(m_menu->addAction(tr("Clear Menu")), &QAction::triggered, this, [this] {
        m_files.clear();
        save();
        rebuildMenu();
    });
}

void RecentFiles::save() {
    m_settings.setValue("recentFiles", m_files);
}

} // namespace geocover::gui
