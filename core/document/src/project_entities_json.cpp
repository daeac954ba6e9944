// Sessions, saved sets and their nodes in the .cppproj (see project_json.h).
#include "document/criterion_provider.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "json_extras.h"
#include "node_json.h"
#include "project_json_parts.h"

#include <QSet>
#include <cmath>
#include <exception>

namespace geocover::document::detail {
namespace {

using namespace Qt::StringLiterals;

planning::Node nodeFromJson(const JsonField& f, QJsonObject& extras) {
    planning::Node n;
    n.index = {f["i"].integer(-1'000'000, 1'000'000), f["j"].integer(-1'000'000, 1'000'000)};
    n.position = f["position"].vec3();
    n.normal = unitVec3(f["normal"]);
    n.tangent = unitVec3(f["tangent"]);
    n.binormal = unitVec3(f["binormal"]);
    n.leaf = f["leaf"].boolean();
    n.active = false;
    const JsonField vp = f["viewpoint"];
    n.viewpoint = {vp["position"].vec3(), unitVec3(vp["axis"]), unitVec3(vp["right"]),
                   unitVec3(vp["up"])};
    extras = unknownFields(f.object(), {"i"_L1, "j"_L1, "position"_L1, "normal"_L1, "tangent"_L1,
                                        "binormal"_L1, "leaf"_L1, "viewpoint"_L1});
    addNestedUnknown(extras, u"viewpoint"_s,
                     unknownFields(vp.object(), {"position"_L1, "axis"_L1, "right"_L1, "up"_L1}));
    return n;
}

planning::InsertionStats statsFromJson(const JsonField& f) {
    auto count = [&](const char* key) {
        return static_cast<std::size_t>(f[QLatin1String(key)].integer(0));
    };
    planning::InsertionStats s;
    s.nodes = count("nodes");
    s.leaves = count("leaves");
    s.rejectedOffMesh = count("rejected_off_mesh");
    s.rejectedNearSaved = count("rejected_near_saved");
    s.rejectedByCriterion = count("rejected_by_criterion");
    s.rejectedOverlap = count("rejected_overlap");
    s.traces = count("traces");
    s.facesCrossed = count("faces_crossed");
    s.capped = f["capped"].boolean();
    s.elapsedMs = f["elapsed_ms"].number(0.0, 1e12);
    return s;
}

QJsonObject originToJson(const SetOrigin& o) {
    return QJsonObject{{"start_position", vecToJson(o.startPosition)},
                       {"angle_deg", o.startAngleDeg},
                       {"pf", o.projectionFactor},
                       {"criterion", o.criterionId},
                       {"parameters", QJsonObject::fromVariantMap(o.criterionParameters)}};
}

SetOrigin originFromJson(const JsonField& f) {
    SetOrigin o;
    o.startPosition = f["start_position"].vec3();
    o.startAngleDeg = f["angle_deg"].number(-1e6, 1e6);
    o.projectionFactor = f["pf"].number(planning::camera_limits::kMinProjectionFactor,
                                       planning::camera_limits::kMaxProjectionFactor);
    o.criterionId = f["criterion"].string();
    o.criterionParameters = f["parameters"].object().toVariantMap();
    return o;
}

geometry::SurfacePoint startFromJson(const JsonField& f, const geometry::PanelMesh* mesh) {
    if (!mesh)
        f.fail(u"a start point needs a panel, and the project has none"_s);
    const int face = f["face"].integer(0, static_cast<int>(mesh->faceCount()) - 1);
    const double u = f["u"].number(0.0, 1.0);
    const double v = f["v"].number(0.0, 1.0);
    if (u + v > 1.0 + 1e-9)
        f["v"].fail(u"barycentric u + v exceeds 1"_s);
    // Classify for the location (face, edge or vertex), but keep the numbers as written:
    // snapping an already snapped point can move it by an ulp, and a saved project must load
    // back exactly.
    geometry::SurfacePoint point = geometry::classifySurfacePoint(*mesh, face, u, v);
    point.u = u;
    point.v = v;
    const geometry::Vec3 stored = f["position"].vec3();
    const double tolerance = 1e-6 * std::max(1.0, mesh->bounds().diagonal());
    if ((geometry::surfacePosition(*mesh, point) - stored).norm() > tolerance)
        f["position"].fail(u"does not lie at the face and barycentric coordinates given"_s);
    return point;
}

QVariantMap criterionParameters(const JsonField& f, const QString& id,
                                const CriterionProvider* criteria) {
    const QVariantMap raw = f.object().toVariantMap();
    if (!criteria || id.isEmpty())
        return raw;
    try {
        return criteria->validate(id, raw);
    } catch (const InputError& e) {
        f.fail(QString::fromStdString(e.what()));
    }
}

} // namespace

QJsonObject sessionToJson(const StartSession& s, const geometry::PanelMesh* mesh) {
    QJsonValue start = QJsonValue::Null;
    if (s.start && mesh)
        start = QJsonObject{{"face", s.start->face},
                            {"u", s.start->u},
                            {"v", s.start->v},
                            {"position", vecToJson(geometry::surfacePosition(*mesh, *s.start))}};
    QJsonObject json{
        {"id", idValue(s.id)},
        {"start", start},
        {"angle_deg", s.angleDeg},
        {"pf", s.projectionFactor},
        {"criterion",
         QJsonObject{{"id", s.criterionId},
                     {"parameters", QJsonObject::fromVariantMap(s.criterionParameters)}}}};
    mergeUnknown(json, s.extras);
    return json;
}

StartSession sessionFromJson(const JsonField& f, const geometry::PanelMesh* mesh,
                             const CriterionProvider* criteria) {
    StartSession s;
    s.id = SessionId{f["id"].integer(1)};
    if (auto start = f.optional(u"start"_s))
        s.start = startFromJson(*start, mesh);
    s.angleDeg = f["angle_deg"].number(-1e6, 1e6);
    s.projectionFactor = f["pf"].number(planning::camera_limits::kMinProjectionFactor,
                                       planning::camera_limits::kMaxProjectionFactor);
    const JsonField criterion = f["criterion"];
    s.criterionId = criterion["id"].string();
    if (criteria && !s.criterionId.isEmpty() && !criteria->ids().contains(s.criterionId))
        criterion["id"].fail("unknown criterion '" + s.criterionId +
                             "' (available: " + criteria->ids().join(u", "_s) + ")");
    s.criterionParameters = criterionParameters(criterion["parameters"], s.criterionId, criteria);
    s.extras =
        unknownFields(f.object(), {"id"_L1, "start"_L1, "angle_deg"_L1, "pf"_L1, "criterion"_L1});
    if (auto start = f.optional(u"start"_s))
        addNestedUnknown(
            s.extras, u"start"_s,
            unknownFields(start->object(), {"face"_L1, "u"_L1, "v"_L1, "position"_L1}));
    addNestedUnknown(s.extras, u"criterion"_s,
                     unknownFields(criterion.object(), {"id"_L1, "parameters"_L1}));
    return s;
}

QJsonObject setToJson(const SavedSet& set) {
    QJsonArray nodes;
    const SetNodes& data = *set.nodes;
    const bool withExtras = data.extras.size() == data.nodes.size();
    for (std::size_t k = 0; k < data.nodes.size(); ++k) {
        QJsonObject node = nodeToJson(data.nodes[k]);
        if (withExtras)
            mergeUnknown(node, data.extras[k]);
        nodes.append(node);
    }
    QJsonObject json{{"id", idValue(set.id)},
                     {"name", set.name},
                     {"colour", set.colour.name(QColor::HexRgb)},
                     {"visible", set.visible},
                     {"session", idValue(set.session)},
                     {"origin", originToJson(set.origin)},
                     {"stats", insertionStatsToJson(set.stats)},
                     {"nodes", nodes}};
    mergeUnknown(json, set.extras);
    return json;
}

SavedSet setFromJson(const JsonField& f) {
    SavedSet set;
    set.id = SetId{f["id"].integer(1)};
    set.name = f["name"].string();
    const JsonField colour = f["colour"];
    const QColor parsed = QColor::fromString(colour.string());
    if (!parsed.isValid() || !colour.string().startsWith(u'#'))
        colour.fail(u"expected a colour as #rrggbb"_s);
    set.colour = QColor::fromRgb(parsed.rgb()); // opaque, as it is written back
    set.visible = f["visible"].boolean();
    set.session = SessionId{f["session"].integer(0)};
    set.origin = originFromJson(f["origin"]);
    set.stats = statsFromJson(f["stats"]);

    auto nodes = std::make_shared<SetNodes>();
    const JsonField array = f["nodes"];
    const qsizetype count = array.size();
    nodes->nodes.reserve(static_cast<std::size_t>(count));
    std::vector<QJsonObject> extras(static_cast<std::size_t>(count));
    bool anyExtras = false;
    QSet<qint64> seen;
    for (qsizetype k = 0; k < count; ++k) {
        const JsonField node = array.at(k);
        nodes->nodes.push_back(nodeFromJson(node, extras[static_cast<std::size_t>(k)]));
        anyExtras = anyExtras || !extras[static_cast<std::size_t>(k)].isEmpty();
        const planning::GridIndex g = nodes->nodes.back().index;
        const qint64 key = (qint64(g.i) << 32) ^ qint64(quint32(g.j));
        if (seen.contains(key))
            node.fail(QString("a second node at grid position (%1, %2)").arg(g.i).arg(g.j));
        seen.insert(key);
    }
    if (anyExtras)
        nodes->extras = std::move(extras);
    set.nodes = std::move(nodes);
    set.extras = unknownFields(f.object(), {"id"_L1, "name"_L1, "colour"_L1, "visible"_L1,
                                            "session"_L1, "origin"_L1, "stats"_L1, "nodes"_L1});
    addNestedUnknown(
        set.extras, u"origin"_s,
        unknownFields(f["origin"].object(), {"start_position"_L1, "angle_deg"_L1, "pf"_L1,
                                             "criterion"_L1, "parameters"_L1}));
    addNestedUnknown(
        set.extras, u"stats"_s,
        unknownFields(f["stats"].object(),
                      {"nodes"_L1, "leaves"_L1, "rejected_off_mesh"_L1, "rejected_near_saved"_L1,
                       "rejected_by_criterion"_L1, "rejected_overlap"_L1, "traces"_L1,
                       "faces_crossed"_L1, "capped"_L1, "elapsed_ms"_L1}));
    return set;
}

} // namespace geocover::document::detail
