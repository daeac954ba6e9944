#pragma once

#include <QList>
#include <QObject>

class QAction;

namespace geocover::viewport {
class Viewport;
}

namespace geocover::gui {

/// Keeps single-key shortcuts (P, G, H, F, 0–3, + and −) to the 3-D view: pressed while the
/// focus is elsewhere (the Viewpoints table, the Project tree) they do nothing but say where
/// they work, instead of toggling something unseen. The actions still work from menus and
/// toolbars. An event filter on each action, so the keys stay visible in the menus.
class ViewportShortcuts : public QObject {
    Q_OBJECT
public:
    ViewportShortcuts(viewport::Viewport& viewport, QList<QAction*> actions,
                      QObject* parent = nullptr);

    const QList<QAction*>& actions() const { return m_actions; }

signals:
    /// A guarded shortcut was pressed outside the 3-D view and ignored.
    void refused(QAction* action);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    viewport::Viewport& m_viewport;
    QList<QAction*> m_actions;
};

} // namespace geocover::gui
