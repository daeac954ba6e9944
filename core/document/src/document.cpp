// The Document's state, its direct edits and its file handling. User actions (undo commands)
// are in document_actions.cpp, background work in document_background.cpp, autosave in
// document_autosave.cpp.
#include "document/document.h"

#include "background_jobs.h"
#include "document/criterion_provider.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "geometry/surface_point.h"
#include "planning/coverage_model_cache.h"

#include <QFileInfo>
#include <QThread>
#include <QThreadPool>
#include <QTimer>
#include <QUndoStack>
#include <QUuid>
#include <algorithm>

namespace geocover::document {

Document::Document(const CriterionProvider* criteria, QObject* parent)
    : QObject(parent)
    , m_criteria(criteria)
    , m_undo(new QUndoStack(this))
    , m_previewTimer(new QTimer(this))
    , m_previewPool(new QThreadPool(this))
    , m_autoPool(new QThreadPool(this))
    , m_coveragePool(new QThreadPool(this))
    , m_savePool(new QThreadPool(this))
    , m_autosaveTimer(new QTimer(this)) {
    // One preview thread per spare core: a newer request cancels the older one for the same
    // session, so more threads would only help several sessions at once.
    m_previewPool->setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
    m_autoPool->setMaxThreadCount(1);
    m_coveragePool->setMaxThreadCount(1);
    m_savePool->setMaxThreadCount(1);
    m_previewTimer->setSingleShot(true);
    m_previewTimer->setInterval(0);
    connect(m_previewTimer, &QTimer::timeout, this, &Document::flushPreviewRequests);
    connect(m_autosaveTimer, &QTimer::timeout, this, &Document::autosaveTick);
    // A coverage evaluation is of the sets (and which are shown), the mesh, camera, side and
    // zone it was computed on: a change to any of them drops it rather than keep a stale one.
    for (const auto signal : {&Document::documentReset, &Document::panelChanged,
                              &Document::cameraChanged, &Document::outerSideChanged,
                              &Document::zoneChanged})
        connect(this, signal, this, &Document::dropCoverage);
    for (const auto signal : {&Document::setAdded, &Document::setRemoved, &Document::setChanged})
        connect(this, signal, this, &Document::dropCoverage);
    // The kept samples are keyed on their inputs, so a stale model is never used; a new panel
    // or document only lets the old one's memory go sooner.
    m_coverageModels = std::make_shared<planning::CoverageModelCache>();
    for (const auto signal : {&Document::documentReset, &Document::panelChanged})
        connect(this, signal, this, [this] { m_coverageModels->clear(); });
    connect(m_undo, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
    m_untitledRecoveryPath = untitledRecoveryDir() + QStringLiteral("/untitled-") +
                             QUuid::createUuid().toString(QUuid::WithoutBraces) +
                             QStringLiteral(".cppproj.autosave");
    initRobotJobs();
    initSimulation();
}

Document::~Document() {
    // Workers hold snapshots only, but they post their results to this object: stop them and
    // wait, so nothing runs or arrives once the members are gone.
    for (auto& [id, job] : m_previewJobs)
        job->cancel();
    if (m_autoJob)
        m_autoJob->cancel();
    if (m_coverageJob)
        m_coverageJob->cancel();
    m_previewPool->waitForDone();
    m_autoPool->waitForDone();
    m_coveragePool->waitForDone();
    m_savePool->waitForDone();
    m_undo->clear(); // commands refer to this document
}

const StartSession* Document::session(SessionId id) const {
    const std::ptrdiff_t k = sessionIndex(id);
    return k < 0 ? nullptr : &m_data.sessions[static_cast<std::size_t>(k)];
}

const SavedSet* Document::set(SetId id) const {
    const std::ptrdiff_t k = setIndex(id);
    return k < 0 ? nullptr : &m_data.sets[static_cast<std::size_t>(k)];
}

std::ptrdiff_t Document::sessionIndex(SessionId id) const {
    const auto it = std::find_if(m_data.sessions.begin(), m_data.sessions.end(),
                                 [id](const StartSession& s) { return s.id == id; });
    return it == m_data.sessions.end() ? -1 : it - m_data.sessions.begin();
}

std::ptrdiff_t Document::setIndex(SetId id) const {
    const auto it = std::find_if(m_data.sets.begin(), m_data.sets.end(),
                                 [id](const SavedSet& s) { return s.id == id; });
    return it == m_data.sets.end() ? -1 : it - m_data.sets.begin();
}

planning::CameraModel Document::sessionCamera(SessionId id) const {
    planning::CameraModel camera = m_data.camera;
    if (const StartSession* s = session(id))
        camera.projectionFactor = s->projectionFactor;
    return camera;
}

Plan Document::plan(PlanFrame frame, bool visibleOnly) const {
    Plan plan;
    plan.meshFile = QFileInfo(m_data.panel.sourcePath).fileName();
    plan.camera = m_data.camera;
    const bool world = frame == PlanFrame::World;
    for (const SavedSet& s : m_data.sets) {
        if (visibleOnly && !s.visible)
            continue;
        ViewpointSet set;
        set.name = s.name;
        set.startPosition =
            world ? placePoint(m_data.placement, s.origin.startPosition) : s.origin.startPosition;
        set.startAngleDeg = s.origin.startAngleDeg;
        set.criterionId = s.origin.criterionId;
        set.criterionParameters = s.origin.criterionParameters;
        set.stats = s.stats;
        set.nodes.reserve(s.nodeCount());
        for (const planning::Node& n : s.nodes->nodes)
            set.nodes.push_back(world ? placeNode(m_data.placement, n) : n);
        plan.sets.push_back(std::move(set));
    }
    return plan;
}

QJsonObject Document::toJson(const ProjectJsonOptions& options) const {
    return projectToJson(m_data, options);
}

void Document::setCurrentSession(SessionId id) {
    if (id != SessionId::None && !session(id))
        return;
    if (id == m_currentSession)
        return;
    m_currentSession = id;
    emit currentSessionChanged(id);
}

// --- File ------------------------------------------------------------------------------------

bool Document::isModified() const {
    return !m_undo->isClean();
}

void Document::clear() {
    replaceAll(ProjectData{}, QString());
}

void Document::load(const QString& path) {
    ProjectData data = readProjectFile(path, m_criteria); // throws before anything changes
    replaceAll(std::move(data), QFileInfo(path).absoluteFilePath());
}

void Document::adopt(ProjectData data, const QString& filePath) {
    replaceAll(std::move(data),
               filePath.isEmpty() ? filePath : QFileInfo(filePath).absoluteFilePath());
}

void Document::save(const QString& path) {
    const QString target = path.isEmpty() ? m_filePath : QFileInfo(path).absoluteFilePath();
    if (target.isEmpty())
        throw InputError("save: no file name given for an untitled project");
    writeProjectFile(withCurrentSession(), target);
    const QString oldRecovery = recoveryFilePath();
    setFilePath(target);
    m_undo->setClean();
    m_autosavedRevision = m_revision;
    m_savePool->waitForDone(); // an autosave in flight must not recreate the file afterwards
    QFile::remove(oldRecovery);
    QFile::remove(recoveryFilePath());
}

ProjectData Document::withCurrentSession() const {
    ProjectData data = m_data; // cheap: the mesh and the saved nodes are shared
    data.currentSession = m_currentSession;
    return data;
}

void Document::replaceAll(ProjectData data, const QString& filePath) {
    cancelAllPreviews();
    abandonAutoCoverage(tr("the document was replaced"));
    m_previewRequests.clear();
    m_previewJobs.clear();
    m_previews.clear();
    m_previewGeneration.clear();
    m_data = std::move(data);
    m_defaultZone.reset();
    m_nextSessionId = 1;
    for (const StartSession& s : m_data.sessions)
        m_nextSessionId = std::max(m_nextSessionId, idValue(s.id) + 1);
    m_nextSetId = 1;
    for (const SavedSet& s : m_data.sets)
        m_nextSetId = std::max(m_nextSetId, idValue(s.id) + 1);
    for (const StartSession& s : m_data.sessions)
        m_previews[s.id] = Preview{};
    m_undo->clear();
    m_undo->setClean();
    setFilePath(filePath);
    touched();
    m_autosavedRevision = m_revision;
    m_spentPreviews.clear();
    markSavedPreviews();
    m_currentSession = m_data.sessions.empty() ? SessionId::None : m_data.sessions.front().id;
    if (session(m_data.currentSession))
        m_currentSession = m_data.currentSession; // reopened where it was saved
    m_data.currentSession = SessionId::None; // view state lives in m_currentSession, not in the project data
    emit documentReset();
    emit currentSessionChanged(m_currentSession);
    if (m_autoPreview)
        for (const StartSession& s : m_data.sessions)
            invalidatePreview(s.id);
}

void Document::markSavedPreviews() {
    // A reopened project shows no leftover preview either: a session unchanged since its set
    // was saved from it has its preview saved.
    if (!hasPanel())
        return;
    for (const StartSession& s : m_data.sessions) {
        if (!s.start)
            continue;
        const geometry::Vec3 start = geometry::surfacePosition(*m_data.panel.mesh, *s.start);
        for (const SavedSet& set : m_data.sets)
            if (set.session == s.id && (set.origin.startPosition - start).norm() < 1e-6 &&
                set.origin.startAngleDeg == s.angleDeg &&
                set.origin.projectionFactor == s.projectionFactor &&
                set.origin.criterionId == s.criterionId &&
                set.origin.criterionParameters == s.criterionParameters)
                m_spentPreviews.insert(s.id);
    }
}

void Document::setFilePath(const QString& path) {
    if (path == m_filePath)
        return;
    m_filePath = path;
    emit filePathChanged(path);
}

void Document::touched() {
    ++m_revision;
}

// --- Direct edits ------------------------------------------------------------------------------

void Document::applyPanel(const PanelData& panel, const std::vector<StartSession>& sessions) {
    m_data.panel = panel;
    m_defaultZone.reset();
    m_spentPreviews.clear();
    for (const StartSession& s : sessions)
        if (const std::ptrdiff_t k = sessionIndex(s.id); k >= 0)
            m_data.sessions[static_cast<std::size_t>(k)] = s;
    touched();
    abandonAutoCoverage(tr("the panel changed"));
    emit panelChanged();
    emit zoneChanged();
    for (const StartSession& s : sessions)
        emit sessionChanged(s.id);
    invalidateAllPreviews();
}

void Document::applyPlacement(const Eigen::Matrix4d& placement) {
    if (placement == m_data.placement)
        return;
    m_data.placement = placement;
    m_spentPreviews.clear();
    touched();
    abandonAutoCoverage(tr("the panel moved"));
    emit placementChanged();
    invalidateAllPreviews(); // the default start direction is the world X axis
}

void Document::applyOuterSide(bool flipped) {
    if (flipped == m_data.outerSideFlipped)
        return;
    m_data.outerSideFlipped = flipped;
    m_defaultZone.reset();
    m_spentPreviews.clear();
    touched();
    abandonAutoCoverage(tr("the inspected side changed"));
    emit outerSideChanged();
    emit zoneChanged();
    invalidateAllPreviews();
}

void Document::applyCamera(const planning::CameraModel& camera) {
    m_data.camera = camera;
    m_spentPreviews.clear();
    touched();
    abandonAutoCoverage(tr("the camera changed"));
    emit cameraChanged();
    invalidateAllPreviews();
}

void Document::applyPlanningSettings(const PlanningSettings& settings) {
    const bool sharpAngleChanged = settings.searchAngleDeg != m_data.planning.searchAngleDeg;
    m_data.planning = settings;
    if (sharpAngleChanged)
        m_defaultZone.reset();
    m_spentPreviews.clear();
    touched();
    abandonAutoCoverage(tr("the planning settings changed"));
    emit planningSettingsChanged();
    if (sharpAngleChanged)
        emit zoneChanged();
    invalidateAllPreviews();
}

void Document::applyInsertSession(std::size_t index, const StartSession& session) {
    index = std::min(index, m_data.sessions.size());
    m_data.sessions.insert(m_data.sessions.begin() + static_cast<std::ptrdiff_t>(index), session);
    m_nextSessionId = std::max(m_nextSessionId, idValue(session.id) + 1);
    m_previews[session.id] = Preview{};
    touched();
    emit sessionAdded(session.id);
    if (m_autoPreview)
        invalidatePreview(session.id);
}

void Document::applyRemoveSession(SessionId id) {
    const std::ptrdiff_t k = sessionIndex(id);
    if (k < 0)
        return;
    cancelPreview(id);
    m_previews.erase(id);
    m_previewGeneration.erase(id);
    m_previewRequests.erase(id);
    m_spentPreviews.erase(id);
    m_data.sessions.erase(m_data.sessions.begin() + k);
    touched();
    if (m_currentSession == id) {
        const auto& all = m_data.sessions;
        m_currentSession =
            all.empty() ? SessionId::None : all[std::min(static_cast<std::size_t>(k), all.size() - 1)].id;
        emit currentSessionChanged(m_currentSession);
    }
    emit sessionRemoved(id);
}

void Document::applySession(const StartSession& session) {
    const std::ptrdiff_t k = sessionIndex(session.id);
    if (k < 0)
        return;
    m_data.sessions[static_cast<std::size_t>(k)] = session;
    m_spentPreviews.erase(session.id); // a changed session makes a new preview
    touched();
    emit sessionChanged(session.id);
    invalidatePreview(session.id);
}

void Document::applyInsertSet(std::size_t index, const SavedSet& set) {
    index = std::min(index, m_data.sets.size());
    m_data.sets.insert(m_data.sets.begin() + static_cast<std::ptrdiff_t>(index), set);
    m_nextSetId = std::max(m_nextSetId, idValue(set.id) + 1);
    touched();
    abandonAutoCoverage(tr("the saved sets changed"));
    emit setAdded(set.id);
    invalidateAllPreviews(); // the near-saved rule sees the new nodes
}

void Document::applySets(const std::vector<SavedSet>& sets) {
    std::vector<SetId> gone;
    for (const SavedSet& s : m_data.sets)
        if (std::none_of(sets.begin(), sets.end(), [&s](const SavedSet& t) { return t.id == s.id; }))
            gone.push_back(s.id);
    for (SetId id : gone)
        applyRemoveSet(id);
    for (std::size_t k = 0; k < sets.size(); ++k) {
        const SavedSet* current = set(sets[k].id);
        if (!current)
            applyInsertSet(k, sets[k]);
        else if (!(*current == sets[k]))
            applySet(sets[k]);
    }
}

void Document::applyPreviewSaved(SessionId id, bool saved) {
    if (!session(id))
        return;
    if (saved) {
        if (const auto it = m_previewJobs.find(id); it != m_previewJobs.end()) {
            it->second->cancel();
            m_previewJobs.erase(it);
        }
        m_previewRequests.erase(id);
        m_previewGeneration[id] = ++m_generationCounter;
        m_spentPreviews.insert(id);
        setPreviewState(id, PreviewState::None); // drops the result: nothing left to save
    } else if (m_spentPreviews.erase(id) > 0) {
        invalidatePreview(id);
    }
}

void Document::applyRemoveSet(SetId id) {
    const std::ptrdiff_t k = setIndex(id);
    if (k < 0)
        return;
    m_spentPreviews.erase(m_data.sets[static_cast<std::size_t>(k)].session); // may plan again
    m_data.sets.erase(m_data.sets.begin() + k);
    touched();
    abandonAutoCoverage(tr("the saved sets changed"));
    emit setRemoved(id);
    invalidateAllPreviews();
}

void Document::applySet(const SavedSet& set) {
    const std::ptrdiff_t k = setIndex(set.id);
    if (k < 0)
        return;
    const bool nodesChanged = m_data.sets[static_cast<std::size_t>(k)].nodes != set.nodes;
    m_data.sets[static_cast<std::size_t>(k)] = set;
    touched();
    emit setChanged(set.id);
    if (nodesChanged) {
        abandonAutoCoverage(tr("the saved sets changed"));
        invalidateAllPreviews();
    }
}

void Document::applyTravelSettings(const TravelSettings& settings) {
    m_data.travel = settings;
    touched();
    emit travelSettingsChanged();
}

void Document::applyExportSettings(const ExportSettings& settings) {
    m_data.exportSettings = settings;
    touched();
    emit exportSettingsChanged();
}

} // namespace geocover::document
