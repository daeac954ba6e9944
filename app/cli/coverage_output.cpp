#include "coverage_output.h"

#include "cli_support.h"
#include "geometry/error.h"

#include "geometry/panel_mesh.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace geocover::cli {

CoverageCliOptions::CoverageCliOptions()
    : m_maxIncidence("max-incidence", "Largest angle between normal and view ray (deg).", "DEG",
                     "60")
    , m_depthTolerance("depth-tolerance", "Accepted depth band, as a fraction of d0.", "F",
                       "0.25")
    , m_noOcclusion("no-occlusion", "Do not test whether the panel hides itself.")
    , m_zone("zone",
             "Inspection zone: outer (default), all, a zone file (JSON) or a project (its "
             "panel's zone).",
             "outer|all|FILE", "outer") {}

void CoverageCliOptions::addTo(QCommandLineParser& parser) const {
    parser.addOptions({m_maxIncidence, m_depthTolerance, m_noOcclusion, m_zone});
}

namespace {

planning::FaceMask outerZone(const geometry::PanelMesh& mesh, bool flipped, double sharpAngleDeg) {
    planning::ZoneOptions options;
    options.flipOuterSide = flipped;
    options.sharpAngleDeg = sharpAngleDeg;
    return planning::defaultInspectionZone(mesh, options);
}

/// `json`: [[begin, end), ...] face ranges of the panel; `file` names the file in messages.
planning::FaceMask zoneFromRangesJson(const QJsonValue& json, const geometry::PanelMesh& mesh,
                                      const QString& file) {
    std::vector<std::pair<std::int32_t, std::int32_t>> ranges;
    for (const QJsonValue& r : json.toArray()) {
        const QJsonArray pair = r.toArray();
        if (pair.size() != 2 || !pair[0].isDouble() || !pair[1].isDouble())
            throw InputError(("--zone: " + file + ": each range must be [begin, end]")
                                 .toStdString());
        ranges.emplace_back(pair[0].toInt(-1), pair[1].toInt(-1));
    }
    try {
        return planning::zoneFromRanges(ranges, mesh.faceCount());
    } catch (const InputError& e) {
        throw InputError(("--zone: " + file + ": ").toStdString() + e.what());
    }
}

} // namespace

planning::FaceMask CoverageCliOptions::zone(const QCommandLineParser& parser,
                                            const geometry::PanelMesh& mesh, bool flipped,
                                            double sharpAngleDeg) const {
    const QString value = parser.value(m_zone);
    if (value == QLatin1String("all"))
        return planning::FaceMask(mesh.faceCount(), 1);
    if (value == QLatin1String("outer"))
        return outerZone(mesh, flipped, sharpAngleDeg);
    QFile file(value);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError(("--zone: " + value + ": cannot open (" + file.errorString() +
                          "); expected outer, all, a zone file or a project").toStdString());
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    const QJsonObject root = doc.object();
    // A project gives its panel's zone (as edited in the workstation), or the default one.
    if (root.value("format") == QLatin1String("geocover-project")) {
        const QJsonValue zone = root.value("panel").toObject().value("zone");
        return zone.isArray() ? zoneFromRangesJson(zone, mesh, value)
                              : outerZone(mesh, flipped, sharpAngleDeg);
    }
    if (error.error != QJsonParseError::NoError || !doc.isObject() ||
        !root.value("zone").isArray())
        throw InputError(("--zone: " + value +
                          ": not a zone file (a JSON object with a \"zone\" array of "
                          "[begin, end) face ranges) nor a project").toStdString());
    return zoneFromRangesJson(root.value("zone"), mesh, value);
}

document::ViewpointSet planSet(const QString& name, std::vector<planning::Node> nodes,
                               double angleDeg, const QString& criterion) {
    document::ViewpointSet set;
    set.name = name;
    set.startPosition = nodes.front().position;
    set.startAngleDeg = angleDeg;
    set.criterionId = criterion;
    set.stats.nodes = nodes.size();
    set.nodes = std::move(nodes);
    return set;
}

double idealViewpoints(const planning::CoverageResult& result,
                       const planning::CameraModel& camera) {
    return result.areaMm2 / (camera.footprintWidthMm() * camera.footprintHeightMm());
}

planning::CoverageOptions CoverageCliOptions::options(const QCommandLineParser& parser) const {
    planning::CoverageOptions options;
    options.maxIncidenceDeg = parseNumber(parser.value(m_maxIncidence), "max-incidence");
    if (options.maxIncidenceDeg < 0.0 || options.maxIncidenceDeg > 90.0)
        throw InputError("--max-incidence: must lie in [0, 90] degrees");
    options.depthTolerance = parseNumber(parser.value(m_depthTolerance), "depth-tolerance");
    if (options.depthTolerance < 0.0 || options.depthTolerance >= 1.0)
        throw InputError("--depth-tolerance: must lie in [0, 1)");
    options.checkOcclusion = !parser.isSet(m_noOcclusion);
    return options;
}

QJsonObject coverageToJson(const planning::CoverageResult& result) {
    QJsonArray histogram;
    for (double area : result.overlapHistogramMm2)
        histogram.append(area);
    const auto regionsToJson = [](const std::vector<planning::UncoveredRegion>& list) {
        QJsonArray regions;
        for (const planning::UncoveredRegion& region : list)
            regions.append(QJsonObject{{"area_mm2", region.areaMm2},
                                       {"centroid", toJson(region.centroid)},
                                       {"faces", static_cast<qint64>(region.faceCount)}});
        return regions;
    };
    return QJsonObject{
        {"coverage", result.coverage},
        {"covered_area_mm2", result.coveredAreaMm2},
        {"area_mm2", result.areaMm2},
        {"zone_area_mm2", result.areaMm2},
        {"coverable_area_mm2", result.coverableAreaMm2},
        {"coverable_coverage", result.coverableCoverage},
        {"uncoverable_area_mm2", result.areaMm2 - result.coverableAreaMm2},
        {"uncoverable_regions", regionsToJson(result.uncoverable)},
        {"viewpoints", static_cast<qint64>(result.viewpoints)},
        {"mean_overlap", result.meanOverlap},
        {"overlap_histogram_mm2", histogram},
        {"uncovered_regions", regionsToJson(result.uncovered)},
        {"samples", static_cast<qint64>(result.samples)},
    };
}

} // namespace geocover::cli
