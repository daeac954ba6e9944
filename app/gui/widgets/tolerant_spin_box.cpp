#include "tolerant_spin_box.h"

#include <QCoreApplication>
#include <QFocusEvent>
#include <QKeyEvent>
#include <QLineEdit>

namespace geocover::gui {

template <class Base>
QValidator::State TolerantSpinBox<Base>::validate(QString& text, int& pos) const {
    // Invalid would make the line edit drop the keystroke, so "abc" or "200" (above the
    // maximum) could never be typed and the user would not learn why nothing happens.
    const QValidator::State state = Base::validate(text, pos);
    return state == QValidator::Invalid ? QValidator::Intermediate : state;
}

template <class Base> void TolerantSpinBox<Base>::keyPressEvent(QKeyEvent* event) {
    const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
    if (enter && !this->hasAcceptableInput()) {
        // The base class would put the previous value back; keep the text for correction.
        event->accept();
        if (onRejected)
            onRejected();
        return;
    }
    Base::keyPressEvent(event);
}

template <class Base> void TolerantSpinBox<Base>::focusOutEvent(QFocusEvent* event) {
    if (this->hasAcceptableInput()) {
        Base::focusOutEvent(event);
        return;
    }
    // Skip QAbstractSpinBox's handler (it rewrites the text from the last value) but let the
    // line edit know it lost focus, so its cursor stops blinking.
    QCoreApplication::sendEvent(this->lineEdit(), event);
    QWidget::focusOutEvent(event);
    // A context menu or another window taking focus is no sign the user is done typing.
    const bool finished =
        event->reason() != Qt::PopupFocusReason && event->reason() != Qt::ActiveWindowFocusReason;
    if (finished && onRejected)
        onRejected();
}

template class TolerantSpinBox<QDoubleSpinBox>;
template class TolerantSpinBox<QSpinBox>;

} // namespace geocover::gui
