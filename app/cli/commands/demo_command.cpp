// The headless demo: what `packaging/run.sh` shows when there is no display. It runs the whole
// job an inspection engineer would on a reference panel — a project, automatic coverage, the
// robot program, the report — each step as the real `geocover-cli` command in a child process
// (so what it shows is exactly what those commands do, and the user sees the commands to repeat
// it), and first walks a few straightest geodesics on the panel in process.

#include "cli_support.h"
#include "commands/commands.h"
#include "geometry/error.h"
#include "geometry/geodesic_trace.h"
#include "geometry/surface_point.h"
#include "samples/samples.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QProcess>
#include <cmath>

namespace geocover::cli {
namespace {

QJsonObject traceSummary(const geometry::PanelMesh& mesh, const geometry::SurfacePoint& start,
                         const geometry::Vec3& direction, double length) {
    QElapsedTimer timer;
    timer.start();
    const geometry::TraceResult result = geometry::traceGeodesic(mesh, start, direction, length);
    const double micros = static_cast<double>(timer.nsecsElapsed()) / 1000.0;
    return QJsonObject{
        {"direction", toJson(direction)},
        {"length_mm", length},
        {"status", result.status == geometry::TraceStatus::Completed ? "completed" : "boundary"},
        {"end", toJson(result.end)},
        {"surface_length_mm", result.surfaceLength},
        {"faces_crossed", static_cast<qint64>(result.facesCrossed)},
        {"elapsed_us", micros},
    };
}

/// The panel, and geodesics from where a ray straight down through its middle meets it (the
/// paper's start) in four directions.
QJsonObject panelAndGeodesics(const QString& name) {
    geometry::TriangleMesh raw = samples::makeSample(name.toStdString());
    geometry::cleanupMesh(raw);
    const geometry::PanelMesh mesh(std::move(raw));
    const geometry::Vec3 centre = mesh.bounds().center();
    const geometry::SurfacePoint start =
        geometry::locateOnSurface(mesh, {centre.x(), centre.y(), mesh.bounds().max.z() + 1.0});
    QJsonArray traces;
    for (const geometry::Vec3& dir : {geometry::Vec3(1, 0, 0), geometry::Vec3(0, 1, 0),
                                      geometry::Vec3(1, 1, 0), geometry::Vec3(-1, 0, 0)})
        traces.append(traceSummary(mesh, start, dir, 500.0));
    return QJsonObject{
        {"sample", name},
        {"triangles", static_cast<qint64>(mesh.faceCount())},
        {"area_mm2", mesh.area()},
        {"boundary_loops", static_cast<qint64>(mesh.topology().boundaryLoopCount())},
        {"start", toJson(geometry::surfacePosition(mesh, start))},
        {"start_normal", toJson(geometry::tessellationNormal(mesh, start))},
        {"traces", traces},
    };
}

/// Runs the demo's steps as child `geocover-cli` processes in one folder.
class DemoSteps {
public:
    explicit DemoSteps(QDir dir)
        : m_dir(std::move(dir)) {}

    /// Runs `geocover-cli arguments...` in the folder and returns its JSON output; a step that
    /// fails ends the demo with its own message.
    QJsonObject run(const QStringList& arguments) {
        const QString shown = QStringLiteral("geocover-cli ") + arguments.join(QLatin1Char(' '));
        printMessage(QStringLiteral("demo: $ ") + shown);
        QProcess process;
        process.setWorkingDirectory(m_dir.absolutePath());
        QElapsedTimer timer;
        timer.start();
        process.start(QCoreApplication::applicationFilePath(), arguments);
        // Generous: each step takes seconds; a hung child must still not hang the demo.
        const bool finished = process.waitForFinished(10 * 60 * 1000);
        const double seconds = static_cast<double>(timer.elapsed()) / 1000.0;
        if (!finished || process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
            const QString why = QString::fromLocal8Bit(process.readAllStandardError()).trimmed();
            process.kill();
            throw InputError(
                ("demo: step '" + shown + "' failed" + (why.isEmpty() ? QString() : ": " + why))
                    .toStdString());
        }
        const QJsonDocument output = QJsonDocument::fromJson(process.readAllStandardOutput());
        m_steps.append(QJsonObject{{"command", shown}, {"seconds", seconds}});
        return output.object();
    }

    QString file(const QString& name) const { return m_dir.absoluteFilePath(name); }
    const QJsonArray& steps() const { return m_steps; }

private:
    QDir m_dir;
    QJsonArray m_steps;
};

QString percent(double fraction) {
    return QString::number(100.0 * fraction, 'f', 2) + QStringLiteral(" %");
}

} // namespace

int runDemoCommand(CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption sample("sample", "Reference panel to run on.", "NAME",
                                    "cylinder-cutouts");
    const QCommandLineOption dirOption("dir",
                                       "Folder for the project, program and report (made when "
                                       "missing; the demo's files in it are replaced).",
                                       "DIR", "geocover-demo");
    parser.addOptions({sample, dirOption});
    parseOrThrow(parser, context.arguments(), 1,
                 QStringLiteral("demo [--sample NAME] [--dir DIR]"));
    const QString name = parser.value(sample);
    if (!samples::isSampleName(name.toStdString())) {
        QStringList known;
        for (const samples::SampleInfo& info : samples::sampleCatalog())
            known << QString::fromStdString(info.name);
        throw InputError(
            ("demo: --sample: unknown panel '" + name + "' (known: " + known.join(", ") + ")")
                .toStdString());
    }
    const QString dirPath = parser.value(dirOption);
    if (QFileInfo(dirPath).exists() && !QFileInfo(dirPath).isDir())
        throw InputError(("demo: --dir: '" + dirPath + "' is a file, not a folder").toStdString());
    if (!QDir().mkpath(dirPath))
        throw InputError(("demo: --dir: cannot make the folder '" + dirPath + "'").toStdString());

    printMessage("demo: building the '" + name + "' reference panel and walking geodesics on it");
    QJsonObject summary = panelAndGeodesics(name);

    DemoSteps steps{QDir(dirPath)};
    printMessage("demo: the steps, as you would type them in " + QDir(dirPath).absolutePath() +
                 ":");
    const QString project = QStringLiteral("demo.cppproj");
    steps.run({"project", "new", "--sample", name, "-o", project});
    const QJsonObject ran = steps.run({"project", "run", project, "--auto"});
    const QJsonObject automatic = ran["run"].toObject()["auto"].toObject();
    const QJsonObject program = steps.run(
        {"export", project, "--post", "kuka-krl", "--record", "-o", QStringLiteral("INSPECT.src")});
    const QJsonObject report = steps.run({"report", project, "-o", QStringLiteral("report.pdf")});

    printMessage(QStringLiteral("demo: %1 viewpoints see %2 of the coverable zone (%3); path "
                                "%4 m, cycle %5 s; files in %6")
                     .arg(automatic["viewpoints_added"].toInt())
                     .arg(percent(automatic["coverable_coverage"].toDouble()),
                          automatic["stop_reason"].toString())
                     .arg(program["length_mm"].toDouble() / 1000.0, 0, 'f', 1)
                     .arg(program["cycle_time_s"].toDouble(), 0, 'f', 0)
                     .arg(QDir(dirPath).absolutePath()));
    printMessage(QStringLiteral("demo: open it in the workstation with: geocover ") +
                 steps.file(project));

    summary["dir"] = QDir(dirPath).absolutePath();
    summary["project"] = steps.file(project);
    summary["coverage"] = automatic;
    summary["program"] = program;
    summary["report"] = steps.file(report["report"].toString());
    summary["steps"] = steps.steps();
    printJson(summary);
    return kExitOk;
}

} // namespace geocover::cli
