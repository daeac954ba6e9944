#include "document/path_json.h"

#include "document/json_reader.h"
#include "geometry/error.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <cmath>

namespace geocover::document {
namespace {

constexpr int kPathFormatVersion = 1;
const char* const kPathFormat = "geocover-path";

QJsonArray vec(const geometry::Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

void putPose(QJsonObject& o, const planning::ViewpointPose& p) {
    o.insert("position", vec(p.position));
    o.insert("axis", vec(p.axis));
    o.insert("right", vec(p.right));
    o.insert("up", vec(p.up));
}

planning::ViewpointPose poseFromJson(const JsonField& f) {
    planning::ViewpointPose p{f["position"].vec3(), f["axis"].vec3(), f["right"].vec3(),
                              f["up"].vec3()};
    for (const auto* axis : {&p.axis, &p.right, &p.up})
        if (std::abs(axis->norm() - 1.0) > 1e-6)
            f.fail(QStringLiteral("axis, right and up must be unit vectors"));
    return p;
}

QJsonObject settingsToJson(const planning::MoveSettings& s) {
    return QJsonObject{{"clearance_mm", s.clearanceMm},
                       {"link", QString::fromLatin1(planning::linkModeName(s.link))},
                       {"lift_mm", s.liftMm},
                       {"travel_speed_mm_s", s.travelSpeedMmS},
                       {"approach_speed_mm_s", s.approachSpeedMmS},
                       {"rotation_speed_deg_s", s.rotationSpeedDegS},
                       {"dwell_s", s.dwellS}};
}

planning::MoveSettings settingsFromJson(const JsonField& f) {
    planning::MoveSettings s;
    s.clearanceMm = f["clearance_mm"].number(0.0, 1e5);
    const JsonField link = f["link"];
    if (!planning::linkModeFromName(link.string().toStdString(), s.link))
        link.fail("unknown link mode '" + link.string() +
                  "' (known: direct, safe-height, checked)");
    s.liftMm = f["lift_mm"].number(0.0, 1e5);
    s.travelSpeedMmS = f["travel_speed_mm_s"].number(1e-6, 1e6);
    s.approachSpeedMmS = f["approach_speed_mm_s"].number(1e-6, 1e6);
    s.rotationSpeedDegS = f["rotation_speed_deg_s"].number(0.0, 1e6);
    s.dwellS = f["dwell_s"].number(0.0, 1e6);
    return s;
}

QJsonArray orderToJson(const TravelResult& r) {
    QJsonArray order;
    for (const planning::TravelStop& s : r.path.order) {
        QJsonObject viewpoint;
        putPose(viewpoint, s.pose);
        QJsonObject o{{"set", s.set}, {"i", s.index.i}, {"j", s.index.j}, {"viewpoint", viewpoint}};
        if (s.set >= 0 && s.set < r.setNames.size())
            o.insert("set_name", r.setNames[s.set]);
        order.append(o);
    }
    return order;
}

std::vector<planning::TravelStop> orderFromJson(const JsonField& f, qsizetype setCount) {
    std::vector<planning::TravelStop> order;
    order.reserve(static_cast<std::size_t>(f.size()));
    for (qsizetype k = 0; k < f.size(); ++k) {
        const JsonField s = f.at(k);
        planning::TravelStop stop;
        const int maxSet = setCount > 0 ? static_cast<int>(setCount) - 1 : 1 << 30;
        stop.set = s["set"].integer(0, maxSet);
        stop.index = {s["i"].integer(), s["j"].integer()};
        stop.pose = poseFromJson(s["viewpoint"]);
        order.push_back(stop);
    }
    return order;
}

std::vector<planning::Waypoint> waypointsFromJson(const JsonField& f, std::size_t stops) {
    std::vector<planning::Waypoint> waypoints;
    waypoints.reserve(static_cast<std::size_t>(f.size()));
    int nextViewpoint = 0;
    for (qsizetype k = 0; k < f.size(); ++k) {
        const JsonField w = f.at(k);
        planning::Waypoint wp;
        const JsonField kind = w["kind"];
        if (!planning::waypointKindFromName(kind.string().toStdString(), wp.kind))
            kind.fail("unknown waypoint kind '" + kind.string() +
                      "' (known: approach, viewpoint, retract, lift)");
        wp.stop = w["stop"].integer(0, static_cast<int>(stops) - 1);
        if (wp.kind == planning::WaypointKind::Viewpoint && wp.stop != nextViewpoint++)
            w["stop"].fail(QStringLiteral("viewpoints must visit the stops of 'order' in turn"));
        wp.pose = poseFromJson(w);
        waypoints.push_back(wp);
    }
    if (nextViewpoint != static_cast<int>(stops))
        f.fail(QString("visits %1 of the %2 stops in 'order'").arg(nextViewpoint).arg(stops));
    return waypoints;
}

[[noreturn]] void fileError(const QString& path, const QString& reason) {
    throw InputError((path + ": " + reason).toStdString());
}

} // namespace

std::vector<planning::TravelStop> travelStops(const Plan& plan) {
    std::vector<planning::TravelStop> stops;
    stops.reserve(plan.nodeCount());
    for (std::size_t s = 0; s < plan.sets.size(); ++s)
        for (const planning::Node& n : plan.sets[s].nodes)
            stops.push_back(planning::TravelStop{static_cast<int>(s), n.index, n.viewpoint});
    return stops;
}

QStringList setNames(const Plan& plan) {
    QStringList names;
    for (const ViewpointSet& set : plan.sets)
        names << set.name;
    return names;
}

QJsonObject travelToJson(const TravelResult& r) {
    QJsonArray waypoints;
    for (const planning::Waypoint& w : r.path.waypoints) {
        QJsonObject o{{"kind", QString::fromLatin1(planning::waypointKindName(w.kind))},
                      {"stop", w.stop}};
        putPose(o, w.pose);
        waypoints.append(o);
    }
    QJsonObject out{
        {"format", QString::fromLatin1(kPathFormat)},
        {"version", kPathFormatVersion},
        {"planner", r.planner},
        {"parameters", QJsonObject::fromVariantMap(r.parameters)},
        {"plan", r.planFile},
        {"mesh", r.meshFile},
        {"sets", QJsonArray::fromStringList(r.setNames)},
        {"settings", settingsToJson(r.path.settings)},
        {"order", orderToJson(r)},
        {"waypoints", waypoints},
        {"viewpoints", static_cast<qint64>(r.path.order.size())},
        {"moves", static_cast<qint64>(r.path.moves)},
        {"length_mm", r.path.lengthMm},
        {"cycle_time_s", r.path.cycleTimeS},
        {"lifted_links", static_cast<qint64>(r.path.liftedLinks)},
        {"blocked_links", static_cast<qint64>(r.path.blockedLinks)},
    };
    if (r.placement) {
        QJsonArray placement;
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col)
                placement.append((*r.placement)(row, col));
        out.insert("placement", placement);
    }
    return out;
}

bool isTravelJson(const QJsonObject& json) {
    return json.value("format").toString() == QLatin1String(kPathFormat);
}

TravelResult travelFromJson(const QJsonObject& json, const QString& source) {
    const JsonField root(json, source);
    if (root["format"].string() != QLatin1String(kPathFormat))
        root["format"].fail(QStringLiteral("not a GeoCover travel path"));
    const int version = root["version"].integer();
    if (version > kPathFormatVersion)
        root["version"].fail(QString("written by a newer GeoCover (path format %1, this one "
                                     "reads up to %2)")
                                 .arg(version)
                                 .arg(kPathFormatVersion));
    TravelResult r;
    r.planner = root["planner"].string();
    if (auto p = root.optional("parameters"))
        r.parameters = p->object().toVariantMap();
    if (auto plan = root.optional("plan"))
        r.planFile = plan->string();
    if (auto mesh = root.optional("mesh"))
        r.meshFile = mesh->string();
    if (auto sets = root.optional("sets"))
        for (qsizetype k = 0; k < sets->size(); ++k)
            r.setNames << sets->at(k).string();
    r.path.settings = settingsFromJson(root["settings"]);
    r.path.order = orderFromJson(root["order"], r.setNames.size());
    r.path.waypoints = waypointsFromJson(root["waypoints"], r.path.order.size());
    if (auto lifted = root.optional("lifted_links"))
        r.path.liftedLinks = static_cast<std::size_t>(lifted->integer(0));
    if (auto blocked = root.optional("blocked_links"))
        r.path.blockedLinks = static_cast<std::size_t>(blocked->integer(0));
    if (auto placement = root.optional("placement")) {
        if (placement->size() != 16)
            placement->fail(QStringLiteral("expected 16 numbers (the 4 x 4 matrix, row by row)"));
        Eigen::Matrix4d m;
        for (int k = 0; k < 16; ++k)
            m(k / 4, k % 4) = placement->at(k).number();
        r.placement = m;
    }
    planning::measureTravelPath(r.path);
    return r;
}

QJsonObject readJsonObjectFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        fileError(path, "cannot open (" + file.errorString() + ")");
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError)
        fileError(path, "not valid JSON at offset " + QString::number(error.offset) + " (" +
                            error.errorString() + ")");
    if (!doc.isObject())
        fileError(path, QStringLiteral("expected a JSON object"));
    return doc.object();
}

TravelResult readTravelFile(const QString& path) {
    return travelFromJson(readJsonObjectFile(path), path);
}

void writeTravelFile(const TravelResult& result, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        fileError(path, "cannot write (" + file.errorString() + ")");
    file.write(QJsonDocument(travelToJson(result)).toJson(QJsonDocument::Indented));
    if (!file.commit())
        fileError(path, "cannot write (" + file.errorString() + ")");
}

} // namespace geocover::document
