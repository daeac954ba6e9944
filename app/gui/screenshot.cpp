#include "gui/screenshot.h"

#include "gui/main_window.h"
#include "viewport/viewport.h"
#include "viewport/widget_grab.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImageWriter>
#include <QSaveFile>

namespace geocover::gui {
namespace {

/// Lets the window lay itself out and Qt 3D build its scene before the frame is captured.
void settle(int ms) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
}

} // namespace

QString writeScreenshot(MainWindow& window, const QString& path, QString* warning) {
    window.show();
    window.raise();
    if (!window.waitForIdle(10 * 60 * 1000))
        return QCoreApplication::translate("Screenshot", "%1: the work did not finish in time")
            .arg(path);
    settle(300);
    if (!window.viewport().hasRendering() && warning)
        *warning = QCoreApplication::translate("Screenshot", "no 3-D view (%1): the screenshot "
                                                             "shows the placeholder")
                       .arg(window.viewport().renderingUnavailableReason());
    const QImage image = viewport::grabWithViewports(&window);
    if (image.isNull())
        return QCoreApplication::translate("Screenshot", "%1: nothing to capture").arg(path);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QStringLiteral("%1: %2").arg(path, file.errorString());
    QImageWriter writer(&file, "png");
    if (!writer.write(image))
        return QStringLiteral("%1: %2").arg(path, writer.errorString());
    if (!file.commit())
        return QStringLiteral("%1: %2").arg(path, file.errorString());
    return {};
}

} // namespace geocover::gui
