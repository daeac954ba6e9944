#pragma once

#include "document/background_task.h"
#include "gui/report_pictures.h"
#include "report/report_data.h"

#include <QObject>
#include <QString>
#include <QThreadPool>
#include <memory>

namespace geocover::document {
class Document;
}

namespace geocover::gui {

class TaskProgress;

/// File → Export Report: builds the inspection plan report (app/report) of the document as it
/// is now on a worker thread, with progress and Cancel in the status bar, and writes it as PDF,
/// or as XHTML when the file name ends in .html / .htm. Its oblique views are the Qt 3D frame
/// where OpenGL is there (ReportPictures), else the report's software pictures.
class ReportExporter : public QObject {
    Q_OBJECT
public:
    /// `plugins`: the loaded plugins as the report lists them (report::pluginEntries).
    ReportExporter(const document::Document& document, std::vector<report::PluginEntry> plugins,
                   TaskProgress& progress, QObject* parent = nullptr);
    ~ReportExporter() override; ///< cancels and waits for a running report

    /// Starts writing `path` (".pdf" appended when it has no suffix). False, with failed()
    /// emitted, when there is nothing to report or another task runs.
    bool start(const QString& path);
    bool isRunning() const { return m_task != nullptr; }
    /// Waits for the running report and delivers its signal (tests). Runs this thread's events
    /// meanwhile: the report's Qt 3D pictures are drawn here.
    void waitForFinished();
    ReportPictures& pictures() { return m_pictures; }

signals:
    void written(const QString& path);
    void failed(const QString& message);

private:
    using ReportTask = document::BackgroundTask<bool>;
    void finished(const std::shared_ptr<ReportTask>& task);

    const document::Document& m_document;
    const std::vector<report::PluginEntry> m_plugins;
    TaskProgress& m_progress;
    std::shared_ptr<ReportTask> m_task; ///< the running report (document/background_task.h)
    QString m_path;
    ReportPictures m_pictures;
    QThreadPool m_pool; ///< its own, so the destructor waits for the report it runs only
};

} // namespace geocover::gui
