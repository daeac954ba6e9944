#include "report/report_data.h"

#include "document/document.h"
#include "document/file_hash.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "planning/coverage_model.h"
#include "planning/coverage_model_cache.h"
#include "report/panel_render.h"
#include "report/report_plots.h"
#include "report/viewing_statistics.h"

#include <QDateTime>
#include <QSysInfo>
#include <cmath>
#include <numbers>
#include <numeric>

namespace geocover::report {
namespace {

// More labels than this make a picture unreadable; the region table still lists every region.
constexpr std::size_t kMaxMarksPerKind = 60;

void step(const ReportProgress& progress, double fraction) {
    if (progress && !progress(fraction))
        throw planning::Cancelled();
}

planning::CoverageOptions coverageOptions(const ReportSource& source) {
    // The document's zone on its inspected side, as automatic coverage counts them.
    planning::CoverageOptions options;
    options.flipOuterSide = source.data.outerSideFlipped;
    options.faceMask = source.zone;
    return options;
}

std::vector<RegionMark> regionMarks(const planning::CoverageResult& coverage) {
    std::vector<RegionMark> marks;
    // Slivers between footprints would bury the picture in labels: only regions of at least
    // 0.1 % of the zone are labelled (largest first, so the numbers stay the table's).
    const double smallest = 1e-3 * coverage.areaMm2;
    const auto addAll = [&](const std::vector<planning::UncoveredRegion>& regions, char prefix) {
        for (std::size_t k = 0; k < regions.size() && k < kMaxMarksPerKind; ++k)
            if (regions[k].areaMm2 >= smallest)
                marks.push_back({QString("%1%2").arg(prefix).arg(k + 1), regions[k].seedFace});
    };
    addAll(coverage.uncovered, 'U');
    addAll(coverage.uncoverable, 'X');
    return marks;
}

// The plan view looks straight at the inspected side; the oblique views come in 55° off it
// from three sides, so curved panels show their flanks.
std::vector<std::pair<QString, PanelView>> panelViews(const geometry::Vec3& normal) {
    geometry::Vec3 across = geometry::Vec3::UnitX() - geometry::Vec3::UnitX().dot(normal) * normal;
    if (across.norm() < 1e-6)
        across = normal.unitOrthogonal();
    across.normalize();
    const geometry::Vec3 along = normal.cross(across);
    const double tilt = 55.0 * std::numbers::pi / 180.0;
    const auto oblique = [&](const geometry::Vec3& side) {
        PanelView v;
        v.towardsViewer = std::cos(tilt) * normal + std::sin(tilt) * side;
        v.up = normal;
        return v;
    };
    PanelView plan;
    plan.towardsViewer = normal;
    plan.up = along;
    plan.shaded = false;
    return {{QStringLiteral("Plan view, heat-map colours unshaded, to scale"), plan},
            {QStringLiteral("Oblique view from +X"), oblique(across)},
            {QStringLiteral("Oblique view from -X"), oblique(-across)},
            {QStringLiteral("Oblique view from -Y"), oblique(-along)}};
}

QStringList binLabels(const Distribution& d, int decimals) {
    QStringList labels;
    for (std::size_t k = 0; k < d.areaMm2.size(); ++k)
        labels << QString::number(d.lo + d.step * static_cast<double>(k), 'f', decimals);
    return labels;
}

std::vector<ReportImage> plots(const ReportData& r) {
    QStringList overlapLabels;
    const std::size_t buckets = r.coverage.overlapHistogramMm2.size();
    for (std::size_t k = 0; k < buckets; ++k)
        overlapLabels << (k + 1 == buckets && k > 1 ? QString("%1+").arg(k) : QString::number(k));
    return {
        {QStringLiteral("overlap"), QStringLiteral("Zone area by number of viewpoints seeing it"),
         barChart(QStringLiteral("Overlap (share of zone area)"), overlapLabels,
                  r.coverage.overlapHistogramMm2, QColor(60, 140, 60))},
        {QStringLiteral("incidence"),
         QStringLiteral("Covered area by incidence angle (deg, bin start)"),
         barChart(QStringLiteral("Incidence angle (share of covered area)"),
                  binLabels(r.incidenceDeg, 0), r.incidenceDeg.areaMm2, QColor(50, 100, 170))},
        {QStringLiteral("standoff"), QStringLiteral("Covered area by stand-off (mm, bin start)"),
         barChart(QStringLiteral("Stand-off along the optical axis (share of covered area)"),
                  binLabels(r.standoffMm, 0), r.standoffMm.areaMm2, QColor(170, 100, 40))},
    };
}

std::vector<RecordedProgram> checkedPrograms(const std::vector<document::ExportedProgram>& list) {
    std::vector<RecordedProgram> checked;
    for (const document::ExportedProgram& p : list) {
        const document::SourceStatus status = document::sourceStatus(p.path, p.sha256);
        checked.push_back(
            {p, status == document::SourceStatus::Unchanged ? QStringLiteral("unchanged")
                : status == document::SourceStatus::Missing ? QStringLiteral("missing")
                                                            : QStringLiteral("changed")});
    }
    return checked;
}

} // namespace

ReportSource snapshotOf(const document::Document& document) {
    ReportSource source;
    source.data = document.data();
    source.projectPath = document.filePath();
    source.panelPlan = document.plan(document::PlanFrame::Panel);
    source.worldPlan = document.plan(document::PlanFrame::World);
    if (document.hasPanel())
        source.zone = document.inspectionZone();
    source.customZone = document.hasCustomZone();
    source.reach = document.reachability(); // immutable, shared with the worker
    source.simulation = document.simulation();
    source.coverageModels = document.sharedCoverageModels();
    return source;
}

QString generatedNow() {
    // In English like the rest of the report, whatever the interface's language.
    return "Generated " + QDateTime::currentDateTimeUtc().toString(Qt::ISODate) + " on " +
           QSysInfo::machineHostName() + ".";
}

double Distribution::total() const {
    return std::accumulate(areaMm2.begin(), areaMm2.end(), 0.0);
}

ReportData buildReport(ReportSource source, ReportContext context, const ReportProgress& progress) {
    if (!source.data.panel.mesh)
        throw InputError("report: the project has no panel");
    const std::vector<planning::ViewpointPose> poses = source.panelPlan.viewpoints();
    if (poses.empty())
        throw InputError("report: the project has no saved viewpoints");
    const geometry::PanelMesh& mesh = *source.data.panel.mesh;
    const planning::CameraModel& camera = source.data.camera;
    const planning::CoverageOptions options = coverageOptions(source);
    step(progress, 0.0);

    ReportData r;
    const auto keepGoing = [&](double p) { return !progress || progress(0.7 * p); };
    if (source.coverageModels) {
        const auto model =
            source.coverageModels->model(source.data.panel.mesh, camera, options, keepGoing);
        r.coverage = planning::evaluateCoverage(*model, poses, keepGoing);
    } else {
        r.coverage = planning::evaluateCoverage(mesh, poses, camera, options, keepGoing);
    }
    r.zoneFaces = static_cast<std::size_t>(
        std::count(options.faceMask.begin(), options.faceMask.end(), std::uint8_t{1}));
    r.idealViewpoints =
        r.coverage.areaMm2 / (camera.footprintWidthMm() * camera.footprintHeightMm());
    const ViewingStatistics viewing = viewingStatistics(mesh, r.coverage, poses, camera, options);
    r.incidenceDeg = viewing.incidenceDeg;
    r.standoffMm = viewing.standoffMm;
    if (!source.data.travel.result.isEmpty()) {
        try {
            r.travel = document::travelFromJson(source.data.travel.result,
                                                QStringLiteral("the project's travel plan"));
        } catch (const InputError&) {
            r.travel.reset(); // reported as "no travel plan" rather than failing the report
        }
    }
    r.recordedPrograms = checkedPrograms(source.data.exportedPrograms);
    step(progress, 0.75);

    const double side = source.data.outerSideFlipped ? -1.0 : 1.0;
    const std::vector<planning::HeatClass> heat = planning::heatClasses(r.coverage);
    const std::vector<RegionMark> marks = regionMarks(r.coverage);
    int n = 0;
    for (const auto& [caption, view] : panelViews(meanZoneNormal(mesh, heat, side))) {
        ReportImage image{QString("view%1").arg(++n), caption, {}};
        if (view.shaded && context.panelRenderer) {
            const PanelPicture picture = panelPicture(source.data.panel.mesh, heat, view);
            image.image = context.panelRenderer(picture);
            if (image.image.size() == view.size) {
                drawMarks(image.image, mesh, marks, picture.frame, side);
                image.caption += " (rendered with " + context.panelRendererName + ")";
            } else {
                image.image = QImage();
            }
        }
        if (image.image.isNull()) {
            image.image = renderPanel(mesh, heat, marks, view, side);
            image.caption += QStringLiteral(" (software renderer)");
        }
        r.views.push_back(std::move(image));
        step(progress, 0.75 + 0.05 * n);
    }
    r.source = std::move(source);
    r.context = std::move(context);
    r.plots = plots(r);
    step(progress, 1.0);
    return r;
}

} // namespace geocover::report
