#pragma once

#include <QDoubleSpinBox>
#include <QSpinBox>
#include <functional>

namespace geocover::gui {

/// A spin box that lets any text be typed and, when the user finishes (Enter, focus out) with
/// text it cannot take (not a number, out of range, too many decimals), keeps that text and
/// calls onRejected instead of silently putting the previous value back: the form around it can
/// then say what is wrong. Stepping (arrows, wheel) and setValue() replace the text as usual.
template <class Base> class TolerantSpinBox : public Base {
public:
    using Base::Base;

    /// Called on Enter or focus out while the text is not acceptable.
    std::function<void()> onRejected;

    /// The line edit inside (QAbstractSpinBox keeps it protected), e.g. to colour it.
    QLineEdit* editField() const { return this->lineEdit(); }

protected:
    QValidator::State validate(QString& text, int& pos) const override;
    void keyPressEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;
};

extern template class TolerantSpinBox<QDoubleSpinBox>;
extern template class TolerantSpinBox<QSpinBox>;

using TolerantDoubleSpinBox = TolerantSpinBox<QDoubleSpinBox>;
using TolerantIntSpinBox = TolerantSpinBox<QSpinBox>;

} // namespace geocover::gui
