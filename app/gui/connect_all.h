#pragma once

#include <QObject>

namespace geocover::gui {

/// Connects each of `changes` of `sender` to the same functor (which ignores the signals'
/// arguments): "update the status bar on any of these changes" in one statement.
template <class Sender, class Functor, class... Signals>
void connectAll(Sender* sender, QObject* context, Functor functor, Signals... changes) {
    (QObject::connect(sender, changes, context, functor), ...);
}

} // namespace geocover::gui
