#include "document/plan_json.h"

#include "document/json_reader.h"
#include "geometry/error.h"
#include "node_json.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

namespace geocover::document {
namespace {

constexpr int kPlanFormatVersion = 1;

QJsonArray vec(const geometry::Vec3& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

QJsonObject cameraToJson(const planning::CameraModel& c) {
    return QJsonObject{{"width_px", c.widthPx},           {"height_px", c.heightPx},
                       {"vfov_deg", c.vfovDeg},           {"hfov_deg", c.hfovDeg()},
                       {"d0_mm", c.standoffMm},           {"pf", c.projectionFactor},
                       {"ph_mm", c.stepHorizontalMm()},   {"pv_mm", c.stepVerticalMm()},
                       {"footprint_width_mm", c.footprintWidthMm()},
                       {"footprint_height_mm", c.footprintHeightMm()}};
}

planning::Node nodeFromJson(const JsonField& f) {
    planning::Node n;
    n.index = {f["i"].integer(), f["j"].integer()};
    n.position = f["position"].vec3();
    n.normal = f["normal"].vec3();
    n.tangent = f["tangent"].vec3();
    n.binormal = f["binormal"].vec3();
    n.active = false;
    if (auto leaf = f.optional("leaf"))
        n.leaf = leaf->boolean();
    const JsonField vp = f["viewpoint"];
    n.viewpoint = {vp["position"].vec3(), vp["axis"].vec3(), vp["right"].vec3(), vp["up"].vec3()};
    for (const auto* axis : {&n.viewpoint.axis, &n.viewpoint.right, &n.viewpoint.up})
        if (std::abs(axis->norm() - 1.0) > 1e-6)
            vp.fail(QStringLiteral("viewpoint axes must be unit vectors"));
    return n;
}

} // namespace

QJsonObject planToJson(const Plan& plan) {
    QJsonArray sets;
    for (const ViewpointSet& set : plan.sets) {
        QJsonArray nodes;
        for (const planning::Node& n : set.nodes)
            nodes.append(detail::nodeToJson(n));
        sets.append(QJsonObject{
            {"name", set.name},
            {"start", QJsonObject{{"position", vec(set.startPosition)},
                                  {"angle_deg", set.startAngleDeg}}},
            {"criterion", set.criterionId},
            {"parameters", QJsonObject::fromVariantMap(set.criterionParameters)},
            {"nodes", nodes},
            {"stats", detail::insertionStatsToJson(set.stats)},
        });
    }
    double elapsed = 0.0;
    for (const ViewpointSet& set : plan.sets)
        elapsed += set.stats.elapsedMs;
    return QJsonObject{
        {"format", "geocover-plan"},
        {"version", kPlanFormatVersion},
        {"mesh", plan.meshFile},
        {"camera", cameraToJson(plan.camera)},
        {"outer_side", plan.outerSideFlipped ? "opposite" : "normals"},
        {"sets", sets},
        {"stats", QJsonObject{{"sets", static_cast<qint64>(plan.sets.size())},
                              {"nodes", static_cast<qint64>(plan.nodeCount())},
                              {"elapsed_ms", elapsed}}},
    };
}

Plan planFromJson(const QJsonObject& json, const QString& source) {
    const JsonField root(json, source);
    if (root["format"].string() != QLatin1String("geocover-plan"))
        root["format"].fail(QStringLiteral("not a GeoCover plan"));
    const int version = root["version"].integer();
    if (version > kPlanFormatVersion)
        root["version"].fail(QString("written by a newer GeoCover (plan format %1, this one reads "
                                     "up to %2)").arg(version).arg(kPlanFormatVersion));
    Plan plan;
    if (auto mesh = root.optional("mesh"))
        plan.meshFile = mesh->string();
    plan.camera = detail::cameraFromJson(root["camera"]);
    if (auto side = root.optional("outer_side")) {
        const QString value = side->string();
        if (value != QLatin1String("normals") && value != QLatin1String("opposite"))
            side->fail(QStringLiteral("expected \"normals\" or \"opposite\""));
        plan.outerSideFlipped = value == QLatin1String("opposite");
    }
    const JsonField sets = root["sets"];
    for (qsizetype s = 0; s < sets.size(); ++s) {
        const JsonField f = sets.at(s);
        ViewpointSet set;
        set.name = f["name"].string();
        set.startPosition = f["start"]["position"].vec3();
        set.startAngleDeg = f["start"]["angle_deg"].number();
        set.criterionId = f["criterion"].string();
        if (auto params = f.optional("parameters"))
            set.criterionParameters = params->object().toVariantMap();
        const JsonField nodes = f["nodes"];
        set.nodes.reserve(static_cast<std::size_t>(nodes.size()));
        for (qsizetype k = 0; k < nodes.size(); ++k)
            set.nodes.push_back(nodeFromJson(nodes.at(k)));
        set.stats.nodes = set.nodes.size();
        plan.sets.push_back(std::move(set));
    }
    return plan;
}

Plan readPlanFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError((path + ": cannot open (" + file.errorString() + ")").toStdString());
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError)
        throw InputError((path + ": not valid JSON at offset " + QString::number(error.offset) +
                          " (" + error.errorString() + ")").toStdString());
    if (!doc.isObject())
        throw InputError((path + ": not a GeoCover plan (expected a JSON object)").toStdString());
    return planFromJson(doc.object(), path);
}

void writePlanFile(const Plan& plan, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw InputError((path + ": cannot write (" + file.errorString() + ")").toStdString());
    file.write(QJsonDocument(planToJson(plan)).toJson(QJsonDocument::Indented));
    if (!file.commit())
        throw InputError((path + ": cannot write (" + file.errorString() + ")").toStdString());
}

} // namespace geocover::document
