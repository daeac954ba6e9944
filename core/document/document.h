#pragma once

#include "document/plan.h"
#include "document/planning_jobs.h"
#include "document/project_data.h"
#include "document/project_json.h"

#include <QDateTime>
#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

class QThreadPool;
class QTimer;
class QUndoCommand;
class QUndoStack;

namespace geocover::planning {
class CoverageModelCache;
}

namespace geocover::document {

class CoveragePlannerProvider;
class CriterionProvider;
class RobotProvider;
struct CellReachability;
struct CellSimulation;
struct BaseMap;
namespace detail {
struct PreviewJob;
struct AutoCoverageJob;
struct CoverageJob;
struct RobotJob;
struct RobotJobs;
struct SimulationJob;
struct SimulationJobs;
} // namespace detail

/// An autosave file found on disk, to offer for recovery after a crash.
struct RecoveryFile {
    QString path;        ///< the autosave file
    QString projectPath; ///< the project it was written for; empty for an untitled document
    QDateTime modified;
};

/// Which frame Document::plan() reports in.
enum class PlanFrame { Panel, World };

/// What importing a panel does to the saved sets.
enum class SetsOnImport {
    Reproject, ///< keep them, each node moved onto the new panel; nodes farther away are dropped
    Discard,   ///< start over: delete every saved set with the import (one undo step)
};

/// How far a saved node may lie from a new panel and still be moved onto it (mm).
inline constexpr double kReprojectToleranceMm = 2.0;

/// What an import did to the saved sets.
struct ImportReport {
    std::size_t keptNodes = 0;
    std::size_t droppedNodes = 0; ///< farther than the tolerance from the new panel, or discarded
    std::size_t droppedSets = 0;  ///< sets left without a node (deleted)
};

/// The GeoCover document (FreeCAD's App side: it knows nothing of drawing). It owns the project
/// data, one QUndoStack, the derived previews and the background work that makes them.
///
/// Three groups of members:
/// * Reading: the state as it is now, plus previews.
/// * User actions: every user-visible change, each pushed onto undoStack() as a command (the
///   GUI and the CLI call these). They validate their input and throw InputError before pushing.
/// * Direct edits (`apply...`, private): the primitives the undo commands use, which are the
///   Document's friends. They change the state and emit the change signals but record nothing.
///
/// Change signals are fine-grained and carry stable ids, so views keep one view object per
/// session or set. Background work (previews, automatic coverage, autosave) never blocks the
/// caller; its results arrive by signal on the document's thread. waitForPreview() and
/// waitForAutoCoverage() wait synchronously (tests, CLI).
class Document : public QObject {
    Q_OBJECT

public:
    /// `criteria` (may be null: no planning, no criterion checks) must outlive the document.
    explicit Document(const CriterionProvider* criteria = nullptr, QObject* parent = nullptr);
    ~Document() override;

    // --- Reading --------------------------------------------------------------------------
    const ProjectData& data() const { return m_data; }
    const PanelData& panel() const { return m_data.panel; }
    bool hasPanel() const { return !m_data.panel.empty(); }
    /// The panel mesh in panel coordinates (null without a panel).
    const std::shared_ptr<const geometry::PanelMesh>& panelMesh() const {
        return m_data.panel.mesh;
    }
    const Eigen::Matrix4d& placement() const { return m_data.placement; }
    bool outerSideFlipped() const { return m_data.outerSideFlipped; }
    const planning::CameraModel& camera() const { return m_data.camera; }
    /// The inspection zone (docs/design.md, "Inspection zone"), one flag a panel face: the
    /// engineer's when hasCustomZone(), else the default of the panel and the inspected side.
    /// Coverage, automatic coverage and their figures count it only. Empty without a panel.
    const planning::FaceMask& inspectionZone() const;
    bool hasCustomZone() const { return m_data.panel.zone != nullptr; }
    const PlanningSettings& planningSettings() const { return m_data.planning; }
    const std::vector<StartSession>& sessions() const { return m_data.sessions; }
    const StartSession* session(SessionId id) const;
    const std::vector<SavedSet>& sets() const { return m_data.sets; }
    const SavedSet* set(SetId id) const;
    const TravelSettings& travelSettings() const { return m_data.travel; }
    const ExportSettings& exportSettings() const { return m_data.exportSettings; }
    /// Program files exported from the project (recordExportedPrograms), oldest first.
    const std::vector<ExportedProgram>& exportedPrograms() const { return m_data.exportedPrograms; }
    /// The session's camera: the document's camera with the session's pf.
    planning::CameraModel sessionCamera(SessionId id) const;
    /// The saved sets as a plan (travel planning, coverage, export), in world coordinates
    /// by default.
    Plan plan(PlanFrame frame = PlanFrame::World, bool visibleOnly = false) const;
    /// The canonical JSON of the document (what is saved; see projectToJson).
    QJsonObject toJson(const ProjectJsonOptions& options = {}) const;
    const CriterionProvider* criteria() const { return m_criteria; }
    QUndoStack* undoStack() const { return m_undo; }

    /// The session the user is working on (view state: not saved, not undone); None when none.
    SessionId currentSession() const { return m_currentSession; }
    void setCurrentSession(SessionId id);

    // --- File -----------------------------------------------------------------------------
    QString filePath() const { return m_filePath; }
    /// True when the undo stack is away from its clean state (the last save or load).
    bool isModified() const;
    /// Empties the document (no panel, default camera, no sessions or sets); clears undo.
    void clear();
    /// Loads a .cppproj. On any error throws InputError and leaves the document untouched.
    void load(const QString& path);
    /// Takes over data read elsewhere (readProjectFile in the background); clears undo.
    void adopt(ProjectData data, const QString& filePath);
    /// Saves atomically to `path` (default: filePath()); marks the stack clean and removes the
    /// recovery file. Throws InputError.
    void save(const QString& path = {});

    // --- Autosave and recovery --------------------------------------------------------------
    /// Autosave every `ms` milliseconds while modified (0: off, the default).
    void setAutosaveInterval(int ms);
    int autosaveInterval() const;
    /// Where this document autosaves: <project>.cppproj.autosave beside a saved project, else
    /// untitled-<id>.cppproj.autosave in untitledRecoveryDir().
    QString recoveryFilePath() const;
    /// Writes the recovery file now, in the calling thread. Throws InputError.
    void autosaveNow();
    /// Removes this document's recovery file (after a save, or when the user discards changes).
    void discardRecoveryFile();
    /// Loads an autosave file: the document becomes its content, modified, with the file path
    /// of the project it was written for. Throws InputError (document untouched).
    void recover(const QString& autosavePath);
    static QString recoveryFileFor(const QString& projectPath);
    /// QStandardPaths::AppDataLocation/recovery.
    static QString untitledRecoveryDir();
    /// The recovery file of `projectPath` if it exists and is newer than the project; with an
    /// empty path, every untitled recovery file. Newest first.
    static std::vector<RecoveryFile> findRecoveryFiles(const QString& projectPath = {});

    // --- User actions (undoable) -----------------------------------------------------------
    /// Imports a panel (already imported and cleaned by the caller, in mm) with its source
    /// file's path, unit and SHA-256 (sha256OfFile). Resets placement and outer side; sessions
    /// keep their start points, moved to the closest point of the new panel. Saved sets are
    /// re-projected (nodes farther than `toleranceMm` from the new panel dropped) or discarded;
    /// a travel plan of changed sets is dropped with them. One undo step.
    ImportReport importPanel(std::shared_ptr<const geometry::PanelMesh> mesh,
                             const QString& sourcePath, const QString& units,
                             const QString& sourceSha256,
                             SetsOnImport sets = SetsOnImport::Reproject,
                             double toleranceMm = kReprojectToleranceMm);
    /// Like importPanel, but keeps placement and outer side (re-import of a changed source).
    ImportReport reimportPanel(std::shared_ptr<const geometry::PanelMesh> mesh,
                               const QString& sourcePath, const QString& units,
                               const QString& sourceSha256,
                               SetsOnImport sets = SetsOnImport::Reproject,
                               double toleranceMm = kReprojectToleranceMm);
    /// Saved nodes (visible sets only when asked) farther than `toleranceMm` from the panel:
    /// viewpoints that must not go into a program. All of them without a panel.
    std::size_t nodesOffPanel(double toleranceMm = kReprojectToleranceMm,
                              bool visibleOnly = false) const;
    /// Panel → world rigid transform; throws InputError for anything else or without a panel.
    void setPlacement(const Eigen::Matrix4d& placement);
    /// Inspect the side opposite to the face normals (or not).
    void setOuterSideFlipped(bool flipped);
    /// Width, height, vfov, d0 and the default pf for new sessions; validated.
    void setCamera(const planning::CameraModel& camera);
    void setPlanningSettings(const PlanningSettings& settings);
    /// Makes `zone` (one flag a panel face) the inspection zone, one undo step named `text`
    /// (default "Edit inspection zone"); nothing when it is the zone already. A zone equal to
    /// the default is stored as the default (it then follows the inspected side). Throws
    /// InputError without a panel, for a wrong size or for an empty zone.
    void setInspectionZone(planning::FaceMask zone, const QString& text = {});
    /// Back to the default zone (one undo step; nothing when it is the default already).
    void resetInspectionZone();

    /// A new session (copying angle, pf and criterion of the current one, or the defaults) and
    /// makes it current. Returns its id.
    SessionId addSession(std::optional<geometry::SurfacePoint> start = std::nullopt);
    void removeSession(SessionId id);
    /// Moves the start point. `dragging`: part of one drag, merged with the previous move.
    void setStartPoint(SessionId id, const geometry::SurfacePoint& point, bool dragging = false);
    /// Turns the start direction (merges with the previous rotation: one wheel scroll).
    void rotateStart(SessionId id, double deltaDeg);
    void setStartAngle(SessionId id, double angleDeg);
    /// pf ± steps × 0.05 (merges with the previous pf change), clamped to [0.05, 10].
    void stepProjectionFactor(SessionId id, int steps);
    void setProjectionFactor(SessionId id, double pf);
    /// Validates the parameters through the CriterionProvider (throws InputError).
    void setCriterion(SessionId id, const QString& criterionId, const QVariantMap& parameters);

    /// Saves the session's ready preview as a new set; returns its id. Viewpoints that are in a
    /// saved set already (same pose) are left out. The preview is then empty until the session
    /// or what it is planned on changes (isPreviewSaved). Throws InputError when there is no
    /// ready preview or every viewpoint of it is saved already.
    SetId savePreview(SessionId id, const QString& name = {});
    /// True after the session's preview was saved and before anything changed it.
    bool isPreviewSaved(SessionId id) const { return m_spentPreviews.count(id) > 0; }
    /// Adds a set as given (id and colour assigned when 0 / invalid). Returns its id.
    SetId addSet(SavedSet set);
    void renameSet(SetId id, const QString& name);
    void recolourSet(SetId id, const QColor& colour);
    void setSetVisible(SetId id, bool visible);
    void deleteSet(SetId id);
    /// Deletes every saved set (one undo step).
    void clearSets();
    /// `text` names the undo step (default "Change travel settings").
    void setTravelSettings(const TravelSettings& settings, const QString& text = {});
    void setExportSettings(const ExportSettings& settings);
    /// Records program files just written, with their SHA-256 read now, the post-processor, the
    /// cell's robot (empty: none) and the time; a record of the same path is replaced. Not
    /// undoable: the files exist whatever the history does, and an undo must not make the
    /// report forget a program handed on. Marks the project modified (the next save keeps it).
    /// Throws InputError, recording nothing, when a file cannot be read.
    void recordExportedPrograms(const QStringList& files, const QString& postId,
                                const QString& robot,
                                const QDateTime& when = QDateTime::currentDateTimeUtc());

    // --- Previews (background) --------------------------------------------------------------
    const Preview& preview(SessionId id) const;
    /// Starts computing the session's preview; supersedes a running one. False (and the state
    /// None or Failed) when it cannot be planned.
    bool requestPreview(SessionId id);
    void requestAllPreviews();
    void cancelPreview(SessionId id);
    void cancelAllPreviews();
    /// Waits for every running preview and delivers the results (signals emitted) before
    /// returning. False on timeout.
    bool waitForPreview(int timeoutMs = -1);
    bool isPreviewRunning() const;
    /// On: every change that makes a preview stale computes it again (coalesced through the
    /// event loop). Off by default.
    void setAutoPreview(bool on);
    bool autoPreview() const { return m_autoPreview; }

    // --- Automatic coverage (background) -----------------------------------------------------
    /// Where automatic coverage gets its planners (plugins: the programs hand one in; none:
    /// requestAutoCoverage refuses). Must outlive the document.
    void setCoveragePlannerProvider(const CoveragePlannerProvider* planners) {
        m_planners = planners;
    }
    const CoveragePlannerProvider* coveragePlanners() const { return m_planners; }
    /// Starts automatic coverage with the request's planner; its sets are added as one macro
    /// when it finishes. A change to the panel, camera or sets meanwhile cancels it. Throws
    /// InputError for a bad request (unknown planner or criterion, a bad value).
    void requestAutoCoverage(const AutoCoverageRequest& request);
    void cancelAutoCoverage();
    bool waitForAutoCoverage(int timeoutMs = -1);
    bool isAutoCoverageRunning() const { return m_autoJob != nullptr; }
    const AutoCoverageOutcome& lastAutoCoverage() const { return m_autoOutcome; }

    // --- Coverage evaluation (background) ----------------------------------------------------
    /// Evaluates the coverage of the visible saved sets: the inspection zone on the inspected
    /// side, with the document's camera. Supersedes a running evaluation. The result stays (and
    /// a finished automatic coverage run leaves its own) until the panel, the camera, the side,
    /// the zone or the sets (which are shown included) change: then it is dropped, and a running
    /// evaluation stops. Throws InputError without a panel or a visible saved viewpoint.
    void requestCoverageEvaluation();
    void cancelCoverageEvaluation();
    bool waitForCoverageEvaluation(int timeoutMs = -1);
    bool isCoverageEvaluationRunning() const { return m_coverageJob != nullptr; }
    /// The coverage of the sets as they are now; empty when not evaluated since the last change.
    const std::optional<planning::CoverageResult>& coverage() const { return m_coverage; }
    /// The coverage samples kept between evaluations and automatic coverage runs of the panel
    /// (planning::CoverageModelCache: rebuilt when the mesh, zone, side, camera or the coverage
    /// options change; let go when the panel changes or the document is reset).
    const planning::CoverageModelCache& coverageModels() const { return *m_coverageModels; }
    /// The same cache, shared: for work on other threads that outlives a snapshot of the
    /// document (the report). The cache is thread-safe and only a memo of the panel's samples.
    std::shared_ptr<planning::CoverageModelCache> sharedCoverageModels() const {
        return m_coverageModels;
    }

    // --- Robot cell (document_cell.cpp, document_robot_jobs.cpp) -----------------------------
    /// The robot cell (docs/design.md, "The robot cell"); empty when no robot is chosen.
    const std::optional<RobotCell>& cell() const { return m_data.cell; }
    /// Makes `cell` the robot cell, one undo step named `text` (default "Change robot cell");
    /// nothing when it is the cell already. Throws InputError (validateCell) before pushing.
    /// Consecutive calls with the same `mergeKey` (≥ 0, e.g. one per form field) merge into
    /// one undo step: a spin box held on its arrow, or typed into, is one change.
    void setCell(std::optional<RobotCell> cell, const QString& text = {}, int mergeKey = -1);
    /// Where robots and solvers come from (null: no robot jobs); must outlive the document.
    void setRobotProvider(const RobotProvider* robots);
    const RobotProvider* robotProvider() const;
    /// Checks in the background which saved viewpoints (world frame, every set) the cell's
    /// robot reaches; the result is reachability() until the cell, the panel placement or a
    /// set's nodes change. Throws InputError without a cell, a provider or viewpoints, or when
    /// the robot cannot be loaded.
    void requestReachability();
    /// Searches the base position in the background (robot::placeBase, x, y and yaw on the
    /// floor at the base's z) over every saved viewpoint; the best base becomes the cell's as
    /// one undo step, its reachability and the floor map (baseMap()) are kept. The grid step and
    /// yaw step default to the cell's (RobotCell::placementStepMm, placementYawStepDeg), the
    /// yaws searched are the cell's range.
    void requestRobotPlacement(std::optional<double> stepMm = {},
                               std::optional<double> yawStepDeg = {});
    void cancelRobotJob();
    /// Waits for the running robot job and delivers it (signals emitted). False on timeout.
    bool waitForRobotJob(int timeoutMs = -1);
    bool isRobotJobRunning() const;
    /// The last reachability check of the current cell and sets; null when none.
    std::shared_ptr<const CellReachability> reachability() const;
    /// The last placement search's floor map, while robot, mount, thresholds and viewpoints
    /// are unchanged (moving the base keeps it); null when none.
    std::shared_ptr<const BaseMap> baseMap() const;

    // --- Simulation of the travel path (document_simulation.cpp) -----------------------------
    /// Simulates in the background the program the cell's robot runs over the travel path
    /// (core/motion: joint solutions, collisions, cycle time; the CLI's default settings with
    /// the path's approach and dwell), against the placed panel. The result is simulation()
    /// until the cell, the panel or its placement, the travel path or a set's nodes change.
    /// Throws InputError without a cell, a provider, a panel or a travel path, or when the
    /// robot cannot be loaded.
    void requestSimulation();
    void cancelSimulation();
    /// Waits for the running simulation and delivers it (signals emitted). False on timeout.
    bool waitForSimulation(int timeoutMs = -1);
    bool isSimulationRunning() const;
    /// The last simulation of the current cell and travel path; null when none.
    std::shared_ptr<const CellSimulation> simulation() const;

    /// Position in sessions() / sets(), or -1.
    std::ptrdiff_t sessionIndex(SessionId id) const;
    std::ptrdiff_t setIndex(SetId id) const;

signals:
    void panelChanged();
    void placementChanged();
    void outerSideChanged();
    void cameraChanged();
    void planningSettingsChanged();
    /// inspectionZone() may have changed: the zone was edited, or the panel, inspected side or
    /// sharp angle it is derived from changed.
    void zoneChanged();
    void sessionAdded(geocover::document::SessionId sessionId);
    void sessionRemoved(geocover::document::SessionId sessionId);
    void sessionChanged(geocover::document::SessionId sessionId);
    void currentSessionChanged(geocover::document::SessionId sessionId);
    /// preview(sessionId).state changed (also when only the result became stale).
    void previewStateChanged(geocover::document::SessionId sessionId);
    void previewReady(geocover::document::SessionId sessionId);
    void previewFailed(geocover::document::SessionId sessionId, const QString& message);
    void setAdded(geocover::document::SetId setId);
    void setRemoved(geocover::document::SetId setId);
    void setChanged(geocover::document::SetId setId);
    void travelSettingsChanged();
    void exportSettingsChanged();
    void exportedProgramsChanged();
    /// Fraction of a running automatic coverage done, and the coverable coverage reached so far
    /// (−1 while the planner does not know it).
    void autoCoverageProgress(double fraction, double coverage);
    void autoCoverageFinished(bool finished, const QString& message);
    /// Fraction of a running coverage evaluation.
    void coverageProgress(double fraction);
    /// A coverage evaluation ended: finished, or not (cancelled, failed or superseded: why).
    void coverageEvaluationFinished(bool finished, const QString& message);
    /// coverage() was set or dropped.
    void coverageChanged();
    /// Everything changed (load, clear): views rebuild from scratch.
    void documentReset();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);
    void autosaved(const QString& path);
    void autosaveFailed(const QString& message);
    void cellChanged();
    /// reachability() or baseMap() changed (computed, or dropped as stale).
    void reachabilityChanged();
    void robotJobProgress(int done, int total);
    void robotJobFinished(bool finished, const QString& message);
    /// simulation() was set or dropped.
    void simulationChanged();
    void simulationProgress(double fraction);
    /// A simulation ended: finished (the figures), or not (cancelled, failed, superseded: why).
    void simulationFinished(bool finished, const QString& message);

private:
    // --- Direct edits: for the undo commands only (they are friends) ------------------------
    friend class ImportPanelCommand;
    friend class SetPlacementCommand;
    friend class SetOuterSideCommand;
    friend class AddSessionCommand;
    friend class RemoveSessionCommand;
    friend class SessionEditCommand;
    friend class AddSetCommand;
    friend class RemoveSetCommand;
    friend class EditSetCommand;
    // The settings commands (SetValueCommand) get a pointer to their apply member from the
    // Document's own user actions.
    /// Replaces the panel and, before any signal, the sessions with these ids (their start
    /// points moved onto the new mesh), so no view sees a start point on the wrong mesh.
    void applyPanel(const PanelData& panel, const std::vector<StartSession>& sessions);
    void applyPlacement(const Eigen::Matrix4d& placement);
    void applyOuterSide(bool flipped);
    void applyCamera(const planning::CameraModel& camera);
    void applyPlanningSettings(const PlanningSettings& settings);
    /// null: the default zone.
    void applyZone(const std::shared_ptr<const planning::FaceMask>& zone);
    void applyInsertSession(std::size_t index, const StartSession& session);
    void applyRemoveSession(SessionId id);
    void applySession(const StartSession& session); ///< replaces the session with its id
    void applyInsertSet(std::size_t index, const SavedSet& set);
    /// Makes the saved sets exactly `sets` (removing, inserting and replacing by id).
    void applySets(const std::vector<SavedSet>& sets);
    /// Marks the session's preview as saved (empty, not recomputed) or not.
    void applyPreviewSaved(SessionId id, bool saved);
    void applyRemoveSet(SetId id);
    void applySet(const SavedSet& set); ///< replaces the set with its id
    void applyTravelSettings(const TravelSettings& settings);
    void applyExportSettings(const ExportSettings& settings);
    void applyCell(const std::optional<RobotCell>& cell);
    SessionId allocateSessionId() { return SessionId{m_nextSessionId++}; }
    SetId allocateSetId() { return SetId{m_nextSetId++}; }

    const StartSession& requireSession(SessionId id) const;
    const SavedSet& requireSet(SetId id) const;
    void pushSessionEdit(const StartSession& after, int mergeId, const QString& text);
    void replaceAll(ProjectData data, const QString& filePath);
    void setFilePath(const QString& path);
    void touched();
    const planning::FaceMask& defaultZone() const; ///< with a panel; cached in m_defaultZone
    ProjectData withCurrentSession() const;        ///< what save and autosave write
    void markSavedPreviews();                      ///< after a load: sessions whose set is saved
    ImportReport pushImport(PanelData panel, const Eigen::Matrix4d& placement, bool flipped,
                            SetsOnImport sets, double toleranceMm, const QString& text);
    // previews
    void invalidatePreview(SessionId id);
    void invalidateAllPreviews();
    void deliverPreview(std::shared_ptr<detail::PreviewJob> job); // by value: may be a member
    void setPreviewState(SessionId id, PreviewState state, const QString& error = {});
    void flushPreviewRequests();
    std::vector<geometry::Vec3> savedPositions() const;
    planning::InsertionOptions insertionOptions(const planning::CameraModel& camera) const;
    // automatic coverage
    void deliverAutoCoverage(std::shared_ptr<detail::AutoCoverageJob> job);
    void abandonAutoCoverage(const QString& reason);
    // coverage evaluation
    void deliverCoverage(const std::shared_ptr<detail::CoverageJob>& job);
    void abandonCoverageEvaluation(const QString& reason);
    void setCoverage(std::optional<planning::CoverageResult> coverage);
    void dropCoverage(); ///< what it was computed on changed
    // autosave
    void autosaveTick();
    // robot cell
    void initRobotJobs();
    void dropRobotResults(bool keepMap, const QString& reason);
    void startRobotJob(std::shared_ptr<detail::RobotJob> job);
    void deliverRobotJob(const std::shared_ptr<detail::RobotJob>& job);
    // simulation
    void initSimulation();
    void deliverSimulation(const std::shared_ptr<detail::SimulationJob>& job);
    void dropSimulation(const QString& reason);

    const CriterionProvider* m_criteria;
    const CoveragePlannerProvider* m_planners = nullptr;
    ProjectData m_data;
    mutable std::shared_ptr<const planning::FaceMask> m_defaultZone; // derived; null: not yet
    QUndoStack* m_undo;
    QString m_filePath;
    SessionId m_currentSession = SessionId::None;
    int m_nextSessionId = 1; // the next ids' values
    int m_nextSetId = 1;

    std::map<SessionId, Preview> m_previews;
    std::map<SessionId, quint64> m_previewGeneration;
    std::map<SessionId, std::shared_ptr<detail::PreviewJob>> m_previewJobs;
    std::set<SessionId> m_previewRequests; // auto preview, coalesced
    std::set<SessionId> m_spentPreviews;   // saved as a set: empty until the session changes
    quint64 m_generationCounter = 0;
    bool m_autoPreview = false;
    QTimer* m_previewTimer;
    QThreadPool* m_previewPool;

    std::shared_ptr<detail::AutoCoverageJob> m_autoJob;
    AutoCoverageOutcome m_autoOutcome;
    QThreadPool* m_autoPool;

    std::shared_ptr<detail::CoverageJob> m_coverageJob;
    std::optional<planning::CoverageResult> m_coverage;
    std::shared_ptr<planning::CoverageModelCache> m_coverageModels; ///< shared with the workers
    QThreadPool* m_coveragePool;
    QThreadPool* m_savePool;

    QTimer* m_autosaveTimer;
    QString m_untitledRecoveryPath;
    quint64 m_revision = 0, m_autosavedRevision = 0;

    std::shared_ptr<detail::SimulationJobs> m_simulation; // stops before the rest goes
    std::shared_ptr<detail::RobotJobs> m_robot; // last: its jobs stop before the rest goes
};

} // namespace geocover::document
