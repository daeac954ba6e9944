#include "gui/report_pictures.h"

#include "viewport/gl_probe.h"
#include "viewport/panel_snapshot.h"

#include <QMetaObject>
#include <atomic>
#include <chrono>
#include <future>

namespace geocover::gui {

namespace {

// How often the waiting worker looks at the cancel flag.
constexpr std::chrono::milliseconds kPoll{50};
// The worker waits this much longer than a picture may take: the GUI thread may be busy.
constexpr std::chrono::milliseconds kQueueSlack{5000};

/// One picture asked of the GUI thread: the worker waits for `image`; once it stops waiting
/// (`abandoned`), a render not yet begun is skipped.
struct Request {
    std::promise<QImage> image;
    std::atomic_bool abandoned{false};
};

viewport::PanelSnapshot snapshotOf(const report::PanelPicture& picture) {
    const report::ViewFrame& f = picture.frame;
    viewport::PanelSnapshot s;
    s.mesh = picture.mesh;
    s.faceColours = picture.faceColours;
    s.lines = picture.outline;
    s.centre = f.centre;
    s.towardsViewer = f.towardsViewer;
    s.up = f.up;
    s.pixelsPerMm = f.pixelsPerMm;
    s.depthMm = std::max(0.5 * (f.nearest - f.farthest), 1.0);
    s.size = f.size;
    return s;
}

} // namespace

ReportPictures::ReportPictures(QObject* parent)
    : QObject(parent) {}

QImage ReportPictures::render(const report::PanelPicture& picture) {
    QString error;
    QImage image = viewport::renderPanelSnapshot(snapshotOf(picture), m_timeoutMs, &error);
    m_lastError = image.isNull() ? error : QString();
    if (image.isNull())
        qWarning("Report: a picture is drawn in software (Qt 3D: %s)", qPrintable(error));
    return image;
}

report::PanelRenderer ReportPictures::renderer(const document::CancelToken& token) {
    if (!viewport::glSupport().available)
        return {};
    // After one failure the rest go to the software renderer at once: no second timeout.
    auto failed = std::make_shared<std::atomic_bool>(false);
    const auto timeout = std::chrono::milliseconds(m_timeoutMs);
    return [this, token, failed, timeout](const report::PanelPicture& picture) -> QImage {
        if (failed->load() || token.isCancelled())
            return {};
        auto request = std::make_shared<Request>();
        std::future<QImage> result = request->image.get_future();
        // Dropped, and the promise broken, when this object is destroyed before it runs.
        QMetaObject::invokeMethod(
            this,
            [this, request, picture] {
                request->image.set_value(request->abandoned ? QImage() : render(picture));
            },
            Qt::QueuedConnection);
        const auto deadline = std::chrono::steady_clock::now() + timeout + kQueueSlack;
        while (result.wait_for(kPoll) != std::future_status::ready) {
            if (token.isCancelled() || std::chrono::steady_clock::now() > deadline) {
                request->abandoned = true;
                failed->store(true);
                return {};
            }
        }
        try {
            QImage image = result.get();
            if (image.isNull())
                failed->store(true);
            return image;
        } catch (const std::future_error&) { // the object went first
            failed->store(true);
            return {};
        }
    };
}

} // namespace geocover::gui
