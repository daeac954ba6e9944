#include "document/project_json.h"

#include "cell_json.h"
#include "document/criterion_provider.h"
#include "document/mesh_codec.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "json_extras.h"
#include "node_json.h"
#include "project_json_parts.h"

#include <QFile>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSet>
#include <cmath>

namespace geocover::document {

using namespace Qt::StringLiterals;

namespace detail {

QJsonArray vecToJson(const geometry::Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

geometry::Vec3 unitVec3(const JsonField& field) {
    const geometry::Vec3 v = field.vec3();
    if (std::abs(v.norm() - 1.0) > 1e-6)
        field.fail(QString("expected a unit vector, its length is %1").arg(v.norm()));
    return v;
}

} // namespace detail

namespace {

constexpr auto kFormat = "geocover-project";
const QStringList kUnits{u"mm"_s, u"cm"_s, u"m"_s, u"in"_s};

QJsonArray matrixToJson(const Eigen::Matrix4d& m) {
    QJsonArray a;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            a.append(m(r, c));
    return a;
}

Eigen::Matrix4d matrixFromJson(const JsonField& f) {
    if (f.size() != 16)
        f.fail(QString("expected 16 numbers (a 4×4 matrix, row by row), found %1").arg(f.size()));
    Eigen::Matrix4d m;
    for (int k = 0; k < 16; ++k)
        m(k / 4, k % 4) = f.at(k).number();
    try {
        validatePlacement(m, u"not a valid placement"_s);
    } catch (const InputError& e) {
        f.fail(QString::fromStdString(e.what()));
    }
    return m;
}

QJsonObject cameraToJson(const planning::CameraModel& c) {
    return QJsonObject{{"width_px", c.widthPx},
                       {"height_px", c.heightPx},
                       {"vfov_deg", c.vfovDeg},
                       {"d0_mm", c.standoffMm},
                       {"pf", c.projectionFactor}};
}

planning::CameraModel cameraFromJson(const JsonField& f, QJsonObject& extras) {
    const planning::CameraModel c = detail::cameraFromJson(f);
    detail::addNestedUnknown(
        extras, u"camera"_s,
        detail::unknownFields(f.object(),
                              {"width_px"_L1, "height_px"_L1, "vfov_deg"_L1, "d0_mm"_L1, "pf"_L1}));
    return c;
}

// Since format 1.1: the engineer's inspection zone as [begin, end) face ranges (absent: the
// default zone), compact for the usual few large patches.
QJsonArray zoneToJson(const planning::FaceMask& zone) {
    QJsonArray ranges;
    for (const auto& [begin, end] : planning::zoneRanges(zone))
        ranges.append(QJsonArray{begin, end});
    return ranges;
}

std::shared_ptr<const planning::FaceMask> zoneFromJson(const JsonField& f, std::size_t faces) {
    std::vector<std::pair<std::int32_t, std::int32_t>> ranges;
    for (qsizetype k = 0; k < f.size(); ++k) {
        const JsonField range = f.at(k);
        if (range.size() != 2)
            range.fail(u"expected [begin, end), a face range"_s);
        ranges.emplace_back(range.at(0).integer(0), range.at(1).integer(0));
    }
    if (ranges.empty())
        f.fail(u"the zone holds no face"_s);
    try {
        return std::make_shared<planning::FaceMask>(planning::zoneFromRanges(ranges, faces));
    } catch (const InputError& e) {
        f.fail(QString::fromStdString(e.what()));
    }
}

QJsonValue panelToJson(const ProjectData& d, const ProjectJsonOptions& options) {
    if (d.panel.empty())
        return QJsonValue::Null;
    const geometry::TriangleMesh& mesh = d.panel.mesh->mesh();
    QJsonObject meshJson =
        options.embedMesh ? encodeMesh(mesh)
                          : QJsonObject{{"vertices", static_cast<qint64>(mesh.positions.size())},
                                        {"triangles", static_cast<qint64>(mesh.triangles.size())},
                                        {"sha256", meshDigest(mesh)}};
    QJsonObject json{
        {"source", QJsonObject{{"path", d.panel.sourcePath}, {"sha256", d.panel.sourceSha256}}},
        {"units", d.panel.units},
        {"placement", matrixToJson(d.placement)},
        {"outer_side", d.outerSideFlipped ? u"opposite"_s : u"normals"_s},
        {"mesh", meshJson}};
    if (d.panel.zone)
        json.insert(u"zone"_s, zoneToJson(*d.panel.zone));
    return json;
}

void panelFromJson(const JsonField& f, ProjectData& d) {
    const JsonField source = f["source"];
    d.panel.sourcePath = source["path"].string();
    d.panel.sourceSha256 = source["sha256"].string();
    static const QRegularExpression hex(u"^([0-9a-f]{64})?$"_s);
    if (!hex.match(d.panel.sourceSha256).hasMatch())
        source["sha256"].fail(u"expected 64 lowercase hex digits (or empty)"_s);
    d.panel.units = f["units"].string();
    if (!kUnits.contains(d.panel.units))
        f["units"].fail("unknown unit '" + d.panel.units + "' (known: " + kUnits.join(u", "_s) +
                        ")");
    d.placement = matrixFromJson(f["placement"]);
    const QString side = f["outer_side"].string();
    if (side != u"normals"_s && side != u"opposite"_s)
        f["outer_side"].fail(u"expected \"normals\" or \"opposite\""_s);
    d.outerSideFlipped = side == u"opposite"_s;
    d.panel.mesh = std::make_shared<const geometry::PanelMesh>(decodeMesh(f["mesh"]));
    if (auto zone = f.optional(u"zone"_s))
        d.panel.zone = zoneFromJson(*zone, d.panel.mesh->faceCount());

    QJsonObject extras = detail::unknownFields(f.object(), {"source"_L1, "units"_L1, "placement"_L1,
                                                            "outer_side"_L1, "mesh"_L1, "zone"_L1});
    detail::addNestedUnknown(extras, u"source"_s,
                             detail::unknownFields(source.object(), {"path"_L1, "sha256"_L1}));
    detail::addNestedUnknown(d.extras, u"panel"_s, extras);
}

QJsonArray programsToJson(const std::vector<ExportedProgram>& programs) {
    QJsonArray array;
    for (const ExportedProgram& p : programs)
        array.append(QJsonObject{{"path", p.path},
                                 {"post", p.postId},
                                 {"robot", p.robot},
                                 {"time", p.timeUtc},
                                 {"sha256", p.sha256}});
    return array;
}

std::vector<ExportedProgram> programsFromJson(const JsonField& array) {
    static const QRegularExpression hex(u"^[0-9a-f]{64}$"_s);
    std::vector<ExportedProgram> programs;
    for (qsizetype k = 0; k < array.size(); ++k) {
        const JsonField f = array.at(k);
        ExportedProgram p{f["path"].string(), f["post"].string(), f["robot"].string(),
                          f["time"].string(), f["sha256"].string()};
        if (p.path.isEmpty())
            f["path"].fail(u"expected the program file's path"_s);
        if (!hex.match(p.sha256).hasMatch())
            f["sha256"].fail(u"expected 64 lowercase hex digits"_s);
        programs.push_back(std::move(p));
    }
    return programs;
}

void settingsFromJson(const JsonField& root, ProjectData& d) {
    const JsonField planning = root["planning"];
    d.planning.searchAngleDeg = planning["search_angle_deg"].number(0.0, 180.0);
    detail::addNestedUnknown(d.extras, u"planning"_s,
                             detail::unknownFields(planning.object(), {"search_angle_deg"_L1}));
    const JsonField travel = root["travel"];
    d.travel.plannerId = travel["planner"].string();
    d.travel.parameters = travel["parameters"].object();
    if (auto result = travel.optional(u"result"_s))
        d.travel.result = result->object();
    detail::addNestedUnknown(
        d.extras, u"travel"_s,
        detail::unknownFields(travel.object(), {"planner"_L1, "parameters"_L1, "result"_L1}));
    const JsonField post = root["export"];
    d.exportSettings.postId = post["post"].string();
    d.exportSettings.parameters = post["parameters"].object();
    if (auto programs = post.optional(u"programs"_s)) // added within 1.2
        d.exportedPrograms = programsFromJson(*programs);
    detail::addNestedUnknown(
        d.extras, u"export"_s,
        detail::unknownFields(post.object(), {"post"_L1, "parameters"_L1, "programs"_L1}));
}

void checkVersion(const JsonField& root) {
    const JsonField format = root["format"];
    if (format.string() != QLatin1String(kFormat))
        format.fail(u"not a GeoCover project"_s);
    const JsonField version = root["version"];
    const int major = version["major"].integer(0);
    const int minor = version["minor"].integer(0);
    if (major > kProjectFormatMajor)
        version.fail(QString("written by a newer GeoCover (project format %1.%2; this version "
                             "reads %3.x): update GeoCover to open it")
                         .arg(major)
                         .arg(minor)
                         .arg(kProjectFormatMajor));
    if (major < 1)
        version["major"].fail(QString("unknown project format %1.%2").arg(major).arg(minor));
}

template <class Entity, class Read>
std::vector<Entity> readEntities(const JsonField& array, Read&& read) {
    std::vector<Entity> entities;
    QSet<int> ids;
    for (qsizetype k = 0; k < array.size(); ++k) {
        const JsonField f = array.at(k);
        Entity e = read(f);
        if (ids.contains(idValue(e.id)))
            f["id"].fail(QString("id %1 is used twice").arg(idValue(e.id)));
        ids.insert(idValue(e.id));
        entities.push_back(std::move(e));
    }
    return entities;
}

} // namespace

QJsonObject projectToJson(const ProjectData& d, const ProjectJsonOptions& options) {
    const geometry::PanelMesh* mesh = d.panel.mesh.get();
    QJsonArray sessions;
    for (const StartSession& s : d.sessions)
        sessions.append(detail::sessionToJson(s, mesh));
    QJsonArray sets;
    for (const SavedSet& s : d.sets)
        sets.append(detail::setToJson(s));
    QJsonObject json{
        {"format", kFormat},
        {"version", QJsonObject{{"major", kProjectFormatMajor}, {"minor", kProjectFormatMinor}}},
        {"panel", panelToJson(d, options)},
        {"camera", cameraToJson(d.camera)},
        {"planning", QJsonObject{{"search_angle_deg", d.planning.searchAngleDeg}}},
        {"sessions", sessions},
        {"sets", sets},
        {"travel",
         QJsonObject{{"planner", d.travel.plannerId},
                     {"parameters", d.travel.parameters},
                     {"result", d.travel.result.isEmpty() ? QJsonValue(QJsonValue::Null)
                                                          : QJsonValue(d.travel.result)}}},
        {"export", QJsonObject{{"post", d.exportSettings.postId},
                               {"parameters", d.exportSettings.parameters}}},
    };
    if (!d.exportedPrograms.empty()) {
        QJsonObject post = json.value(u"export"_s).toObject();
        post.insert(u"programs"_s, programsToJson(d.exportedPrograms));
        json.insert(u"export"_s, post);
    }
    if (d.cell)
        json.insert(u"cell"_s, detail::cellToJson(*d.cell));
    if (d.currentSession != SessionId::None)
        json.insert(u"current_session"_s, idValue(d.currentSession));
    detail::mergeUnknown(json, d.extras);
    return json;
}

ProjectData projectFromJson(const QJsonObject& json, const QString& source,
                            const CriterionProvider* criteria, QString* autosaveOf) {
    const JsonField root(json, source);
    checkVersion(root);
    ProjectData d;
    if (const JsonField panel = root[u"panel"_s]; !panel.value().isNull())
        panelFromJson(panel, d);
    d.camera = cameraFromJson(root["camera"], d.extras);
    settingsFromJson(root, d);
    const geometry::PanelMesh* mesh = d.panel.mesh.get();
    d.sessions = readEntities<StartSession>(root["sessions"], [&](const JsonField& f) {
        return detail::sessionFromJson(f, mesh, criteria);
    });
    d.sets = readEntities<SavedSet>(root["sets"], detail::setFromJson);
    if (auto cell = root.optional(u"cell"_s))
        d.cell = detail::cellFromJson(*cell);
    // Optional (files written before it was recorded lack it); an unknown id falls back to the
    // first session rather than failing the file over view state.
    if (auto current = root.optional(u"current_session"_s)) {
        const SessionId id{current->integer(0)};
        for (const StartSession& s : d.sessions)
            if (s.id == id)
                d.currentSession = id;
    }
    if (autosaveOf)
        autosaveOf->clear();
    if (auto autosave = root.optional(u"autosave"_s); autosave && autosaveOf)
        *autosaveOf = (*autosave)["project"].string();
    const QJsonObject rootExtras =
        detail::unknownFields(json, {"format"_L1, "version"_L1, "panel"_L1, "camera"_L1,
                                     "planning"_L1, "sessions"_L1, "sets"_L1, "travel"_L1,
                                     "export"_L1, "autosave"_L1, "current_session"_L1, "cell"_L1});
    detail::mergeUnknown(d.extras, rootExtras);
    return d;
}

ProjectData projectFromBytes(const QByteArray& bytes, const QString& source,
                             const CriterionProvider* criteria, QString* autosaveOf) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError)
        throw InputError((source + ": not valid JSON at offset " + QString::number(error.offset) +
                          " (" + error.errorString() + ")")
                             .toStdString());
    if (!doc.isObject())
        throw InputError(
            (source + ": not a GeoCover project (expected a JSON object)").toStdString());
    return projectFromJson(doc.object(), source, criteria, autosaveOf);
}

ProjectData readProjectFile(const QString& path, const CriterionProvider* criteria,
                            QString* autosaveOf) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError((path + ": cannot open (" + file.errorString() + ")").toStdString());
    return projectFromBytes(file.readAll(), path, criteria, autosaveOf);
}

QByteArray projectToBytes(const ProjectData& data, const QJsonObject& rootExtras) {
    QJsonObject json = projectToJson(data);
    for (auto it = rootExtras.begin(); it != rootExtras.end(); ++it)
        json.insert(it.key(), it.value());
    return QJsonDocument(json).toJson(QJsonDocument::Indented);
}

void writeProjectFile(const ProjectData& data, const QString& path, const QJsonObject& rootExtras) {
    const QByteArray bytes = projectToBytes(data, rootExtras);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw InputError((path + ": cannot write (" + file.errorString() + ")").toStdString());
    if (file.write(bytes) != bytes.size() || !file.commit())
        throw InputError((path + ": cannot write (" + file.errorString() + ")").toStdString());
}

} // namespace geocover::document
