// `geocover-cli results`: reruns the paper's experiments (§5) on the built-in reference panels
// with both criteria at pf 1.1 and 0.9, plus the automatic mode, and writes the comparison table
// (docs/results.md in the repository is its output).

#include "cli_support.h"
#include "commands/commands.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"
#include "host/plugin_lookup.h"
#include "io/mesh_reader.h"
#include "planning/auto_coverage.h"
#include "planning/coverage_model.h"
#include "planning/inspection_zone.h"
#include "planning/optimised_coverage.h"
#include "planning/travel_path.h"
#include "planning_options.h"
#include "pluginapi/criterion_plugin.h"
#include "pluginapi/parameter_schema.h"
#include "samples/samples.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTextStream>


namespace geocover::cli {
namespace {

struct PaperFigures {
    const char* panel;
    const char* indirect;
    const char* direct;
};

// The node counts the paper reports at pf 1.1.
constexpr PaperFigures kPaper[] = {
    {"cylinder-cutouts", "172 (2 starts)", "161 (1 start)"},
    {"cylinder-cutouts-concave", "164 (2 starts)", "—"},
    {"octant", "corners left uncovered (1 start)", "—"},
    {"octant-concave", "97 (2 starts)", "95 (1 start)"},
    {"hemisphere", "404 (6+ starts)", "421 (1 start)"},
    {"nose-cone", "90 (3 starts)", "97"},
    {"saddle", "top left uncovered (2 starts)", "large patches uncovered"},
    {"flat-plate", "—", "—"},
};

QString paperFigure(const std::string& panel, const QString& criterion) {
    for (const PaperFigures& p : kPaper)
        if (panel == p.panel)
            return QString::fromUtf8(criterion == "direct" ? p.direct : p.indirect);
    return QStringLiteral("—");
}

struct Row {
    QString panel, method;
    double pf = 0;
    std::size_t starts = 0, nodes = 0;
    double coverage = 0, overlap = 0, planningMs = 0, ideal = 0;
    QString paper;
};

// The paper's start: the panel's top, straight above the middle of its footprint on the floor
// (the paper casts a ray up the z axis). Where that top is a singular point — the nose cone's
// tip, where no grid can grow — the start moves to the side of the panel, half-way up, facing
// the viewer (−Y), as the paper's nose-cone figures do.
geometry::SurfacePoint paperStart(const geometry::PanelMesh& mesh, bool side) {
    const geometry::Aabb& box = mesh.bounds();
    const geometry::Vec3 c = box.center();
    const geometry::Vec3 origin = side ? geometry::Vec3(c.x(), box.min.y() - 100.0, c.z())
                                       : geometry::Vec3(c.x(), c.y(), box.max.z() + 100.0);
    const geometry::Vec3 dir = side ? geometry::Vec3(0, 1, 0) : geometry::Vec3(0, 0, -1);
    if (auto hit = mesh.rayCaster().intersect(origin, dir))
        return geometry::classifySurfacePoint(mesh, hit->face, hit->u, hit->v);
    return geometry::locateOnSurface(mesh, c);
}

Row runMethod(const std::string& panel, const geometry::PanelMesh& mesh,
              const planning::StoppageCriterion& criterion, const QString& id, double pf,
              bool automatic) {
    planning::AutoCoverageOptions options;
    options.insertion.camera.projectionFactor = pf;
    options.targetCoverage = 0.99;
    options.maxSets = id == "direct" && !automatic ? 1 : 12;
    std::vector<planning::Node> existing;
    std::size_t starts = 0;
    double planningMs = 0.0;
    if (!automatic) {
        planning::StartSpec start;
        start.point = paperStart(mesh, false);
        planning::InsertionResult first = planning::insertNodes(
            mesh, start, criterion, planning::SavedNodeIndex{}, options.insertion);
        if (first.nodes.size() <= 1) {
            start.point = paperStart(mesh, true);
            first = planning::insertNodes(mesh, start, criterion, planning::SavedNodeIndex{},
                                          options.insertion);
        }
        planningMs += first.stats.elapsedMs;
        existing = std::move(first.nodes);
        starts = 1;
        options.maxSets -= 1;
    }
    planning::AutoCoverageResult more;
    if (options.maxSets > 0) {
        more = planning::autoCover(mesh, criterion, existing, options);
        for (const planning::AutoSet& s : more.sets) {
            planningMs += s.insertion.stats.elapsedMs;
            existing.insert(existing.end(), s.insertion.nodes.begin(), s.insertion.nodes.end());
        }
        starts += more.sets.size();
    }
    std::vector<planning::ViewpointPose> poses;
    for (const planning::Node& n : existing)
        poses.push_back(n.viewpoint);
    const planning::CoverageResult coverage =
        planning::evaluateCoverage(mesh, poses, options.insertion.camera, options.coverage);
    const planning::CameraModel& camera = options.insertion.camera;
    Row row;
    row.panel = QString::fromStdString(panel);
    row.method = automatic ? "auto (" + id + ")" : id;
    row.pf = pf;
    row.starts = starts;
    row.nodes = existing.size();
    row.coverage = coverage.coverage;
    row.overlap = coverage.meanOverlap;
    row.planningMs = planningMs;
    row.ideal = mesh.area() / (camera.footprintWidthMm() * camera.footprintHeightMm());
    row.paper = automatic || pf != 1.1 ? QStringLiteral("") : paperFigure(panel, id);
    return row;
}

QString markdown(const std::vector<Row>& rows) {
    QString out;
    QTextStream s(&out);
    s << "| panel | method | pf | starts | nodes | coverage | mean overlap | planning ms | "
         "paper (pf 1.1) | ideal |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows)
        s << "| " << r.panel << " | " << r.method << " | " << r.pf << " | " << r.starts << " | "
          << r.nodes << " | " << QString::number(100.0 * r.coverage, 'f', 1) << "% | "
          << QString::number(r.overlap, 'f', 2) << " | " << QString::number(r.planningMs, 'f', 2)
          << " | " << r.paper << " | " << QString::number(r.ideal, 'f', 0) << " |\n";
    return out;
}

// --- Complete coverage, side by side -----------------------------------------------------------

struct CompleteRow {
    QString panel, method;
    std::size_t viewpoints = 0;
    double coverage = 0, coverable = 0, ideal = 0, bound = -1, overlap = 0, lengthM = 0,
           cycleS = 0, planningS = 0;
};

// Travel over the plan's sets by the boustrophedon order (the grid's (i, j); a gap-fill or
// singles set is one row in its nearest-neighbour order), default moves.
void measureTravel(const std::vector<std::vector<planning::Node>>& sets, CompleteRow& row) {
    std::vector<planning::TravelStop> stops;
    for (std::size_t s = 0; s < sets.size(); ++s)
        for (const planning::Node& n : sets[s])
            stops.push_back({static_cast<int>(s), n.index, n.viewpoint});
    const planning::TravelPath path = planning::buildTravelPath(
        planning::boustrophedonOrder(stops, {}), planning::MoveSettings{});
    row.lengthM = path.lengthMm / 1000.0;
    row.cycleS = path.cycleTimeS;
}

CompleteRow completeRow(const QString& panel, const QString& method,
                        const planning::CoverageModel& model,
                        const std::vector<std::vector<planning::Node>>& sets,
                        const planning::CoverageResult& coverage, double seconds) {
    CompleteRow row;
    row.panel = panel;
    row.method = method;
    for (const auto& s : sets)
        row.viewpoints += s.size();
    row.coverage = coverage.coverage;
    row.coverable = coverage.coverableCoverage;
    const planning::CameraModel& c = model.camera();
    row.ideal = coverage.areaMm2 / (c.footprintWidthMm() * c.footprintHeightMm());
    row.overlap = coverage.meanOverlap;
    row.planningS = seconds;
    measureTravel(sets, row);
    return row;
}

// The three methods on one panel: the paper's geodesic grids (automatic starts, pf 0.9, no
// gap filling), the grids completed by gap filling, and the optimiser.
void compareMethods(const QString& panel, const geometry::PanelMesh& mesh,
                    const planning::StoppageCriterion& criterion, std::vector<CompleteRow>& rows) {
    planning::CoverageOptions coverageOptions;
    coverageOptions.faceMask = planning::defaultInspectionZone(mesh);
    planning::AutoCoverageOptions options;
    options.insertion.camera.projectionFactor = 0.9;
    options.targetCoverage = 0.995;
    const planning::CoverageModel model(mesh, options.insertion.camera, coverageOptions);
    const auto nodesOf = [](const std::vector<planning::AutoSet>& sets) {
        std::vector<std::vector<planning::Node>> out;
        for (const planning::AutoSet& s : sets)
            out.push_back(s.insertion.nodes);
        return out;
    };
    const planning::AutoCoverageResult grids = planning::autoCover(model, criterion, {}, options);
    rows.push_back(completeRow(panel, "geodesic grids (pf 0.9)", model, nodesOf(grids.sets),
                               grids.coverage, grids.elapsedMs / 1000.0));
    const planning::CompleteCoverageResult complete =
        planning::completeCoverage(model, criterion, {}, options);
    auto completeSets = nodesOf(complete.grids.sets);
    completeSets.push_back(complete.gapFill);
    rows.push_back(completeRow(panel,
                               QString("geodesic + gap filling (grid pf %1)").arg(complete.gridPf),
                               model, completeSets, complete.coverage,
                               complete.elapsedMs / 1000.0));
    planning::OptimiseOptions optimise;
    optimise.insertion = options.insertion;
    optimise.targetCoverage = options.targetCoverage;
    const planning::OptimiseResult opt =
        planning::optimiseCoverage(model, criterion, {}, optimise);
    std::vector<std::vector<planning::Node>> optSets;
    for (const planning::OptimisedSet& s : opt.sets)
        optSets.push_back(s.nodes);
    rows.push_back(completeRow(panel, "optimiser", model, optSets, opt.coverage,
                               opt.elapsedMs / 1000.0));
    for (std::size_t k = rows.size() - 3; k < rows.size(); ++k)
        rows[k].bound = opt.lowerBound;
}

QString completeMarkdown(const std::vector<CompleteRow>& rows) {
    QString out;
    QTextStream s(&out);
    s << "| panel | method | viewpoints | zone coverage | coverable coverage | × ideal | "
         "× lower bound | mean overlap | path m | cycle s | planning s |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const CompleteRow& r : rows)
        s << "| " << r.panel << " | " << r.method << " | " << r.viewpoints << " | "
          << QString::number(100.0 * r.coverage, 'f', 2) << "% | "
          << QString::number(100.0 * r.coverable, 'f', 2) << "% | "
          << QString::number(r.viewpoints / r.ideal, 'f', 2) << " | "
          << (r.bound > 0 ? QString::number(r.viewpoints / r.bound, 'f', 2) : QString("—"))
          << " | " << QString::number(r.overlap, 'f', 2) << " | "
          << QString::number(r.lengthM, 'f', 1) << " | " << QString::number(r.cycleS, 'f', 0)
          << " | " << QString::number(r.planningS, 'f', 2) << " |\n";
    return out;
}

// Replaces the text between `<!-- NAME:begin -->` and `<!-- NAME:end -->` (appending the
// markers when missing), keeping the prose around them.
QString replaceBetween(QString document, const QString& name, const QString& table) {
    const QString begin = "<!-- " + name + ":begin -->\n";
    const QString end = "<!-- " + name + ":end -->";
    if (!document.contains(begin) || !document.contains(end))
        document += "\n" + begin + end + "\n";
    const qsizetype from = document.indexOf(begin) + begin.size();
    document.replace(from, document.indexOf(end) - from, table);
    return document;
}

} // namespace

int runResultsCommand(CliContext& context) {
    QCommandLineParser parser;
    const QCommandLineOption output(QStringList{"o", "output"}, "Markdown table to write.", "FILE");
    const QCommandLineOption real("real", "Also compare on this mesh, in metres (repeatable).",
                                  "MESH");
    const QCommandLineOption paperOnly("paper-only", "Only the paper's experiments.");
    parser.addOptions({output, real, paperOnly});
    parseOrThrow(parser, context.arguments(), 1,
                 QStringLiteral("results [--real MESH]... [--paper-only] [-o FILE.md]"));
    std::vector<Row> rows;
    for (const samples::SampleInfo& info : samples::sampleCatalog()) {
        printMessage("results: " + QString::fromStdString(info.name));
        geometry::TriangleMesh raw = samples::makeSample(info.name);
        geometry::cleanupMesh(raw);
        const geometry::PanelMesh mesh(std::move(raw));
        for (const QString& id : {QStringLiteral("indirect"), QStringLiteral("direct")}) {
            const auto& plugin =
                host::pluginById<pluginapi::CriterionPlugin>(context.plugins(), id);
            const auto criterion = plugin.create(pluginapi::withDefaults(plugin.parameters()));
            for (double pf : {1.1, 0.9})
                rows.push_back(runMethod(info.name, mesh, *criterion, id, pf, false));
            rows.push_back(runMethod(info.name, mesh, *criterion, id, 0.9, true));
        }
    }
    const QString table = markdown(rows);
    std::vector<CompleteRow> complete;
    if (!parser.isSet(paperOnly)) {
        const auto& plugin =
            host::pluginById<pluginapi::CriterionPlugin>(context.plugins(), u"direct");
        const auto criterion = plugin.create(pluginapi::withDefaults(plugin.parameters()));
        for (const samples::SampleInfo& info : samples::sampleCatalog()) {
            printMessage("results: complete coverage on " + QString::fromStdString(info.name));
            geometry::TriangleMesh raw = samples::makeSample(info.name);
            geometry::cleanupMesh(raw);
            const geometry::PanelMesh mesh(std::move(raw));
            compareMethods(QString::fromStdString(info.name), mesh, *criterion, complete);
        }
        for (const QString& file : parser.values(real)) {
            printMessage("results: complete coverage on " + file);
            const LoadedPanel panel = loadPanel(context, file, QStringLiteral("m"));
            compareMethods(QFileInfo(file).fileName(), *panel.mesh, *criterion, complete);
        }
    }
    const QString completeTable = completeMarkdown(complete);
    if (parser.isSet(output)) {
        // Only the generated tables between the markers are replaced: the prose around them,
        // which explains the figures, is kept.
        QString document;
        if (QFile old(parser.value(output)); old.open(QIODevice::ReadOnly))
            document = QString::fromUtf8(old.readAll());
        document = replaceBetween(document, "results", table);
        if (!complete.empty())
            document = replaceBetween(document, "complete", completeTable);
        QSaveFile file(parser.value(output));
        if (!file.open(QIODevice::WriteOnly))
            throw InputError((parser.value(output) + ": cannot write").toStdString());
        file.write(document.toUtf8());
        if (!file.commit())
            throw InputError((parser.value(output) + ": cannot write").toStdString());
    }
    std::fputs(table.toUtf8().constData(), stdout);
    std::fputs(completeTable.toUtf8().constData(), stdout);
    return kExitOk;
}

} // namespace geocover::cli
