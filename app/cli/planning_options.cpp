#include "planning_options.h"

#include "cli_support.h"
#include "geometry/error.h"
#include "host/plugin_lookup.h"
#include "pluginapi/criterion_plugin.h"

#include <algorithm>
#include <cmath>

namespace geocover::cli {

PlanningOptions::PlanningOptions()
    : m_criterion("criterion", "Stoppage criterion plugin (direct, indirect).", "ID", "direct")
    , m_param("param", "Criterion parameter KEY=VALUE (repeatable).", "KEY=VALUE")
    , m_pf("pf", "Projection factor.", "F", "1.1")
    , m_d0("d0", "Stand-off distance (mm).", "MM", "300")
    , m_vfov("vfov", "Vertical field of view (deg).", "DEG", "18")
    , m_width("width", "Sensor width (px).", "PX", "1280")
    , m_height("height", "Sensor height (px).", "PX", "738")
    , m_searchAngle("search-angle", "Sharp-edge fold angle that ends a geodesic (deg).", "DEG",
                    "30")
    , m_flipSide("flip-side", "View the side opposite to the face normals.")
    , m_units("units", "Units of unit-less mesh formats (mm, cm, m, in).", "U", "mm") {}

void PlanningOptions::addTo(QCommandLineParser& parser) const {
    parser.addOptions({m_criterion, m_param, m_pf, m_d0, m_vfov, m_width, m_height,
                       m_searchAngle, m_flipSide, m_units});
}

planning::CameraModel PlanningOptions::camera(const QCommandLineParser& parser) const {
    planning::CameraModel camera;
    camera.projectionFactor = parseNumber(parser.value(m_pf), "pf");
    camera.standoffMm = parseNumber(parser.value(m_d0), "d0");
    camera.vfovDeg = parseNumber(parser.value(m_vfov), "vfov");
    const double width = parseNumber(parser.value(m_width), "width");
    const double height = parseNumber(parser.value(m_height), "height");
    if (width != std::floor(width) || height != std::floor(height))
        throw InputError("--width/--height: whole numbers of pixels expected");
    camera.widthPx = static_cast<int>(std::clamp(width, -1.0, 1e6));
    camera.heightPx = static_cast<int>(std::clamp(height, -1.0, 1e6));
    camera.validate();
    return camera;
}

QString PlanningOptions::criterionId(const QCommandLineParser& parser) const {
    return parser.value(m_criterion);
}

pluginapi::ParameterValues PlanningOptions::criterionParameters(
    CliContext& context, const QCommandLineParser& parser) const {
    const QString id = criterionId(parser);
    const auto& plugin = host::pluginById<pluginapi::CriterionPlugin>(context.plugins(), id);
    return pluginapi::parseParameterAssignments(plugin.parameters(), parser.values(m_param), id);
}

std::unique_ptr<planning::StoppageCriterion> PlanningOptions::criterion(
    CliContext& context, const QCommandLineParser& parser) const {
    return host::pluginById<pluginapi::CriterionPlugin>(context.plugins(), criterionId(parser))
        .create(criterionParameters(context, parser));
}

double PlanningOptions::searchAngleDeg(const QCommandLineParser& parser) const {
    const double deg = parseNumber(parser.value(m_searchAngle), "search-angle");
    if (deg < 0.0 || deg > 180.0)
        throw InputError("--search-angle: must lie in [0, 180] degrees");
    return deg;
}

} // namespace geocover::cli
