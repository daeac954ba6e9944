#pragma once

#include "document/robot_cell.h"
#include "geometry/mesh.h"
#include "geometry/surface_point.h"
#include "planning/camera_model.h"
#include "planning/inspection_zone.h"
#include "planning/node.h"
#include "planning/node_insertion.h"

#include <Eigen/Core>
#include <QColor>
#include <QJsonObject>
#include <QString>
#include <QVariantMap>
#include <memory>
#include <optional>
#include <vector>

namespace geocover::geometry {
class PanelMesh;
}

/// The plain data a GeoCover project is made of (everything a .cppproj holds). The Document owns
/// one ProjectData and changes it through its API; the project file reads and writes it.
///
/// Frames: the mesh, start points, nodes and viewpoints are in panel coordinates (millimetres,
/// as imported). `placement` maps panel coordinates to the world (cell) frame; planning uses the
/// world X axis for the default start direction, and Document::plan() gives world coordinates
/// for travel planning and export.
namespace geocover::document {

/// Stable identity of a start session or a saved set (never reused within a document). Their
/// own types, so a set id cannot be passed for a session id, or either for an index: made from a
/// number only explicitly (SessionId{3}), read with idValue(). The value 0 is "none".
enum class SessionId : int { None = 0 };
enum class SetId : int { None = 0 };
constexpr int idValue(SessionId id) {
    return static_cast<int>(id);
}
constexpr int idValue(SetId id) {
    return static_cast<int>(id);
}

/// The imported panel: the cleaned mesh (shared read-only, also across threads) and where it
/// came from, so it can be offered for re-import.
struct PanelData {
    std::shared_ptr<const geometry::PanelMesh> mesh; ///< null: no panel yet
    QString sourcePath;                   ///< the file it was imported from (may since have moved)
    QString sourceSha256;                 ///< lowercase hex SHA-256 of that file; empty if unknown
    QString units = QStringLiteral("mm"); ///< unit the source's numbers were read in
    /// The inspection zone the engineer chose, one flag a face of `mesh`; null: the default zone
    /// (planning::defaultInspectionZone for the inspected side). Part of the panel, so a new
    /// panel starts from its default zone and undoing the import brings the old zone back.
    std::shared_ptr<const planning::FaceMask> zone;

    bool empty() const { return !mesh; }
};

/// Planning settings that are not part of the camera.
struct PlanningSettings {
    double searchAngleDeg = 30.0; ///< a fold above this ends a geodesic (docs/algorithms.md)
    bool operator==(const PlanningSettings&) const = default;
};

/// A start session: where the user starts node insertion and how; its preview is derived
/// (Document::preview) and not part of the project.
struct StartSession {
    SessionId id = SessionId::None;
    std::optional<geometry::SurfacePoint> start; ///< not placed yet when empty
    double angleDeg = 0.0;                       ///< start direction turned about the normal
    double projectionFactor = 1.1; ///< pf of this session (the camera's pf is the default)
    QString criterionId;
    QVariantMap criterionParameters; ///< validated by the CriterionProvider
    QJsonObject extras;              ///< unknown fields of a newer file, written back

    bool operator==(const StartSession& other) const;
};

/// What a saved set was made from (a snapshot: the session may change or go afterwards).
struct SetOrigin {
    geometry::Vec3 startPosition = geometry::Vec3::Zero();
    double startAngleDeg = 0.0;
    double projectionFactor = 1.1;
    QString criterionId;
    QVariantMap criterionParameters;
    bool operator==(const SetOrigin&) const = default;
};

/// The nodes of a saved set: immutable once made, so snapshots for undo share them.
struct SetNodes {
    std::vector<planning::Node> nodes; ///< positions and frames; no geodesics, no surface points
    std::vector<QJsonObject> extras;   ///< empty, or one per node: unknown fields of a newer file
};

/// A saved set of viewpoints.
struct SavedSet {
    SetId id = SetId::None;
    QString name;
    QColor colour;
    bool visible = true;
    SessionId session = SessionId::None; ///< the session it came from; None: automatic coverage
    SetOrigin origin;
    std::shared_ptr<const SetNodes> nodes = std::make_shared<SetNodes>();
    planning::InsertionStats stats;
    QJsonObject extras;

    std::size_t nodeCount() const { return nodes ? nodes->nodes.size() : 0; }
    bool operator==(const SavedSet& other) const;
};

/// Travel planning: the planner plugin, its settings and the last plan it made, owned by the
/// travel code (opaque here).
struct TravelSettings {
    QString plannerId = QStringLiteral("boustrophedon");
    QJsonObject parameters;
    QJsonObject result; ///< the last travel plan (path JSON); empty when none
    bool operator==(const TravelSettings&) const = default;
};

/// Export: the post-processor plugin and its settings (opaque here).
struct ExportSettings {
    QString postId = QStringLiteral("kuka-krl");
    QJsonObject parameters;
    bool operator==(const ExportSettings&) const = default;
};

/// A program file written by File → Export Program or `geocover-cli export --record`, as it was
/// then: the report lists it and says whether the file on disk still has this SHA-256.
struct ExportedProgram {
    QString path;    ///< absolute
    QString postId;  ///< the post-processor that wrote it
    QString robot;   ///< the robot cell's robot; empty: exported without a cell
    QString timeUtc; ///< ISO 8601, UTC ("2026-12-17T05:40:00Z")
    QString sha256;  ///< lowercase hex
    bool operator==(const ExportedProgram&) const = default;
};

/// Everything in a project.
struct ProjectData {
    PanelData panel;
    Eigen::Matrix4d placement = Eigen::Matrix4d::Identity(); ///< panel → world, rigid
    bool outerSideFlipped = false; ///< true: the side opposite to the face normals is inspected
    planning::CameraModel camera;  ///< its pf is the default for new sessions
    PlanningSettings planning;
    std::vector<StartSession> sessions;
    std::vector<SavedSet> sets;
    TravelSettings travel;
    ExportSettings exportSettings;
    /// Program files exported from this project, oldest first, one record a path (optional in
    /// the file: older projects have none).
    std::vector<ExportedProgram> exportedPrograms;
    /// The robot cell (docs/design.md, "The robot cell"); empty: no robot chosen yet (and in files
    /// before format 1.2).
    std::optional<RobotCell> cell;
    /// The session the user was working on when the file was saved (view state, not undone:
    /// Document::save writes it, loading makes it current again); 0: none or not recorded.
    SessionId currentSession = SessionId::None;
    /// Unknown fields of a newer file outside sessions and sets, by object (written back).
    QJsonObject extras;
};

bool sameSurfacePoint(const geometry::SurfacePoint& a, const geometry::SurfacePoint& b);
bool sameCamera(const planning::CameraModel& a, const planning::CameraModel& b);
/// The colour of the n-th saved set (n from 1), from a palette of ten distinct colours.
QColor defaultSetColour(int n);

} // namespace geocover::document
