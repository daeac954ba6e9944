// The robot cell in the .cppproj (since format 1.2): an optional "cell" object.
#include "cell_json.h"

#include "geometry/error.h"
#include "json_extras.h"
#include "robot/reachability.h"

#include <QJsonArray>

namespace geocover::document::detail {

using namespace Qt::StringLiterals;

namespace {

const char* const kPoseKeys[6] = {"x", "y", "z", "a", "b", "c"};

QJsonObject poseToJson(const XyzAbc& v) {
    QJsonObject json;
    for (int k = 0; k < 6; ++k)
        json.insert(QLatin1String(kPoseKeys[k]), v[static_cast<std::size_t>(k)]);
    return json;
}

XyzAbc poseFromJson(const JsonField& f) {
    f.object(); // an object, or a message saying what it is instead
    XyzAbc v{};
    for (int k = 0; k < 6; ++k)
        v[static_cast<std::size_t>(k)] = f[QLatin1String(kPoseKeys[k])].number();
    return v;
}

/// A number that may be missing (then `fallback`), else finite and in [lo, hi].
double optionalNumber(const JsonField& object, const QString& key, double lo, double hi,
                      double fallback) {
    const auto v = object.optional(key);
    return v ? v->number(lo, hi) : fallback;
}

template <std::size_t N> QJsonArray numbersToJson(const std::array<double, N>& v) {
    QJsonArray out;
    for (const double x : v)
        out.append(x);
    return out;
}

/// N finite numbers in [lo, hi].
template <std::size_t N>
std::array<double, N> numbersFromJson(const JsonField& f, double lo, double hi) {
    if (f.size() != static_cast<qsizetype>(N))
        f.fail(QStringLiteral("expected %1 numbers").arg(N));
    std::array<double, N> v{};
    for (std::size_t k = 0; k < N; ++k)
        v[k] = f.at(static_cast<qsizetype>(k)).number(lo, hi);
    return v;
}

QJsonObject simulationToJson(const CellSimulationSettings& s) {
    QJsonObject json{{"margin_mm", s.marginMm},
                     {"floor", s.withFloor},
                     {"camera_box_mm", numbersToJson(s.cameraBoxMm)},
                     {"speed_factor", s.speedFactor},
                     {"trigger_s", s.triggerS},
                     {"watch_mm", s.watchMm},
                     {"flip_penalty_s", s.flipPenaltyS},
                     {"measure_every_viewpoint", s.measureEveryViewpoint}};
    // Absent: the base's height, the family's home, full speed in 0.5 s.
    if (s.floorZMm)
        json.insert(u"floor_z_mm"_s, *s.floorZMm);
    if (s.homeDeg)
        json.insert(u"home_deg"_s, numbersToJson(*s.homeDeg));
    if (s.accelDegS2)
        json.insert(u"accel_deg_s2"_s, numbersToJson(*s.accelDegS2));
    return json;
}

// Each field may be missing (its default); the object came after the cell first shipped.
CellSimulationSettings simulationFromJson(const JsonField& f, QJsonObject& extras) {
    const CellSimulationSettings d;
    CellSimulationSettings s;
    const double far = kMaxSimulationLengthMm;
    s.marginMm = optionalNumber(f, u"margin_mm"_s, 0.0, far, d.marginMm);
    if (const auto floor = f.optional(u"floor"_s))
        s.withFloor = floor->boolean();
    if (const auto z = f.optional(u"floor_z_mm"_s))
        s.floorZMm = z->number(-far, far);
    if (const auto box = f.optional(u"camera_box_mm"_s)) {
        s.cameraBoxMm = numbersFromJson<3>(*box, 0.0, far);
        for (const double edge : s.cameraBoxMm)
            if (!(edge > 0.0))
                box->fail(u"expected three positive edge lengths (mm)"_s);
    }
    if (const auto home = f.optional(u"home_deg"_s))
        s.homeDeg = numbersFromJson<6>(*home, -360.0, 360.0);
    s.speedFactor = optionalNumber(f, u"speed_factor"_s, 0.0, 1.0, d.speedFactor);
    if (!(s.speedFactor > 0.0))
        f[u"speed_factor"_s].fail(u"expected a fraction in (0, 1] of the joints' speed limits"_s);
    if (const auto accel = f.optional(u"accel_deg_s2"_s)) {
        s.accelDegS2 = numbersFromJson<6>(*accel, 0.0, 1e6);
        for (const double a : *s.accelDegS2)
            if (!(a > 0.0))
                accel->fail(u"expected positive joint accelerations (deg/s²)"_s);
    }
    s.triggerS = optionalNumber(f, u"trigger_s"_s, 0.0, 3600.0, d.triggerS);
    s.watchMm = optionalNumber(f, u"watch_mm"_s, 0.0, far, d.watchMm);
    s.flipPenaltyS = optionalNumber(f, u"flip_penalty_s"_s, 0.0, 1e9, d.flipPenaltyS);
    if (const auto every = f.optional(u"measure_every_viewpoint"_s))
        s.measureEveryViewpoint = every->boolean();
    addNestedUnknown(
        extras, u"simulation"_s,
        unknownFields(f.object(),
                      {"margin_mm"_L1, "floor"_L1, "floor_z_mm"_L1, "camera_box_mm"_L1,
                       "home_deg"_L1, "speed_factor"_L1, "accel_deg_s2"_L1, "trigger_s"_L1,
                       "watch_mm"_L1, "flip_penalty_s"_L1, "measure_every_viewpoint"_L1}));
    return s;
}

} // namespace

QJsonObject cellToJson(const RobotCell& cell) {
    QJsonObject json{{"solver", cell.solverId},
                     {"base", poseToJson(cell.base)},
                     {"mount", poseToJson(cell.mount)},
                     {"roll_180", cell.allowRoll180},
                     {"thresholds", QJsonObject{{"limit_margin_deg", cell.limitMarginDeg},
                                                {"wrist_singular_deg", cell.wristSingularDeg},
                                                {"min_manipulability", cell.minManipulability}}},
                     {"tolerance", QJsonObject{{"roll_deg", cell.rollToleranceDeg},
                                               {"tilt_deg", cell.tiltToleranceDeg},
                                               {"standoff_mm", cell.standoffToleranceMm}}},
                     {"placement_search", QJsonObject{{"step_mm", cell.placementStepMm},
                                                      {"yaw_min_deg", cell.placementYawMinDeg},
                                                      {"yaw_max_deg", cell.placementYawMaxDeg},
                                                      {"yaw_step_deg", cell.placementYawStepDeg},
                                                      {"z_min_mm", cell.placementZMinMm},
                                                      {"z_max_mm", cell.placementZMaxMm},
                                                      {"z_step_mm", cell.placementZStepMm}}},
                     {"simulation", simulationToJson(cell.simulation)}};
    if (cell.robotFile.isEmpty())
        json.insert(u"robot"_s, cell.robotId);
    else
        json.insert(u"robot_file"_s, cell.robotFile);
    mergeUnknown(json, cell.extras);
    return json;
}

RobotCell cellFromJson(const JsonField& f) {
    RobotCell cell;
    const auto id = f.optional(u"robot"_s);
    const auto file = f.optional(u"robot_file"_s);
    if (id.has_value() == file.has_value())
        f.fail(u"expected one of \"robot\" (a library id) and \"robot_file\" (a URDF path)"_s);
    if (id) {
        cell.robotId = id->string();
        if (cell.robotId.isEmpty())
            id->fail(u"empty robot id"_s);
    } else {
        cell.robotFile = file->string();
        if (cell.robotFile.isEmpty())
            file->fail(u"empty file name"_s);
    }
    cell.solverId = f["solver"].string();
    cell.base = poseFromJson(f["base"]);
    cell.mount = poseFromJson(f["mount"]);
    cell.allowRoll180 = f["roll_180"].boolean();
    const JsonField t = f["thresholds"];
    cell.limitMarginDeg = t["limit_margin_deg"].number(0.0, 90.0);
    cell.wristSingularDeg = t["wrist_singular_deg"].number(0.0, 90.0);
    cell.minManipulability = t["min_manipulability"].number(0.0, 1.0);
    cell.extras = unknownFields(
        f.object(), {"robot"_L1, "robot_file"_L1, "solver"_L1, "base"_L1, "mount"_L1, "roll_180"_L1,
                     "thresholds"_L1, "tolerance"_L1, "placement_search"_L1, "simulation"_L1});
    addNestedUnknown(cell.extras, u"thresholds"_s,
                     unknownFields(t.object(), {"limit_margin_deg"_L1, "wrist_singular_deg"_L1,
                                                "min_manipulability"_L1}));
    // Both objects came after format 1.2 first shipped: a cell without them has their defaults.
    if (const auto tol = f.optional(u"tolerance"_s)) {
        cell.rollToleranceDeg =
            optionalNumber(*tol, u"roll_deg"_s, 0.0, robot::kMaxRollToleranceDeg, 0.0);
        cell.tiltToleranceDeg =
            optionalNumber(*tol, u"tilt_deg"_s, 0.0, robot::kMaxTiltToleranceDeg, 0.0);
        cell.standoffToleranceMm =
            optionalNumber(*tol, u"standoff_mm"_s, 0.0, robot::kMaxStandoffToleranceMm, 0.0);
        addNestedUnknown(
            cell.extras, u"tolerance"_s,
            unknownFields(tol->object(), {"roll_deg"_L1, "tilt_deg"_L1, "standoff_mm"_L1}));
    }
    if (const auto search = f.optional(u"placement_search"_s)) {
        const RobotCell d;
        cell.placementStepMm = optionalNumber(*search, u"step_mm"_s, kMinPlacementStepMm,
                                              kMaxPlacementStepMm, d.placementStepMm);
        cell.placementYawMinDeg =
            optionalNumber(*search, u"yaw_min_deg"_s, -360.0, 360.0, d.placementYawMinDeg);
        cell.placementYawMaxDeg =
            optionalNumber(*search, u"yaw_max_deg"_s, -360.0, 720.0, d.placementYawMaxDeg);
        cell.placementYawStepDeg =
            optionalNumber(*search, u"yaw_step_deg"_s, 1.0, 360.0, d.placementYawStepDeg);
        const double span = cell.placementYawMaxDeg - cell.placementYawMinDeg;
        if (!(span > 0.0 && span <= 360.0))
            search->fail(u"expected yaw_min_deg < yaw_max_deg, at most a turn apart"_s);
        // The height range came later still: without it the base's own z only.
        cell.placementZMinMm = optionalNumber(*search, u"z_min_mm"_s, -kMaxPlacementHeightMm,
                                              kMaxPlacementHeightMm, d.placementZMinMm);
        cell.placementZMaxMm = optionalNumber(*search, u"z_max_mm"_s, -kMaxPlacementHeightMm,
                                              kMaxPlacementHeightMm, d.placementZMaxMm);
        cell.placementZStepMm =
            optionalNumber(*search, u"z_step_mm"_s, 0.0, kMaxPlacementHeightMm, d.placementZStepMm);
        if (cell.searchesHeight() && !(cell.placementZMinMm <= cell.placementZMaxMm))
            search->fail(u"expected z_min_mm <= z_max_mm"_s);
        addNestedUnknown(
            cell.extras, u"placement_search"_s,
            unknownFields(search->object(),
                          {"step_mm"_L1, "yaw_min_deg"_L1, "yaw_max_deg"_L1, "yaw_step_deg"_L1,
                           "z_min_mm"_L1, "z_max_mm"_L1, "z_step_mm"_L1}));
    }
    if (const auto simulation = f.optional(u"simulation"_s))
        cell.simulation = simulationFromJson(*simulation, cell.extras);
    return cell;
}

} // namespace geocover::document::detail
