#pragma once

#include <QImage>

class QWidget;

namespace geocover::viewport {

/// The widget as QWidget::grab() paints it, with every shown, rendering Viewport inside it (or
/// the widget itself) painted in from its real Qt 3D frame: grab() leaves the 3-D window's area
/// blank. For the GUI's --screenshot (README, "The workstation GUI").
QImage grabWithViewports(QWidget* widget);

} // namespace geocover::viewport
