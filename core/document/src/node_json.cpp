#include "node_json.h"

#include "geometry/error.h"
#include "project_json_parts.h"

namespace geocover::document::detail {

QJsonObject viewpointToJson(const planning::ViewpointPose& v) {
    return QJsonObject{{"position", vecToJson(v.position)},
                       {"axis", vecToJson(v.axis)},
                       {"right", vecToJson(v.right)},
                       {"up", vecToJson(v.up)}};
}

QJsonObject nodeToJson(const planning::Node& n) {
    return QJsonObject{{"i", n.index.i},
                       {"j", n.index.j},
                       {"position", vecToJson(n.position)},
                       {"normal", vecToJson(n.normal)},
                       {"tangent", vecToJson(n.tangent)},
                       {"binormal", vecToJson(n.binormal)},
                       {"leaf", n.leaf},
                       {"viewpoint", viewpointToJson(n.viewpoint)}};
}

QJsonObject insertionStatsToJson(const planning::InsertionStats& s) {
    return QJsonObject{{"nodes", static_cast<qint64>(s.nodes)},
                       {"leaves", static_cast<qint64>(s.leaves)},
                       {"rejected_off_mesh", static_cast<qint64>(s.rejectedOffMesh)},
                       {"rejected_near_saved", static_cast<qint64>(s.rejectedNearSaved)},
                       {"rejected_by_criterion", static_cast<qint64>(s.rejectedByCriterion)},
                       {"rejected_overlap", static_cast<qint64>(s.rejectedOverlap)},
                       {"traces", static_cast<qint64>(s.traces)},
                       {"faces_crossed", static_cast<qint64>(s.facesCrossed)},
                       {"capped", s.capped},
                       {"elapsed_ms", s.elapsedMs}};
}

planning::CameraModel cameraFromJson(const JsonField& f) {
    using namespace planning::camera_limits;
    planning::CameraModel c;
    c.widthPx = f["width_px"].integer(kMinPx, kMaxPx);
    c.heightPx = f["height_px"].integer(kMinPx, kMaxPx);
    c.vfovDeg = f["vfov_deg"].number(kMinVfovDeg, kMaxVfovDeg);
    c.standoffMm = f["d0_mm"].number(kMinStandoffMm, kMaxStandoffMm);
    c.projectionFactor = f["pf"].number(kMinProjectionFactor, kMaxProjectionFactor);
    try {
        c.validate();
    } catch (const InputError& e) {
        f.fail(QString::fromStdString(e.what()));
    }
    return c;
}

} // namespace geocover::document::detail
