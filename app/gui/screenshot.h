#pragma once

#include <QString>

namespace geocover::gui {

class MainWindow;

/// --screenshot (README, "The workstation GUI"): shows the window, waits until loading and previews
/// are done, renders the real viewport into the window grab and writes the PNG atomically. Returns
/// an error message, empty on success. Without OpenGL the PNG still shows the window, with the
/// viewport's placeholder, and the message says so (exit status 0: the window is what it is).
QString writeScreenshot(MainWindow& window, const QString& path, QString* warning = nullptr);

} // namespace geocover::gui
