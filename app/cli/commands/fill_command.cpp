// `fill` and `prune`: complete a plan with gap-filling viewpoints, or drop the viewpoints its
// target does not need.
#include "cli_support.h"
#include "commands/commands.h"
#include "commands/reachable_options.h"
#include "coverage_output.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "planning/coverage_model.h"
#include "planning/gap_filling.h"

#include <cmath>
#include <optional>

namespace geocover::cli {
namespace {

// The options both commands share: the panel, the plan and how coverage is counted.
struct PlanOnPanel {
    QCommandLineOption units{"units", "Units of unit-less mesh formats.", "U", "mm"};
    QCommandLineOption flipSide{"flip-side",
                                "Inspect the side opposite to the face normals (a plan made "
                                "with --flip-side records it and needs no flag)."};
    QCommandLineOption sharpAngle{"sharp-angle", "Fold angle bounding the zone's patches.", "DEG",
                                  "30"};
    QCommandLineOption target{"target-coverage", "Fraction of the coverable zone to see.", "F",
                              "0.995"};
    QCommandLineOption output{QStringList{"o", "output"}, "Plan file to write.", "PLAN.json"};
    CoverageCliOptions coverage;

    void addTo(QCommandLineParser& parser) const {
        coverage.addTo(parser);
        parser.addOptions({units, flipSide, sharpAngle, target, output});
    }
    double targetCoverage(const QCommandLineParser& parser) const {
        const double t = parseNumber(parser.value(target), "target-coverage");
        if (!(t > 0.0 && t <= 1.0))
            throw InputError("--target-coverage: must lie in (0, 1]");
        return t;
    }
    planning::CoverageOptions options(const QCommandLineParser& parser, const document::Plan& plan,
                                      const geometry::PanelMesh& mesh) const {
        planning::CoverageOptions o = coverage.options(parser);
        o.flipOuterSide = plan.outerSideFlipped || parser.isSet(flipSide);
        o.faceMask = coverage.zone(parser, mesh, o.flipOuterSide,
                                   parseNumber(parser.value(sharpAngle), "sharp-angle"));
        return o;
    }
};

std::vector<planning::Node> allNodes(const document::Plan& plan) {
    std::vector<planning::Node> nodes;
    for (const document::ViewpointSet& set : plan.sets)
        nodes.insert(nodes.end(), set.nodes.begin(), set.nodes.end());
    return nodes;
}

void writeOrPrint(const QCommandLineParser& parser, const QCommandLineOption& output,
                  const document::Plan& plan, QJsonObject summary) {
    if (parser.isSet(output)) {
        document::writePlanFile(plan, parser.value(output));
        summary.insert("file", parser.value(output));
    } else {
        summary.insert("plan", document::planToJson(plan));
    }
    printJson(summary);
}

} // namespace

int runFillCommand(CliContext& context) {
    QCommandLineParser parser;
    PlanOnPanel common;
    common.addTo(parser);
    const QCommandLineOption maxViewpoints("max-viewpoints", "Most viewpoints to add.", "N",
                                           "5000");
    const QCommandLineOption name("name", "Name of the added set.", "NAME", "gap fill");
    parser.addOptions({maxViewpoints, name});
    parser.addOptions(reachableOptions());
    const QString usage =
        QStringLiteral("fill MESH PLAN.json [--target-coverage F] [--max-viewpoints N] "
                       "[--name NAME] [--zone outer|all|FILE] [--flip-side] "
                       "[--sharp-angle DEG] [--max-incidence DEG] [--depth-tolerance F] "
                       "[--no-occlusion] [--units U] [-o PLAN.json] ") +
        QLatin1String(kReachableUsage);
    parseOrThrow(parser, context.arguments(), 3, usage);
    planning::GapFillOptions fill;
    fill.targetCoverage = common.targetCoverage(parser);
    const double most = parseNumber(parser.value(maxViewpoints), "max-viewpoints");
    if (most < 0 || most > 1e6 || most != std::floor(most))
        throw InputError("--max-viewpoints: a whole number from 0 to 1000000 expected");
    fill.maxViewpoints = static_cast<std::size_t>(most);
    document::Plan plan = document::readPlanFile(parser.positionalArguments().at(2));
    const LoadedPanel panel =
        loadPanel(context, parser.positionalArguments().at(1), parser.value(common.units));
    const planning::CoverageModel model(*panel.mesh, plan.camera,
                                        common.options(parser, plan, *panel.mesh));
    // With --reachable: the zone reachable viewpoints see, once; the target is a share of it.
    const std::unique_ptr<ReachableCell> reachable =
        parseReachable(context, parser, QStringLiteral("fill"), usage,
                       parser.positionalArguments().at(2), panel.mesh->mesh());
    std::optional<planning::AdmissibleZone> zone;
    if (reachable) {
        zone = planning::admissibleZone(model, reachable->viewpoints->filter());
        fill.targetCoverage = zone->restrictedTarget(fill.targetCoverage);
        fill.admissible = reachable->viewpoints->filter();
        fill.zone = &*zone;
    }
    const std::vector<planning::Node> existing = allNodes(plan);
    const planning::GapFillResult result = planning::fillGaps(model, existing, fill);
    if (!result.nodes.empty()) {
        document::ViewpointSet set =
            planSet(parser.value(name), result.nodes, 0.0, QStringLiteral("gap-fill"));
        set.stats.leaves = result.nodes.size();
        set.stats.elapsedMs = result.elapsedMs;
        plan.sets.push_back(std::move(set));
    }
    QJsonObject summary{
        {"added", static_cast<qint64>(result.nodes.size())},
        {"viewpoints", static_cast<qint64>(plan.nodeCount())},
        {"ideal", idealViewpoints(result.coverage, plan.camera)},
        {"coverage", coverageToJson(result.coverage)},
        {"stop_reason", QString::fromStdString(result.stopReason)},
        {"elapsed_ms", result.elapsedMs},
    };
    if (zone) {
        std::vector<planning::ViewpointPose> poses;
        for (const planning::Node& n : existing)
            poses.push_back(n.viewpoint);
        for (const planning::Node& n : result.nodes)
            poses.push_back(n.viewpoint);
        summary.insert("reachability",
                       reachabilityJson(planning::admissibleCoverage(model, *zone, poses),
                                        reachable->robot,
                                        reachable->viewpoints->checksCollisions()));
    }
    writeOrPrint(parser, common.output, plan, summary);
    return kExitOk;
}

int runPruneCommand(CliContext& context) {
    QCommandLineParser parser;
    PlanOnPanel common;
    common.addTo(parser);
    parseOrThrow(parser, context.arguments(), 3,
                 QStringLiteral("prune MESH PLAN.json [--target-coverage F] "
                                "[--zone outer|all|FILE] [--flip-side] [--sharp-angle DEG] "
                                "[--max-incidence DEG] [--depth-tolerance F] [--no-occlusion] "
                                "[--units U] [-o PLAN.json]"));
    const double target = common.targetCoverage(parser);
    document::Plan plan = document::readPlanFile(parser.positionalArguments().at(2));
    const LoadedPanel panel =
        loadPanel(context, parser.positionalArguments().at(1), parser.value(common.units));
    const planning::CoverageModel model(*panel.mesh, plan.camera,
                                        common.options(parser, plan, *panel.mesh));
    const std::vector<std::uint8_t> keep = planning::prunePoses(model, plan.viewpoints(), target);
    std::size_t k = 0, removed = 0;
    for (document::ViewpointSet& set : plan.sets) {
        std::vector<planning::Node> kept;
        for (planning::Node& n : set.nodes)
            if (keep[k++])
                kept.push_back(std::move(n));
            else
                ++removed;
        set.nodes = std::move(kept);
        set.stats.nodes = set.nodes.size();
    }
    std::erase_if(plan.sets, [](const document::ViewpointSet& s) { return s.nodes.empty(); });
    const planning::CoverageResult after = model.summarize(model.viewCounts(plan.viewpoints()));
    QJsonObject summary{
        {"removed", static_cast<qint64>(removed)},
        {"viewpoints", static_cast<qint64>(plan.nodeCount())},
        {"ideal", idealViewpoints(after, plan.camera)},
        {"coverage", coverageToJson(after)},
    };
    writeOrPrint(parser, common.output, plan, summary);
    return kExitOk;
}

} // namespace geocover::cli
