#include "gui/report_exporter.h"

#include "document/document.h"
#include "geometry/error.h"
#include "gui/task_progress.h"
#include "report/report_writer.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace geocover::gui {

ReportExporter::ReportExporter(const document::Document& document,
                               std::vector<report::PluginEntry> plugins, TaskProgress& progress,
                               QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_plugins(std::move(plugins))
    , m_progress(progress) {
    m_pool.setMaxThreadCount(1);
}

ReportExporter::~ReportExporter() {
    if (m_task)
        m_task->cancel();
    m_pool.waitForDone();
}

bool ReportExporter::start(const QString& requested) {
    if (m_task || m_progress.isRunning()) {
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

    auto task = std::make_shared<ReportTask>(tr("writing the report"));
    context.panelRenderer = m_pictures.renderer(task->token());
    context.panelRendererName = ReportPictures::name();
    m_task = task;
    m_progress.begin(tr("Writing the report"), [task] { task->cancel(); });
    const auto work = [this, source, context, path = m_path, html](ReportTask& t) {
        const auto keepGoing = t.token().keepGoing();
        const auto progress = [this, keepGoing](double fraction) {
            document::postToThreadOf(this, [this, fraction] { m_progress.setProgress(fraction); });
            return keepGoing();
        };
        const report::ReportData data = report::buildReport(source, context, progress);
        if (html)
            report::writeReportHtml(data, path);
        else
            report::writeReportPdf(data, path);
        return true;
    };
    document::runInBackground(m_pool, this, task, work,
                              [this](const std::shared_ptr<ReportTask>& t) { finished(t); });
    return true;
}

void ReportExporter::waitForFinished() {
    while (!m_pool.waitForDone(10))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    if (const auto task = m_task; task && task->claim())
        finished(task);
}

void ReportExporter::finished(const std::shared_ptr<ReportTask>& task) {
    if (task != m_task)
        return;
    m_task.reset();
    m_progress.finish();
    const document::TaskOutcome<bool>& outcome = task->outcome();
    if (outcome.succeeded())
        emit written(m_path);
    else if (!outcome.cancelled)
        emit failed(outcome.error);
}

} // namespace geocover::gui
