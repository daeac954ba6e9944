#include "viewport/input_handler.h"

#include <QEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace geocover::viewport {

namespace {

bool beyondThreshold(const QPointF& a, const QPointF& b) {
    return (a - b).manhattanLength() > InputHandler::kDragThreshold;
}

} // namespace

InputHandler::InputHandler(QObject* parent)
    : QObject(parent) {}

void InputHandler::attach(QObject* source) {
    source->installEventFilter(this);
}

bool InputHandler::eventFilter(QObject* watched, QEvent* event) {
    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
        press(static_cast<QMouseEvent&>(*event));
        return true;
    case QEvent::MouseMove:
        move(static_cast<QMouseEvent&>(*event));
        return true;
    case QEvent::MouseButtonRelease:
        release(static_cast<QMouseEvent&>(*event));
        return true;
    case QEvent::Wheel:
        wheel(static_cast<QWheelEvent&>(*event));
        return true;
    case QEvent::ContextMenu:
        return true; // the right button picks; no context menu from the viewport
    case QEvent::Leave:
        emit hoverLeft();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

void InputHandler::press(const QMouseEvent& event) {
    const QPointF pos = event.position();
    if (event.button() == Qt::RightButton) {
        m_rightDown = true;
        m_rightMoved = false;
        m_rightRotated = false;
        m_rightPressPos = pos;
        m_rotateAccumulator = 0;
        return;
    }
    if (m_dragButton != Qt::NoButton || m_stroking)
        return;
    if (m_strokeMode && event.button() == Qt::LeftButton &&
        !(event.modifiers() & (Qt::AltModifier | Qt::ShiftModifier))) {
        m_stroking = true;
        emit strokeStarted(pos.toPoint(), event.modifiers());
        return;
    }
    if (event.button() == Qt::LeftButton || event.button() == Qt::MiddleButton) {
        m_dragButton = event.button();
        m_panning = event.button() == Qt::MiddleButton || (event.modifiers() & Qt::ShiftModifier);
        m_dragging = false;
        m_pressPos = m_lastPos = pos;
    }
}

void InputHandler::move(const QMouseEvent& event) {
    const QPointF pos = event.position();
    if (m_rightDown && beyondThreshold(pos, m_rightPressPos))
        m_rightMoved = true;
    if (m_stroking)
        emit strokeMoved(pos.toPoint());
    if (m_dragButton != Qt::NoButton) {
        if (!m_dragging && beyondThreshold(pos, m_pressPos)) {
            m_dragging = true;
            emit dragStarted(m_pressPos, m_panning);
        }
        if (m_dragging) {
            if (m_panning)
                emit panRequested(m_lastPos, pos);
            else
                emit orbitRequested(pos - m_lastPos);
            m_lastPos = pos;
        }
    }
    emit hovered(pos.toPoint());
}

void InputHandler::release(const QMouseEvent& event) {
    const QPoint pos = event.position().toPoint();
    if (event.button() == Qt::RightButton) {
        const bool click = m_rightDown && !m_rightMoved && !m_rightRotated;
        m_rightDown = false;
        if (click)
            emit rightClicked(pos);
        return;
    }
    if (m_stroking && event.button() == Qt::LeftButton) {
        m_stroking = false;
        emit strokeFinished(pos);
        return;
    }
    if (event.button() != m_dragButton)
        return;
    const bool click = !m_dragging && m_dragButton == Qt::LeftButton;
    m_dragButton = Qt::NoButton;
    m_dragging = false;
    if (click)
        emit leftClicked(pos);
}

void InputHandler::wheel(const QWheelEvent& event) {
    const int delta = event.angleDelta().y();
    if (m_rightDown || (event.buttons() & Qt::RightButton)) {
        // Whole notches only, so a touchpad's small deltas add up to the same steps.
        m_rightRotated = true;
        m_rotateAccumulator += delta;
        const int notches = m_rotateAccumulator / kNotch;
        m_rotateAccumulator -= notches * kNotch;
        if (notches != 0)
            emit rotateRequested(notches);
        return;
    }
    if (delta != 0)
        emit zoomRequested(event.position(), double(delta) / kNotch);
}

} // namespace geocover::viewport
