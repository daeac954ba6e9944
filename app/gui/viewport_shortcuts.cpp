#include "gui/viewport_shortcuts.h"

#include "viewport/viewport.h"

#include <QAction>
#include <QEvent>

namespace geocover::gui {

ViewportShortcuts::ViewportShortcuts(viewport::Viewport& viewport, QList<QAction*> actions,
                                     QObject* parent)
    : QObject(parent)
    , m_viewport(viewport)
    , m_actions(std::move(actions)) {
    for (QAction* action : m_actions)
        action->installEventFilter(this);
}

bool ViewportShortcuts::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::Shortcut || m_viewport.hasViewFocus())
        return QObject::eventFilter(watched, event);
    emit refused(qobject_cast<QAction*>(watched));
    return true; // swallowed: the key does nothing outside the view
}

} // namespace geocover::gui
