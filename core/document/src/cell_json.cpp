// The robot cell in the .cppproj (since format 1.2): an optional "cell" object.
#include "cell_json.h"

#include "geometry/error.h"
#include "json_extras.h"
#include "robot/reachability.h"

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
                                                      {"z_step_mm", cell.placementZStepMm}}}};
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
    cell.extras = unknownFields(f.object(), {"robot"_L1, "robot_file"_L1, "solver"_L1, "base"_L1,
                                             "mount"_L1, "roll_180"_L1, "thresholds"_L1,
                                             "tolerance"_L1, "placement_search"_L1});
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
    return cell;
}

} // namespace geocover::document::detail
