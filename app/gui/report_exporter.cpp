#include "gui/report_exporter.h"

#include "document/document.h"
#include "geometry/error.h"
#include "gui/task_progress.h"
#include "planning/cancel.h"
#include "report/report_writer.h"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QtConcurrent>

namespace geocover::gui {

ReportExporter::ReportExporter(const document::Document& document,
                               std::vector<report::PluginEntry> plugins, TaskProgress& progress,
                               QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_plugins(std::move(plugins))
    , m_progress(progress) {}

ReportExporter::~ReportExporter() {
    if (m_cancel)
        *m_cancel = true;
    if (m_watcher)
        m_watcher->waitForFinished();
}

bool ReportExporter::start(const QString& requested) {
    if (m_watcher || m_progress.isRunning()) {
        emit failed(tr("Another task is running; export the report when it has finished."));
        return false;
    }
    if (!m_document.hasPanel() || m_document.plan().nodeCount() == 0) {
        emit failed(tr("There is nothing to report yet: the project has no saved viewpoints."));
        return false;
    }
    m_path = QFileInfo(requested).suffix().isEmpty() ? requested + ".pdf" : requested;
    const QString suffix = QFileInfo(m_path).suffix().toLower();
    const bool html = suffix == QLatin1String("html") || suffix == QLatin1String("htm");
    // Everything the worker reads is copied here, on the document's thread.
    report::ReportSource source = report::snapshotOf(m_document);
    report::ReportContext context;
    context.programVersion = QStringLiteral(GEOCOVER_VERSION);
    context.generated = report::generatedNow();
    context.plugins = m_plugins;

    auto cancel = std::make_shared<std::atomic_bool>(false);
    m_cancel = cancel;
    m_watcher = new QFutureWatcher<std::optional<QString>>(this);
    connect(m_watcher, &QFutureWatcherBase::finished, this, &ReportExporter::finished);
    m_progress.begin(tr("Writing the report"), [cancel] { *cancel = true; });
    // Progress comes from the worker: queued to this object, which waits for the worker before
    // it is destroyed.
    const auto progress = [this, cancel](double fraction) {
        QMetaObject::invokeMethod(this, [this, fraction] { m_progress.setProgress(fraction); });
        return !*cancel;
    };
    const QString path = m_path;
    m_watcher->setFuture(
        QtConcurrent::run([source, context, progress, path, html]() -> std::optional<QString> {
            try {
                const report::ReportData data = report::buildReport(source, context, progress);
                if (html)
                    report::writeReportHtml(data, path);
                else
                    report::writeReportPdf(data, path);
                return QString();
            } catch (const planning::Cancelled&) {
                return std::nullopt;
            } catch (const std::bad_alloc&) {
                return tr("out of memory while writing the report");
            } catch (const std::exception& e) {
                return QString::fromStdString(e.what());
            }
        }));
    return true;
}

void ReportExporter::waitForFinished() {
    if (m_watcher) {
        m_watcher->waitForFinished();
        finished();
    }
}

void ReportExporter::finished() {
    if (!m_watcher)
        return; // delivered already by waitForFinished
    QFutureWatcher<std::optional<QString>>* watcher = m_watcher;
    m_watcher = nullptr;
    m_cancel.reset();
    watcher->deleteLater();
    m_progress.finish();
    const std::optional<QString> error = watcher->result();
    if (!error)
        return; // cancelled
    if (!error->isEmpty())
        emit failed(*error);
    else
        emit written(m_path);
}

} // namespace geocover::gui
