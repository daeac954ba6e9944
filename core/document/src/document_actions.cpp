// The Document's user actions: each validates its input, then pushes one undo command.
#include "background_jobs.h"
#include "document/commands/command_ids.h"
#include "document/commands/panel_commands.h"
#include "document/commands/session_commands.h"
#include "document/commands/set_commands.h"
#include "document/commands/settings_commands.h"
#include "document/criterion_provider.h"
#include "document/document.h"
#include "document/file_hash.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"

#include <QFileInfo>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

namespace geocover::document {
namespace {

const QStringList kUnits{QStringLiteral("mm"), QStringLiteral("cm"), QStringLiteral("m"),
                         QStringLiteral("in")};

[[noreturn]] void fail(const QString& message) {
    throw InputError(message.toStdString());
}

// pf steps of 0.05 accumulate binary rounding: keep pf on a 1e-6 grid so 1.1 + 0.05 is 1.15.
double tidyProjectionFactor(double pf) {
    return std::round(pf * 1e6) / 1e6;
}

PanelData makePanel(std::shared_ptr<const geometry::PanelMesh> mesh, const QString& sourcePath,
                    const QString& units, const QString& sha256) {
    if (!mesh || mesh->faceCount() == 0)
        fail(QStringLiteral("import: the panel has no triangles"));
    if (!kUnits.contains(units))
        fail("import: unknown unit '" + units + "' (known: " + kUnits.join(", ") + ")");
    PanelData panel;
    panel.mesh = std::move(mesh);
    panel.sourcePath = sourcePath;
    panel.units = units;
    panel.sourceSha256 = sha256.toLower();
    return panel;
}

/// The node moved onto `mesh` (closest point, the frame turned to the new tessellation normal,
/// the viewpoint at the same stand-off), or nothing when it lies farther than `toleranceMm`.
std::optional<planning::Node> reprojectNode(const geometry::PanelMesh& mesh,
                                            const planning::Node& node, double toleranceMm) {
    const geometry::SurfacePoint at = geometry::locateOnSurface(mesh, node.position);
    const geometry::Vec3 p = geometry::surfacePosition(mesh, at);
    if (!((p - node.position).norm() <= toleranceMm))
        return std::nullopt;
    geometry::Vec3 n = geometry::tessellationNormal(mesh, at);
    if (n.dot(node.normal) < 0.0)
        n = -n; // the inspected side stays the one the node was planned for
    geometry::Vec3 t = node.tangent - node.tangent.dot(n) * n;
    if (t.norm() < 1e-9)
        t = node.binormal.cross(n);
    t.normalize();
    planning::Node moved = node;
    const double standoff = (node.viewpoint.position - node.position).norm();
    moved.position = p;
    moved.normal = n;
    moved.tangent = t;
    moved.binormal = n.cross(t);
    moved.viewpoint = planning::viewpointAt(p, n, t, moved.binormal, standoff);
    return moved;
}

/// The saved sets as they are on a new panel: re-projected node by node, sets left empty gone.
std::vector<SavedSet> reprojectSets(const std::vector<SavedSet>& sets,
                                    const geometry::PanelMesh& mesh, double toleranceMm,
                                    ImportReport& report) {
    std::vector<SavedSet> result;
    for (const SavedSet& set : sets) {
        auto nodes = std::make_shared<SetNodes>();
        const bool withExtras = set.nodes->extras.size() == set.nodes->nodes.size();
        for (std::size_t k = 0; k < set.nodes->nodes.size(); ++k) {
            if (auto moved = reprojectNode(mesh, set.nodes->nodes[k], toleranceMm)) {
                nodes->nodes.push_back(std::move(*moved));
                if (withExtras)
                    nodes->extras.push_back(set.nodes->extras[k]);
            } else {
                ++report.droppedNodes;
            }
        }
        report.keptNodes += nodes->nodes.size();
        if (nodes->nodes.empty()) {
            ++report.droppedSets;
            continue;
        }
        SavedSet kept = set;
        kept.nodes = std::move(nodes);
        kept.stats.nodes = kept.nodeCount();
        result.push_back(std::move(kept));
    }
    return result;
}

} // namespace

const StartSession& Document::requireSession(SessionId id) const {
    const StartSession* s = session(id);
    if (!s)
        fail(QString("no start session with id %1").arg(idValue(id)));
    return *s;
}

const SavedSet& Document::requireSet(SetId id) const {
    const SavedSet* s = set(id);
    if (!s)
        fail(QString("no saved set with id %1").arg(idValue(id)));
    return *s;
}

ImportReport Document::importPanel(std::shared_ptr<const geometry::PanelMesh> mesh,
                                   const QString& sourcePath, const QString& units,
                                   const QString& sourceSha256, SetsOnImport sets,
                                   double toleranceMm) {
    PanelData panel = makePanel(std::move(mesh), sourcePath, units, sourceSha256);
    const QString text = hasPanel() ? tr("Replace panel") : tr("Import panel");
    return pushImport(std::move(panel), Eigen::Matrix4d::Identity(), false, sets, toleranceMm,
                      text);
}

ImportReport Document::reimportPanel(std::shared_ptr<const geometry::PanelMesh> mesh,
                                     const QString& sourcePath, const QString& units,
                                     const QString& sourceSha256, SetsOnImport sets,
                                     double toleranceMm) {
    PanelData panel = makePanel(std::move(mesh), sourcePath, units, sourceSha256);
    return pushImport(std::move(panel), m_data.placement, m_data.outerSideFlipped, sets,
                      toleranceMm, tr("Re-import panel"));
}

ImportReport Document::pushImport(PanelData panel, const Eigen::Matrix4d& placement, bool flipped,
                                  SetsOnImport sets, double toleranceMm, const QString& text) {
    if (!(toleranceMm >= 0.0))
        fail(QStringLiteral("import: the re-projection tolerance must not be negative"));
    // Start points are kept where they were in space, on the closest point of the new mesh.
    std::vector<StartSession> sessions = m_data.sessions;
    for (StartSession& s : sessions)
        if (s.start && m_data.panel.mesh)
            s.start = geometry::locateOnSurface(
                *panel.mesh, geometry::surfacePosition(*m_data.panel.mesh, *s.start));
    ImportReport report;
    std::vector<SavedSet> newSets;
    if (sets == SetsOnImport::Reproject) {
        newSets = reprojectSets(m_data.sets, *panel.mesh, toleranceMm, report);
    } else {
        for (const SavedSet& s : m_data.sets)
            report.droppedNodes += s.nodeCount();
        report.droppedSets = m_data.sets.size();
    }
    // The travel plan visits the old poses: it goes with them (planned again on export).
    TravelSettings travel = m_data.travel;
    if (!m_data.sets.empty())
        travel.result = {};
    m_undo->push(new ImportPanelCommand(*this, std::move(panel), placement, flipped,
                                        std::move(sessions), std::move(newSets), std::move(travel),
                                        text));
    return report;
}

std::size_t Document::nodesOffPanel(double toleranceMm, bool visibleOnly) const {
    std::size_t off = 0;
    for (const SavedSet& s : m_data.sets) {
        if (visibleOnly && !s.visible)
            continue;
        for (const planning::Node& n : s.nodes->nodes) {
            if (!hasPanel()) {
                ++off;
                continue;
            }
            const geometry::PanelMesh& mesh = *m_data.panel.mesh;
            const geometry::Vec3 p =
                geometry::surfacePosition(mesh, geometry::locateOnSurface(mesh, n.position));
            if (!((p - n.position).norm() <= toleranceMm))
                ++off;
        }
    }
    return off;
}

void Document::setPlacement(const Eigen::Matrix4d& placement) {
    if (!hasPanel())
        fail(QStringLiteral("placement: there is no panel to place"));
    validatePlacement(placement);
    if (placement == m_data.placement)
        return;
    m_undo->push(new SetPlacementCommand(*this, placement));
}

void Document::setOuterSideFlipped(bool flipped) {
    if (!hasPanel())
        fail(QStringLiteral("outer side: there is no panel"));
    if (flipped != m_data.outerSideFlipped)
        m_undo->push(new SetOuterSideCommand(*this, flipped));
}

void Document::setCamera(const planning::CameraModel& camera) {
    camera.validate();
    if (!sameCamera(camera, m_data.camera))
        m_undo->push(new SetCameraCommand(*this, &Document::applyCamera, m_data.camera, camera,
                                          tr("Change camera")));
}

void Document::setPlanningSettings(const PlanningSettings& settings) {
    if (!(settings.searchAngleDeg >= 0.0 && settings.searchAngleDeg <= 180.0))
        fail(QString("search angle %1 is out of range [0, 180] deg").arg(settings.searchAngleDeg));
    if (!(settings == m_data.planning))
        m_undo->push(new SetPlanningSettingsCommand(*this, &Document::applyPlanningSettings,
                                                    m_data.planning, settings,
                                                    tr("Change planning settings")));
}

SessionId Document::addSession(std::optional<geometry::SurfacePoint> start) {
    StartSession s;
    if (const StartSession* current = session(m_currentSession)) {
        s = *current;
        s.start.reset();
        s.extras = {};
    } else {
        s.projectionFactor = m_data.camera.projectionFactor;
        if (m_criteria && !m_criteria->ids().isEmpty()) {
            const QStringList ids = m_criteria->ids();
            s.criterionId =
                ids.contains(QStringLiteral("direct")) ? QStringLiteral("direct") : ids.front();
            s.criterionParameters = m_criteria->validate(s.criterionId, {});
        }
    }
    if (start) {
        if (!hasPanel() || start->face < 0 ||
            static_cast<std::size_t>(start->face) >= m_data.panel.mesh->faceCount())
            fail(QStringLiteral("start point: not on the panel"));
        s.start = start;
    }
    s.id = allocateSessionId();
    m_undo->push(new AddSessionCommand(*this, s));
    return s.id;
}

void Document::removeSession(SessionId id) {
    requireSession(id);
    m_undo->push(new RemoveSessionCommand(*this, id));
}

void Document::pushSessionEdit(const StartSession& after, int mergeId, const QString& text) {
    const StartSession& before = requireSession(after.id);
    if (after == before)
        return;
    m_undo->push(new SessionEditCommand(*this, before, after, mergeId, text));
}

void Document::setStartPoint(SessionId id, const geometry::SurfacePoint& point, bool dragging) {
    StartSession s = requireSession(id);
    if (!hasPanel() || point.face < 0 ||
        static_cast<std::size_t>(point.face) >= m_data.panel.mesh->faceCount() ||
        !std::isfinite(point.u) || !std::isfinite(point.v))
        fail(QStringLiteral("start point: not on the panel"));
    s.start = point;
    pushSessionEdit(s, dragging ? mergeId(CommandId::MoveStart) : kNoMerge, tr("Move start point"));
}

void Document::rotateStart(SessionId id, double deltaDeg) {
    setStartAngle(id, requireSession(id).angleDeg + deltaDeg);
}

void Document::setStartAngle(SessionId id, double angleDeg) {
    if (!std::isfinite(angleDeg))
        fail(QStringLiteral("start angle: not a finite number"));
    StartSession s = requireSession(id);
    // Kept in (-180, 180] so a long scroll does not grow the number without bound.
    s.angleDeg = std::remainder(angleDeg, 360.0);
    if (s.angleDeg == -180.0)
        s.angleDeg = 180.0;
    pushSessionEdit(s, mergeId(CommandId::RotateStart), tr("Rotate start direction"));
}

void Document::stepProjectionFactor(SessionId id, int steps) {
    using namespace planning::camera_limits;
    const double pf = requireSession(id).projectionFactor + kProjectionFactorStep * steps;
    setProjectionFactor(
        id, std::clamp(tidyProjectionFactor(pf), kMinProjectionFactor, kMaxProjectionFactor));
}

void Document::setProjectionFactor(SessionId id, double pf) {
    using namespace planning::camera_limits;
    if (!(pf >= kMinProjectionFactor && pf <= kMaxProjectionFactor))
        fail(QString("pf %1 is out of range [%2, %3]")
                 .arg(pf)
                 .arg(kMinProjectionFactor)
                 .arg(kMaxProjectionFactor));
    StartSession s = requireSession(id);
    s.projectionFactor = tidyProjectionFactor(pf);
    pushSessionEdit(s, mergeId(CommandId::ProjectionFactor), tr("Change pf"));
}

void Document::setCriterion(SessionId id, const QString& criterionId,
                            const QVariantMap& parameters) {
    StartSession s = requireSession(id);
    if (!m_criteria || !m_criteria->ids().contains(criterionId))
        fail("unknown criterion '" + criterionId +
             "' (available: " + (m_criteria ? m_criteria->ids().join(", ") : QString()) + ")");
    s.criterionId = criterionId;
    s.criterionParameters = m_criteria->validate(criterionId, parameters);
    pushSessionEdit(s, kNoMerge, tr("Change criterion"));
}

SetId Document::savePreview(SessionId id, const QString& name) {
    const StartSession& s = requireSession(id);
    const Preview& p = preview(id);
    if (isPreviewSaved(id))
        fail(tr("session %1: this preview is saved already; move or turn the start, or change "
                "pf, for a new one")
                 .arg(idValue(id)));
    if (p.state != PreviewState::Ready || !p.result || p.result->nodes.empty())
        fail(QString("session %1: no up-to-date preview to save").arg(idValue(id)));
    SavedSet set;
    set.name = name.isEmpty() ? tr("set %1").arg(m_data.sets.size() + 1) : name;
    set.session = id;
    set.origin = {p.result->nodes.front().position, s.angleDeg, s.projectionFactor, s.criterionId,
                  s.criterionParameters};
    // A pose already in a saved set is not saved twice (it would be visited twice).
    std::vector<planning::ViewpointPose> saved;
    for (const SavedSet& other : m_data.sets)
        for (const planning::Node& n : other.nodes->nodes)
            saved.push_back(n.viewpoint);
    auto nodes = std::make_shared<SetNodes>();
    nodes->nodes.reserve(p.result->nodes.size());
    for (const planning::Node& n : p.result->nodes) {
        const auto same = [&n](const planning::ViewpointPose& v) {
            return planning::samePose(v, n.viewpoint);
        };
        if (std::none_of(saved.begin(), saved.end(), same))
            nodes->nodes.push_back(detail::savedNode(n));
    }
    if (nodes->nodes.empty())
        fail(tr("session %1: every viewpoint of the preview is in a saved set already")
                 .arg(idValue(id)));
    set.nodes = std::move(nodes);
    set.stats = p.result->stats;
    set.stats.nodes = set.nodeCount();
    set.id = allocateSetId();
    set.colour = defaultSetColour(idValue(set.id));
    const SetId newId = set.id;
    m_undo->push(new AddSetCommand(*this, std::move(set), nullptr, id));
    return newId;
}

SetId Document::addSet(SavedSet set) {
    if (set.id == SetId::None || this->set(set.id))
        set.id = allocateSetId();
    if (!set.colour.isValid())
        set.colour = defaultSetColour(idValue(set.id));
    if (!set.nodes)
        set.nodes = std::make_shared<SetNodes>();
    const SetId id = set.id;
    m_undo->push(new AddSetCommand(*this, std::move(set)));
    return id;
}

void Document::renameSet(SetId id, const QString& name) {
    SavedSet s = requireSet(id);
    if (s.name == name)
        return;
    const SavedSet before = s;
    s.name = name;
    m_undo->push(new EditSetCommand(*this, before, s, tr("Rename set")));
}

void Document::recolourSet(SetId id, const QColor& colour) {
    if (!colour.isValid())
        fail(QStringLiteral("set colour: not a valid colour"));
    SavedSet s = requireSet(id);
    const QColor opaque = QColor::fromRgb(colour.rgb()); // the file keeps #rrggbb
    if (s.colour == opaque)
        return;
    const SavedSet before = s;
    s.colour = opaque;
    m_undo->push(new EditSetCommand(*this, before, s, tr("Recolour set")));
}

void Document::setSetVisible(SetId id, bool visible) {
    SavedSet s = requireSet(id);
    if (s.visible == visible)
        return;
    const SavedSet before = s;
    s.visible = visible;
    m_undo->push(new EditSetCommand(*this, before, s, visible ? tr("Show set") : tr("Hide set")));
}

void Document::deleteSet(SetId id) {
    requireSet(id);
    m_undo->push(new RemoveSetCommand(*this, id));
}

void Document::clearSets() {
    if (m_data.sets.empty())
        return;
    auto* clear = new QUndoCommand(tr("Clear sets"));
    for (const SavedSet& s : m_data.sets)
        new RemoveSetCommand(*this, s.id, clear);
    m_undo->push(clear);
}

void Document::setTravelSettings(const TravelSettings& settings, const QString& text) {
    if (!(settings == m_data.travel))
        m_undo->push(new SetTravelSettingsCommand(
            *this, &Document::applyTravelSettings, m_data.travel, settings,
            text.isEmpty() ? tr("Change travel settings") : text));
}

void Document::setExportSettings(const ExportSettings& settings) {
    if (!(settings == m_data.exportSettings))
        m_undo->push(new SetExportSettingsCommand(*this, &Document::applyExportSettings,
                                                  m_data.exportSettings, settings,
                                                  tr("Change export settings")));
}

void Document::recordExportedPrograms(const QStringList& files, const QString& postId,
                                      const QString& robot, const QDateTime& when) {
    // Every hash first: a file that cannot be read changes nothing.
    std::vector<ExportedProgram> records;
    for (const QString& file : files)
        records.push_back({QFileInfo(file).absoluteFilePath(), postId, robot,
                           when.toUTC().toString(Qt::ISODate), sha256OfFile(file)});
    if (records.empty())
        return;
    std::vector<ExportedProgram>& programs = m_data.exportedPrograms;
    for (ExportedProgram& record : records) {
        std::erase_if(programs, [&](const ExportedProgram& p) { return p.path == record.path; });
        programs.push_back(std::move(record));
    }
    touched();
    m_undo->resetClean(); // modified, and no undo or redo makes it look saved again
    emit exportedProgramsChanged();
}

} // namespace geocover::document
