// File → Export Report driven through the main window's own action (offscreen): the report is
// built in the background with the status bar's progress, written where the save dialog said,
// as PDF or, for an .html name, as XHTML; a project without viewpoints gives one clear error.

#include "gui/report_exporter.h"
#include "gui/task_progress.h"
#include "gui/window_actions.h"
#include "gui_fixtures.h"
#include "widgets/message_log.h"

#include <QFile>
#include <QProcess>
#include <QXmlStreamReader>

using namespace geocover::gui;

namespace {

int cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(GEOCOVER_BIN_DIR "/geocover-cli"), args);
    return p.waitForFinished(300000) && p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

QByteArray head(const QString& path, int bytes) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.read(bytes) : QByteArray();
}

} // namespace

class TestGuiReport : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    test::ScriptedPrompts m_prompts;
    QString path(const QString& name) const { return m_dir.filePath(name); }

    std::unique_ptr<MainWindow> openWindow(const QString& project) {
        auto window = std::make_unique<MainWindow>();
        window->setPrompts(m_prompts.prompts());
        window->resize(1200, 800);
        window->show();
        if (!window->openPath(project) || !window->waitForIdle())
            return nullptr;
        return window;
    }

    // Triggers File → Export Report with `file` as the dialog's answer and waits for it.
    void exportReport(MainWindow& w, const QString& file) {
        m_prompts.files.enqueue(file);
        w.actions().exportReport->trigger();
        auto* exporter = w.findChild<ReportExporter*>();
        QVERIFY(exporter);
        exporter->waitForFinished();
        QVERIFY(!w.taskProgress().isRunning());
    }

private slots:
    void initTestCase() {
        test::isolateSettings();
        QVERIFY(m_dir.isValid());
        const QString plate = test::writeSampleStl(m_dir, "flat-plate");
        QCOMPARE(cli({"project", "new", "--panel", plate, "--start", "0,0,0", "--criterion",
                      "indirect", "-o", path("plate.cppproj")}),
                 0);
        QCOMPARE(cli({"project", "run", path("plate.cppproj")}), 0);
        QCOMPARE(cli({"project", "new", "--panel", plate, "-o", path("empty.cppproj")}), 0);
    }

    void writesPdfInTheBackground() {
        auto window = openWindow(path("plate.cppproj"));
        QVERIFY(window);
        m_prompts.files.enqueue(path("report")); // no suffix: a PDF
        window->actions().exportReport->trigger();
        QVERIFY(window->taskProgress().isRunning());
        window->findChild<ReportExporter*>()->waitForFinished();
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QCOMPARE(head(path("report.pdf"), 5), QByteArray("%PDF-"));
        QVERIFY(window->messages().lines().join('\n').contains("report.pdf"));
    }

    void htmlNameWritesXhtml() {
        auto window = openWindow(path("plate.cppproj"));
        QVERIFY(window);
        exportReport(*window, path("report.html"));
        QVERIFY2(m_prompts.errors.isEmpty(), qPrintable(m_prompts.errors.join('\n')));
        QFile file(path("report.html"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        while (!xml.atEnd())
            xml.readNext();
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    }

    void nothingToReportIsOneMessage() {
        auto window = openWindow(path("empty.cppproj"));
        QVERIFY(window);
        m_prompts.errors.clear();
        exportReport(*window, path("empty.pdf"));
        QCOMPARE(m_prompts.errors.size(), 1);
        QVERIFY(m_prompts.errors.first().contains("no saved viewpoints"));
        QVERIFY(!QFile::exists(path("empty.pdf")));
    }
};

QTEST_MAIN(TestGuiReport)
#include "test_gui_report.moc"
