#pragma once

#include <QObject>
#include <QPoint>
#include <QPointF>

class QMouseEvent;
class QWheelEvent;

namespace geocover::viewport {

/// Turns the raw mouse events of the viewport's surface (the 3-D window, or the placeholder
/// widget without OpenGL) into CAD navigation and picking gestures:
/// left drag orbits, middle drag or shift + left drag pans, the wheel zooms at the cursor;
/// a right click (no drag) picks, the wheel while the right button is held rotates the start
/// direction (paper §2.3) and then the release does not pick; a left click selects.
/// In stroke mode (a surface tool such as the zone brush is active) the left button draws
/// strokes instead — from the press, with the press's modifiers — and Alt + left drag orbits.
class InputHandler : public QObject {
    Q_OBJECT
public:
    explicit InputHandler(QObject* parent = nullptr);
    /// Filters the events of `source` (several sources may be attached).
    void attach(QObject* source);

    /// Left-button strokes for a surface tool instead of orbit and click (see the class).
    void setStrokeMode(bool on) { m_strokeMode = on; }
    bool strokeMode() const { return m_strokeMode; }

    /// Movement (in pixels, Manhattan) beyond which a press becomes a drag.
    static constexpr int kDragThreshold = 4;
    /// Wheel units of one notch.
    static constexpr int kNotch = 120;

signals:
    void dragStarted(QPointF at, bool panning);
    void orbitRequested(QPointF deltaPx);
    void panRequested(QPointF fromPx, QPointF toPx);
    /// notches > 0 zooms in.
    void zoomRequested(QPointF atPx, double notches);
    void rightClicked(QPoint at);
    void leftClicked(QPoint at);
    /// Whole wheel notches turned while the right button was held.
    void rotateRequested(int notches);
    void hovered(QPoint at);
    /// Stroke mode: the left button went down (modifiers held then), moved, came up.
    void strokeStarted(QPoint at, Qt::KeyboardModifiers modifiers);
    void strokeMoved(QPoint at);
    void strokeFinished(QPoint at);
    void hoverLeft();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void press(const QMouseEvent& event);
    void move(const QMouseEvent& event);
    void release(const QMouseEvent& event);
    void wheel(const QWheelEvent& event);

    bool m_strokeMode = false;
    bool m_stroking = false;
    Qt::MouseButton m_dragButton = Qt::NoButton;
    bool m_panning = false;
    bool m_dragging = false;
    QPointF m_pressPos;
    QPointF m_lastPos;
    bool m_rightDown = false;
    bool m_rightMoved = false;
    bool m_rightRotated = false;
    QPointF m_rightPressPos;
    int m_rotateAccumulator = 0;
};

} // namespace geocover::viewport
