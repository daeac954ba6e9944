#include "cli_support.h"
#include "commands/commands.h"
#include "coverage_output.h"
#include "document/plan_json.h"
#include "geometry/error.h"
#include "io/ply_writer.h"
#include "planning/coverage.h"

#include <QElapsedTimer>

namespace geocover::cli {

int runCoverageCommand(CliContext& context) {
    QCommandLineParser parser;
    CoverageCliOptions coverage;
    coverage.addTo(parser);
    const QCommandLineOption heatmap("heatmap", "Write the heat-map classes as a coloured PLY.",
                                     "FILE.ply");
    const QCommandLineOption units("units", "Units of unit-less mesh formats.", "U", "mm");
    const QCommandLineOption flipSide(
        "flip-side", "Evaluate the side opposite to the face normals (a plan made with "
                     "--flip-side records it and needs no flag).");
    const QCommandLineOption sharpAngle("sharp-angle", "Fold angle bounding the zone's patches.",
                                        "DEG", "30");
    parser.addOptions({heatmap, units, flipSide, sharpAngle});
    parseOrThrow(parser, context.arguments(), 3,
                 QStringLiteral("coverage MESH PLAN.json [--max-incidence DEG] "
                                "[--depth-tolerance F] [--no-occlusion] [--zone outer|all|FILE] "
                                "[--flip-side] [--sharp-angle DEG] [--heatmap FILE.ply] "
                                "[--units U]"));
    planning::CoverageOptions options = coverage.options(parser);
    const document::Plan plan = document::readPlanFile(parser.positionalArguments().at(2));
    const LoadedPanel panel = loadPanel(context, parser.positionalArguments().at(1),
                                        parser.value(units));
    options.flipOuterSide = plan.outerSideFlipped || parser.isSet(flipSide);
    options.faceMask = coverage.zone(parser, *panel.mesh, options.flipOuterSide,
                                     parseNumber(parser.value(sharpAngle), "sharp-angle"));
    QElapsedTimer timer;
    timer.start();
    const planning::CoverageResult result =
        planning::evaluateCoverage(*panel.mesh, plan.viewpoints(), plan.camera, options);
    const double elapsed = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    if (parser.isSet(heatmap)) {
        std::vector<std::array<std::uint8_t, 3>> colours;
        colours.reserve(result.faceViewCount.size());
        for (const planning::HeatClass c : planning::heatClasses(result, options.faceMask))
            colours.push_back(planning::heatmapColour(c));
        io::writePlyWithFaceColours(panel.mesh->mesh(), colours, parser.value(heatmap).toStdString());
    }
    QJsonObject out = coverageToJson(result);
    out.insert("ideal", idealViewpoints(result, plan.camera));
    out.insert("outer_side", options.flipOuterSide ? "opposite" : "normals");
    out.insert("elapsed_ms", elapsed);
    out.insert("plan", parser.positionalArguments().at(2));
    printJson(out);
    return kExitOk;
}

} // namespace geocover::cli
