// `geocover-cli project new|info|run`: .cppproj projects through the same Document the GUI uses.
#include "cli_support.h"
#include "commands/commands.h"
#include "commands/reachable_options.h"
#include "commands/travel_command.h"
#include "document/document.h"
#include "document/file_hash.h"
#include "document/placement.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "host/plugin_coverage_planner_provider.h"
#include "host/plugin_criterion_provider.h"
#include "host/robot_loading.h"
#include "io/stl_writer.h"
#include "planning_options.h"
#include "samples/samples.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QTemporaryDir>
#include <cmath>

namespace geocover::cli {
namespace {

// One usage line a sub-command; `project --help` and a wrong sub-command show all four.
const char* const kNewUsage =
    "project new (--panel MESH | --sample NAME) [--units U] [--thickness MM] [--density F] "
    "[--start X,Y,Z]... [--angle DEG] [--criterion ID] [--param KEY=VALUE]... [--pf F] "
    "[--d0 MM] [--vfov DEG] [--width PX] [--height PX] [--search-angle DEG] [--flip-side] "
    "-o P.cppproj";
const char* const kInfoUsage = "project info P.cppproj";
const char* const kRunUsage =
    "project run P.cppproj [--auto [--criterion ID] [--param KEY=VALUE]... [--pf F] "
    "[--target-coverage F] [--coverage-planner ID] [--max-sets N] [--reachable]] [--d0 MM] "
    "[--vfov DEG] "
    "[--width PX] [--height PX] [--search-angle DEG] [--flip-side] [--units U] "
    "[-o OUT.cppproj]";
const char* const kExportUsage =
    "project export P.cppproj [--post ID] [--param KEY=VALUE]... [--planner ID] "
    "[--planner-param KEY=VALUE]... -o FILE";

QString allUsages() {
    return QString::fromLatin1(kNewUsage) + "\n       " + kInfoUsage + "\n       " + kRunUsage +
           "\n       " + kExportUsage;
}

QString sourceStatusName(document::SourceStatus s) {
    switch (s) {
    case document::SourceStatus::Unchanged:
        return QStringLiteral("unchanged");
    case document::SourceStatus::Changed:
        return QStringLiteral("changed");
    case document::SourceStatus::Missing:
        return QStringLiteral("missing");
    case document::SourceStatus::Unknown:
        return QStringLiteral("unknown");
    }
    return QStringLiteral("unknown");
}

QJsonValue panelInfo(const document::Document& d) {
    if (!d.hasPanel())
        return QJsonValue::Null;
    const geometry::PanelMesh& mesh = *d.panelMesh();
    const document::PanelData& panel = d.panel();
    const bool sample = panel.sourcePath.startsWith(QLatin1String("sample:"));
    return QJsonObject{
        {"file", panel.sourcePath},
        {"sha256", panel.sourceSha256},
        {"source_status",
         sample ? QStringLiteral("built-in")
                : sourceStatusName(document::sourceStatus(panel.sourcePath, panel.sourceSha256))},
        {"units", panel.units},
        {"triangles", static_cast<qint64>(mesh.faceCount())},
        {"vertices", static_cast<qint64>(mesh.vertexCount())},
        {"area_mm2", mesh.area()},
        {"bbox_min", toJson(mesh.bounds().min)},
        {"bbox_max", toJson(mesh.bounds().max)},
    };
}

QJsonObject cameraInfo(const planning::CameraModel& c) {
    return QJsonObject{{"width_px", c.widthPx},         {"height_px", c.heightPx},
                       {"vfov_deg", c.vfovDeg},         {"hfov_deg", c.hfovDeg()},
                       {"d0_mm", c.standoffMm},         {"pf", c.projectionFactor},
                       {"ph_mm", c.stepHorizontalMm()}, {"pv_mm", c.stepVerticalMm()}};
}

QJsonObject projectInfo(const document::Document& d, const QString& file) {
    QJsonArray sessions;
    for (const document::StartSession& s : d.sessions()) {
        QJsonValue start = QJsonValue::Null;
        if (s.start)
            start = QJsonObject{
                {"face", s.start->face},
                {"position", toJson(geometry::surfacePosition(*d.panelMesh(), *s.start))}};
        sessions.append(
            QJsonObject{{"id", idValue(s.id)},
                        {"start", start},
                        {"angle_deg", s.angleDeg},
                        {"pf", s.projectionFactor},
                        {"criterion", s.criterionId},
                        {"parameters", QJsonObject::fromVariantMap(s.criterionParameters)}});
    }
    QJsonArray sets;
    qint64 total = 0;
    for (const document::SavedSet& s : d.sets()) {
        total += static_cast<qint64>(s.nodeCount());
        sets.append(QJsonObject{{"id", idValue(s.id)},
                                {"name", s.name},
                                {"colour", s.colour.name()},
                                {"visible", s.visible},
                                {"session", idValue(s.session)},
                                {"criterion", s.origin.criterionId},
                                {"pf", s.origin.projectionFactor},
                                {"nodes", static_cast<qint64>(s.nodeCount())},
                                {"leaves", static_cast<qint64>(s.stats.leaves)}});
    }
    QJsonArray placement;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            placement.append(d.placement()(r, c));
    return QJsonObject{
        {"file", file},
        {"format_version",
         QString("%1.%2").arg(document::kProjectFormatMajor).arg(document::kProjectFormatMinor)},
        {"panel", panelInfo(d)},
        {"placement", placement},
        {"outer_side",
         d.outerSideFlipped() ? QStringLiteral("opposite") : QStringLiteral("normals")},
        {"camera", cameraInfo(d.camera())},
        {"search_angle_deg", d.planningSettings().searchAngleDeg},
        {"sessions", sessions},
        {"sets", sets},
        {"total_nodes", total},
        {"travel", QJsonObject{{"planner", d.travelSettings().plannerId}}},
        {"export", QJsonObject{{"post", d.exportSettings().postId}}},
    };
}

std::shared_ptr<const geometry::PanelMesh> samplePanel(const QString& name, double thickness,
                                                       double density) {
    samples::SampleOptions options;
    options.thickness = thickness;
    options.density = density;
    geometry::TriangleMesh mesh = samples::makeSample(name.toStdString(), options);
    geometry::cleanupMesh(mesh);
    return std::make_shared<const geometry::PanelMesh>(std::move(mesh));
}

int projectNew(CliContext& context, host::PluginCriterionProvider& criteria) {
    QCommandLineParser parser;
    PlanningOptions planning;
    planning.addTo(parser);
    const QCommandLineOption panel("panel", "Panel file to import.", "MESH");
    const QCommandLineOption sample("sample", "Built-in sample panel instead.", "NAME");
    const QCommandLineOption thickness("thickness", "Sample as a solid of this thickness.", "MM",
                                       "0");
    const QCommandLineOption density("density", "Sample triangle density factor.", "F", "1");
    const QCommandLineOption start("start", "A start session here (repeatable).", "X,Y,Z");
    const QCommandLineOption angle("angle", "Start direction of the sessions.", "DEG", "0");
    const QCommandLineOption output(QStringList{"o", "output"}, "Project to write.", "P.cppproj");
    parser.addOptions({panel, sample, thickness, density, start, angle, output});
    parseOrThrow(parser, context.arguments(), 2, QString::fromLatin1(kNewUsage));
    if (parser.isSet(panel) == parser.isSet(sample))
        throw UsageError("project new: give either --panel or --sample\nusage: " +
                         QString::fromLatin1(kNewUsage));
    if (!parser.isSet(output))
        throw UsageError("project new: -o P.cppproj is required\nusage: " +
                         QString::fromLatin1(kNewUsage));

    document::Document d(&criteria);
    if (parser.isSet(panel)) {
        const QString path = QFileInfo(parser.value(panel)).absoluteFilePath();
        LoadedPanel loaded = loadPanel(context, path, planning.units(parser));
        const QString units = loaded.units.startsWith(QLatin1String("mm ("))
                                  ? QStringLiteral("mm")
                                  : planning.units(parser);
        d.importPanel(std::shared_ptr<const geometry::PanelMesh>(std::move(loaded.mesh)), path,
                      units, document::sha256OfFile(path));
    } else {
        d.importPanel(samplePanel(parser.value(sample),
                                  parseNumber(parser.value(thickness), "thickness"),
                                  parseNumber(parser.value(density), "density")),
                      "sample:" + parser.value(sample), QStringLiteral("mm"), QString());
    }
    d.setCamera(planning.camera(parser));
    d.setPlanningSettings(document::PlanningSettings{planning.searchAngleDeg(parser)});
    d.setOuterSideFlipped(planning.flipSide(parser));
    const double startAngle = parseNumber(parser.value(angle), "angle");
    for (const QString& text : parser.values(start)) {
        const geometry::Vec3 p = parseVec3(text, "start");
        const document::SessionId s = d.addSession(geometry::locateOnSurface(*d.panelMesh(), p));
        d.setStartAngle(s, startAngle);
        d.setCriterion(s, planning.criterionId(parser),
                       planning.criterionParameters(context, parser));
    }
    d.save(parser.value(output));
    printJson(projectInfo(d, d.filePath()));
    return kExitOk;
}

int projectInfoCommand(CliContext& context, host::PluginCriterionProvider& criteria) {
    QCommandLineParser parser;
    parseOrThrow(parser, context.arguments(), 3, QString::fromLatin1(kInfoUsage));
    document::Document d(&criteria);
    d.load(parser.positionalArguments().at(2));
    printJson(projectInfo(d, d.filePath()));
    return kExitOk;
}

QJsonObject runAuto(CliContext& context, document::Document& d, const QCommandLineParser& parser,
                    const PlanningOptions& planning, const QCommandLineOption& target,
                    const QCommandLineOption& maxSets, const QCommandLineOption& planner,
                    const QCommandLineOption& reachable) {
    document::AutoCoverageRequest request;
    request.plannerId = parser.value(planner);
    request.criterionId = planning.criterionId(parser);
    request.criterionParameters = planning.criterionParameters(context, parser);
    request.projectionFactor = parseNumber(parser.value("pf"), "pf");
    request.targetCoverage = parseNumber(parser.value(target), "target-coverage");
    if (parser.isSet(maxSets)) // the geodesic planner's; another planner names it unknown
        request.plannerParameters.insert("max_sets", parser.value(maxSets));
    request.reachableOnly = parser.isSet(reachable); // the project's own cell
    QObject::connect(&d, &document::Document::autoCoverageProgress, [](double, double covered) {
        if (covered >= 0.0)
            printMessage(QString("auto: %1% of the coverable zone").arg(covered * 100, 0, 'f', 1));
    });
    d.requestAutoCoverage(request);
    d.waitForAutoCoverage();
    const document::AutoCoverageOutcome& outcome = d.lastAutoCoverage();
    if (!outcome.finished)
        throw InputError(("automatic coverage: " + outcome.message).toStdString());
    QJsonObject out{{"planner", request.plannerId},
                    {"sets_added", outcome.setsAdded},
                    {"viewpoints_added", outcome.viewpointsAdded},
                    {"coverage", outcome.coverage.coverage},
                    {"coverable_coverage", outcome.coverage.coverableCoverage},
                    {"stop_reason", outcome.message}};
    if (outcome.lowerBound >= 0.0)
        out.insert("lower_bound", outcome.lowerBound);
    if (outcome.reachable)
        out.insert("reachability",
                   reachabilityJson(*outcome.reachable, d.cell()->robotName(), d.hasPanel()));
    return out;
}

int projectRun(CliContext& context, host::PluginCriterionProvider& criteria) {
    QCommandLineParser parser;
    PlanningOptions planning;
    planning.addTo(parser);
    const QCommandLineOption autoCover("auto", "Then cover the rest automatically.");
    const QCommandLineOption target(
        "target-coverage", "Automatic: fraction of the coverable zone to see.", "F", "0.995");
    const QCommandLineOption maxSets("max-sets", "Automatic, geodesic: most grid sets to add.",
                                     "N");
    const QCommandLineOption planner("coverage-planner",
                                     "Automatic: the coverage planner plugin (geodesic, "
                                     "optimise, ...).",
                                     "ID", "geodesic");
    const QCommandLineOption output(QStringList{"o", "output"}, "Write here instead.",
                                    "OUT.cppproj");
    const QCommandLineOption reachable("reachable",
                                       "Automatic: only viewpoints the project's robot cell "
                                       "reaches, collision-free.");
    parser.addOptions({autoCover, target, maxSets, planner, reachable, output});
    parseOrThrow(parser, context.arguments(), 3, QString::fromLatin1(kRunUsage));
    const QString input = parser.positionalArguments().at(2);
    const host::PluginCoveragePlannerProvider planners(context.plugins());
    const host::PluginRobotProvider robots(context.plugins(),
                                           host::robotDirs(QCoreApplication::applicationDirPath()));
    document::Document d(&criteria);
    d.setCoveragePlannerProvider(&planners);
    d.setRobotProvider(&robots); // --reachable: the project's cell
    d.load(input);

    // One session after the other, as a user would: each preview sees the sets saved before it.
    QJsonArray sessions;
    std::vector<document::SessionId> ids;
    for (const document::StartSession& s : d.sessions())
        ids.push_back(s.id);
    for (document::SessionId id : ids) {
        QJsonObject result{{"id", idValue(id)}};
        d.requestPreview(id);
        d.waitForPreview();
        const document::Preview& preview = d.preview(id);
        if (preview.state == document::PreviewState::Ready) {
            try {
                const document::SetId set = d.savePreview(id);
                result.insert("set", idValue(set));
                result.insert("nodes", static_cast<qint64>(d.set(set)->nodeCount()));
                result.insert("elapsed_ms", d.set(set)->stats.elapsedMs);
            } catch (const InputError& e) { // e.g. every viewpoint is in a set already
                result.insert("error", QString::fromStdString(e.what()));
                printMessage(QString("session %1: %2").arg(idValue(id)).arg(e.what()));
            }
        } else {
            result.insert("error", preview.error.isEmpty() ? QStringLiteral("no start point")
                                                           : preview.error);
            printMessage(QString("session %1: %2").arg(idValue(id)).arg(result.value("error").toString()));
        }
        sessions.append(result);
    }
    QJsonObject run{{"sessions", sessions}};
    if (parser.isSet(autoCover))
        run.insert("auto",
                   runAuto(context, d, parser, planning, target, maxSets, planner, reachable));
    d.save(parser.isSet(output) ? parser.value(output) : input);
    QJsonObject out = projectInfo(d, d.filePath());
    out.insert("run", run);
    printJson(out);
    return kExitOk;
}

// Export goes through `export` itself: the saved sets as a plan (world frame) and the placed
// panel as STL in a temporary folder, the project's planner and post-processor by default.
int projectExport(CliContext& context, host::PluginCriterionProvider& criteria) {
    QCommandLineParser parser;
    const QCommandLineOption post("post", "Post-processor (default: the project's).", "ID");
    const QCommandLineOption param("param", "Post-processor parameter (repeatable).", "KEY=VALUE");
    const QCommandLineOption planner("planner", "Travel planner (default: the project's).", "ID");
    const QCommandLineOption plannerParam("planner-param", "Planner parameter (repeatable).",
                                          "KEY=VALUE");
    const QCommandLineOption output(QStringList{"o", "output"}, "Main program file.", "FILE");
    parser.addOptions({post, param, planner, plannerParam, output});
    parseOrThrow(parser, context.arguments(), 3, QString::fromLatin1(kExportUsage));
    if (!parser.isSet(output))
        throw UsageError("project export: -o FILE is required\nusage: " +
                         QString::fromLatin1(kExportUsage));
    const QString input = parser.positionalArguments().at(2);
    document::Document d(&criteria);
    d.load(input);
    if (d.sets().empty())
        throw InputError((input + ": the project has no saved sets to export").toStdString());

    QTemporaryDir scratch;
    if (!scratch.isValid())
        throw InputError("project export: cannot create a temporary folder");
    geometry::TriangleMesh placed = d.panelMesh()->mesh();
    for (geometry::Vec3& p : placed.positions)
        p = document::placePoint(d.placement(), p);
    const QString meshFile = scratch.filePath("panel.stl");
    io::writeStlBinary(placed, meshFile.toStdString());
    document::Plan plan = d.plan(document::PlanFrame::World);
    plan.meshFile = QStringLiteral("panel.stl");
    const QString planFile = scratch.filePath("plan.json");
    document::writePlanFile(plan, planFile);

    const QStringList plannerParams =
        parameterAssignments(d.travelSettings().parameters, parser.values(plannerParam));
    QStringList args{
        "export",    planFile,
        "--post",    parser.isSet(post) ? parser.value(post) : d.exportSettings().postId,
        "--planner", parser.isSet(planner) ? parser.value(planner) : d.travelSettings().plannerId,
        "-o",        QFileInfo(parser.value(output)).absoluteFilePath()};
    for (const QString& a :
         parameterAssignments(d.exportSettings().parameters, parser.values(param)))
        args << "--param" << a;
    for (const QString& a : plannerParams)
        args << "--planner-param" << a;
    CliContext exportContext(args);
    return runExportCommand(exportContext);
}

} // namespace

int runProjectCommand(CliContext& context) {
    const QStringList& args = context.arguments();
    const QString sub = args.size() > 1 ? args.at(1) : QString();
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h"))
        showHelp("usage: geocover-cli " + allUsages() +
                 "\n`geocover-cli project SUBCOMMAND --help` lists the options of each.\n");
    host::PluginCriterionProvider criteria(context.plugins());
    if (sub == QLatin1String("new"))
        return projectNew(context, criteria);
    if (sub == QLatin1String("info"))
        return projectInfoCommand(context, criteria);
    if (sub == QLatin1String("run"))
        return projectRun(context, criteria);
    if (sub == QLatin1String("export"))
        return projectExport(context, criteria);
    throw UsageError("project: expected new, info, run or export" +
                     (sub.isEmpty() ? QString() : ", not '" + sub + "'") +
                     "\nusage: " + allUsages());
}

} // namespace geocover::cli
