#pragma once

#include "document/background_task.h"
#include "report/panel_render.h"

#include <QObject>
#include <QString>

namespace geocover::gui {

/// The report's oblique views as the workstation draws them (README, "The inspection plan
/// report"): a report::PanelRenderer for the report's worker thread that has each picture
/// rendered on this object's thread (the GUI's) by Qt 3D with the viewport's surface shader and
/// lighting (viewport/panel_snapshot.h), and waits for it. The worker gives up, and the report
/// draws that picture and the rest in software, when there is no OpenGL, when a picture fails or
/// takes longer than the timeout (then the rest without asking again), or when the report is
/// cancelled. The GUI thread must run its events meanwhile (ReportExporter::waitForFinished).
class ReportPictures : public QObject {
    Q_OBJECT
public:
    explicit ReportPictures(QObject* parent = nullptr);

    /// The renderer for one report (empty where Qt 3D cannot render: the software pictures).
    report::PanelRenderer renderer(const document::CancelToken& token);
    /// One picture, on this object's thread (null where Qt 3D gave none: lastError() says why).
    QImage render(const report::PanelPicture& picture);
    /// As the captions name it.
    static QString name() { return QStringLiteral("Qt 3D"); }

    /// How long one picture may take (tests: 0 makes every picture fail).
    void setTimeoutMs(int ms) { m_timeoutMs = ms; }
    int timeoutMs() const { return m_timeoutMs; }
    /// Why the last picture was not drawn with Qt 3D (empty when it was).
    QString lastError() const { return m_lastError; }

private:
    int m_timeoutMs = 30000;
    QString m_lastError;
};

} // namespace geocover::gui
