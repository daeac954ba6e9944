// `geocover-cli report P.cppproj -o report.pdf`: the inspection plan report (app/report).
#include "cli_support.h"
#include "commands/commands.h"
#include "document/document.h"
#include "document/file_hash.h"
#include "geometry/error.h"
#include "host/plugin_manager.h"
#include "host/robot_loading.h"
#include "report/plugin_entries.h"
#include "report/report_writer.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cstdio>

namespace geocover::cli {

namespace {

/// A project with a robot cell: its viewpoints' reachability for the report's table. A robot
/// that cannot be loaded is said on stderr and the report says the cell was not checked.
void checkReachability(document::Document& project) {
    if (!project.cell() || project.sets().empty())
        return;
    try {
        project.requestReachability();
        project.waitForRobotJob();
    } catch (const InputError& e) {
        std::fprintf(stderr, "report: the robot cell is not checked: %s\n", e.what());
    }
}

/// A project with a robot cell and a travel path: the program the cell runs over it, simulated
/// as the workstation does, for the report's robot program figures. A path out of date or a
/// robot that cannot be loaded is said on stderr and the report says it was not simulated.
void simulateProgram(document::Document& project) {
    if (!project.cell() || project.travelSettings().result.isEmpty() || !project.hasPanel())
        return;
    const QMetaObject::Connection failed = QObject::connect(
        &project, &document::Document::simulationFinished, [](bool ok, const QString& why) {
            if (!ok)
                std::fprintf(stderr, "report: the robot program is not simulated: %s\n",
                             qPrintable(why));
        });
    try {
        project.requestSimulation();
        project.waitForSimulation();
    } catch (const InputError& e) {
        std::fprintf(stderr, "report: the robot program is not simulated: %s\n", e.what());
    }
    QObject::disconnect(failed);
}

} // namespace

int runReportCommand(CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption output(QStringList{"o", "output"}, "Report to write.", "FILE");
    const QCommandLineOption html("html", "Write stand-alone XHTML instead of PDF.");
    const QCommandLineOption program("program",
                                     "An exported program file to list with its SHA-256 "
                                     "(repeatable).",
                                     "FILE");
    parser.addOptions({output, html, program});
    const QString usage = QStringLiteral("report P.cppproj -o FILE [--html] [--program FILE]...");
    parseOrThrow(parser, context.arguments(), 2, usage);
    if (!parser.isSet(output))
        throw UsageError("report: -o FILE is required\nusage: " + usage);

    host::PluginRobotProvider robots(context.plugins(),
                                     host::robotDirs(QCoreApplication::applicationDirPath()));
    document::Document project;
    project.load(parser.positionalArguments().at(1));
    project.setRobotProvider(&robots);
    checkReachability(project);
    simulateProgram(project);
    report::ReportContext about;
    about.programVersion = QStringLiteral(GEOCOVER_VERSION);
    about.generated = report::generatedNow();
    about.plugins = report::pluginEntries(context.plugins().plugins());
    for (const QString& file : parser.values(program))
        about.programs.push_back({QFileInfo(file).fileName(), document::sha256OfFile(file)});

    const report::ReportData data = report::buildReport(report::snapshotOf(project), about);
    const QString path = parser.value(output);
    if (parser.isSet(html))
        report::writeReportHtml(data, path);
    else
        report::writeReportPdf(data, path);
    printJson(QJsonObject{
        {"report", path},
        {"format", parser.isSet(html) ? "html" : "pdf"},
        {"coverage", data.coverage.coverage},
        {"coverable_coverage", data.coverage.coverableCoverage},
        {"viewpoints", static_cast<qint64>(data.coverage.viewpoints)},
        {"uncovered_regions", static_cast<qint64>(data.coverage.uncovered.size())},
        {"uncoverable_regions", static_cast<qint64>(data.coverage.uncoverable.size())},
    });
    return kExitOk;
}

} // namespace geocover::cli
