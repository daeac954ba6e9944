#pragma once

#include "report/report_data.h"

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>

template <typename T> class QFutureWatcher;

namespace geocover::document {
class Document;
}

namespace geocover::gui {

class TaskProgress;

/// File → Export Report: builds the inspection plan report (app/report) of the document as it
/// is now on a worker thread, with progress and Cancel in the status bar, and writes it as PDF,
/// or as XHTML when the file name ends in .html / .htm.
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
    bool isRunning() const { return m_watcher != nullptr; }
    /// Waits for the running report and delivers its signal (tests).
    void waitForFinished();

signals:
    void written(const QString& path);
    void failed(const QString& message);

private:
    void finished();

    const document::Document& m_document;
    const std::vector<report::PluginEntry> m_plugins;
    TaskProgress& m_progress;
    /// The running report: its error when it finishes (empty: written, nullopt: cancelled).
    QFutureWatcher<std::optional<QString>>* m_watcher = nullptr;
    std::shared_ptr<std::atomic_bool> m_cancel;
    QString m_path;
};

} // namespace geocover::gui
