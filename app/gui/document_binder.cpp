#include "gui/document_binder.h"

#include "document/document.h"
#include "document/path_json.h"
#include "document/placement.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "gui/connect_all.h"
#include "planning/coverage.h"
#include "planning/footprint.h"
#include "planning/node_insertion.h"
#include "viewport/viewport.h"

#include <Eigen/LU>

namespace geocover::gui {
namespace {

using document::Document;

std::vector<planning::Footprint> footprintsOf(const geometry::PanelMesh& mesh,
                                              const std::vector<planning::Node>& nodes,
                                              const planning::CameraModel& camera) {
    std::vector<planning::Footprint> footprints;
    footprints.reserve(nodes.size());
    for (const planning::Node& node : nodes)
        footprints.push_back(planning::computeFootprint(mesh, node.viewpoint, camera));
    return footprints;
}

} // namespace

DocumentBinder::DocumentBinder(Document& document, viewport::Viewport& viewport, QObject* parent)
    : QObject(parent), m_document(document), m_viewport(viewport) {
    connect(&document, &Document::documentReset, this, &DocumentBinder::rebuild);
    connect(&document, &Document::panelChanged, this, [this] {
        updatePanel();
        updateStartFrame();
        updatePreview();
        for (const auto& set : m_document.sets())
            updateSet(set.id); // footprints lie on the new mesh
    });
    connectAll(
        &document, this,
        [this] {
            updateStartFrame();
            updatePreview();
        },
        &Document::placementChanged, &Document::outerSideChanged,
        &Document::currentSessionChanged);
    connect(&document, &Document::placementChanged, this, &DocumentBinder::updateTravelPath);
    connect(&document, &Document::sessionChanged, this, [this](document::SessionId id) {
        if (isCurrent(id))
            updateStartFrame();
    });
    connect(&document, &Document::sessionRemoved, this, [this](document::SessionId) {
        updateStartFrame();
        updatePreview();
    });
    connect(&document, &Document::previewStateChanged, this, [this](document::SessionId id) {
        if (isCurrent(id))
            updatePreview();
    });
    connect(&document, &Document::setAdded, this, [this](document::SetId id) {
        const document::SavedSet* set = m_document.set(id);
        if (set && isCurrent(set->session)) {
            m_savedResult = m_document.preview(set->session).result.get();
            updatePreview();
        }
        updateSet(id);
    });
    connect(&document, &Document::setChanged, this, &DocumentBinder::setChanged);
    connect(&document, &Document::setRemoved, this, [this](document::SetId id) {
        removeSet(id);
        m_savedResult = nullptr; // an undone save shows its preview again
        updatePreview();
    });
    connect(&document, &Document::cameraChanged, this, [this] {
        for (const auto& set : m_document.sets())
            updateSet(set.id);
    });
    connect(&document, &Document::travelSettingsChanged, this,
            &DocumentBinder::updateTravelPath);
    rebuild();
}

void DocumentBinder::setPreviewLineLength(double mm) {
    m_lineLengthMm = mm;
    updateStartFrame();
}

void DocumentBinder::setPaperYellowSets(bool on) {
    if (on == m_paperYellow)
        return;
    m_paperYellow = on;
    for (const auto& [id, uuid] : m_setViews)
        if (const document::SavedSet* set = m_document.set(id))
            m_viewport.setSavedSetColour(uuid, drawnColour(*set));
}

std::optional<QColor> DocumentBinder::drawnColour(const document::SavedSet& set) const {
    if (m_paperYellow)
        return std::nullopt;
    return set.colour;
}

bool DocumentBinder::isCurrent(document::SessionId sessionId) const {
    return sessionId == m_document.currentSession();
}

void DocumentBinder::rebuild() {
    for (const auto& [id, uuid] : m_setViews)
        m_viewport.removeSavedSet(uuid);
    m_setViews.clear();
    m_drawnNodes.clear();
    m_drawnColours.clear();
    updatePanel();
    updateStartFrame();
    updatePreview();
    for (const auto& set : m_document.sets())
        updateSet(set.id);
    updateTravelPath();
}

void DocumentBinder::updatePanel() {
    m_viewport.setFaceColours({}); // a heat map belongs to the mesh it was computed on
    m_viewport.setPanel(m_document.panelMesh());
}

void DocumentBinder::updateStartFrame() {
    const document::StartSession* session = m_document.session(m_document.currentSession());
    if (!m_document.hasPanel() || !session || !session->start) {
        m_viewport.setStartFrame(std::nullopt);
        return;
    }
    const geometry::PanelMesh& mesh = *m_document.panelMesh();
    planning::InsertionOptions options;
    options.flipOuterSide = m_document.outerSideFlipped();
    options.searchAngleDeg = m_document.planningSettings().searchAngleDeg;
    try {
        const planning::Node start = planning::makeStartNode(
            mesh,
            planning::StartSpec{*session->start, session->angleDeg,
                                document::defaultStartDirection(m_document.placement())},
            options);
        geometry::TraceOptions trace;
        trace.searchAngleDeg = options.searchAngleDeg;
        m_viewport.setStartFrame(viewport::makeStartFrameView(
            mesh, *session->start, start.normal, start.tangent, m_lineLengthMm, trace));
    } catch (const InputError&) {
        m_viewport.setStartFrame(std::nullopt); // no tangent direction here: nothing to draw
    }
}

void DocumentBinder::updatePreview() {
    const document::Preview& preview = m_document.preview(m_document.currentSession());
    if (!m_document.hasPanel() || !preview.result ||
        preview.state == document::PreviewState::None ||
        preview.state == document::PreviewState::Failed ||
        preview.result.get() == m_savedResult) {
        m_viewport.clearPreview();
        return;
    }
    const planning::CameraModel camera = m_document.sessionCamera(m_document.currentSession());
    const auto& nodes = preview.result->nodes;
    m_viewport.setPreview(viewport::makeSetView(
        nodes, footprintsOf(*m_document.panelMesh(), nodes, camera), camera));
}

void DocumentBinder::updateSet(document::SetId id) {
    const document::SavedSet* set = m_document.set(id);
    if (!set || !m_document.hasPanel())
        return;
    planning::CameraModel camera = m_document.camera();
    camera.projectionFactor = set->origin.projectionFactor;
    const auto& nodes = set->nodes->nodes;
    viewport::SetView view = viewport::makeSetView(
        nodes, footprintsOf(*m_document.panelMesh(), nodes, camera), camera);
    // Each set in its own colour, the one the Project tree and the Viewpoints table show; or
    // all in the paper's yellow (§2.5) when the user prefers it.
    view.colour = drawnColour(*set);
    auto [it, added] = m_setViews.try_emplace(id, QUuid::createUuid());
    m_viewport.setSavedSet(it->second, view);
    m_drawnNodes[id] = set->nodes.get();
    m_drawnColours[id] = set->colour;
    m_viewport.setSavedSetVisible(it->second, set->visible);
}

void DocumentBinder::setChanged(document::SetId id) {
    const document::SavedSet* set = m_document.set(id);
    const auto view = m_setViews.find(id);
    if (!set || view == m_setViews.end() || m_drawnNodes[id] != set->nodes.get()) {
        updateSet(id);
        return;
    }
    // A rename, recolour or visibility toggle: the footprints still hold.
    if (m_drawnColours[id] != set->colour) {
        m_viewport.setSavedSetColour(view->second, drawnColour(*set));
        m_drawnColours[id] = set->colour;
    }
    m_viewport.setSavedSetVisible(view->second, set->visible);
}

void DocumentBinder::removeSet(document::SetId id) {
    const auto it = m_setViews.find(id);
    if (it == m_setViews.end())
        return;
    m_viewport.removeSavedSet(it->second);
    m_setViews.erase(it);
    m_drawnNodes.erase(id);
    m_drawnColours.erase(id);
}

void DocumentBinder::updateTravelPath() {
    const QJsonObject& json = m_document.travelSettings().result;
    if (json.isEmpty()) {
        m_viewport.setTravelPath({});
        return;
    }
    try {
        const document::TravelResult travel = document::travelFromJson(json, tr("travel plan"));
        const Eigen::Matrix4d toPanel = m_document.placement().inverse();
        std::vector<geometry::Vec3> points;
        points.reserve(travel.path.waypoints.size());
        for (const planning::Waypoint& w : travel.path.waypoints)
            points.push_back(document::placePoint(toPanel, w.pose.position));
        m_viewport.setTravelPath(std::move(points));
    } catch (const InputError&) {
        m_viewport.setTravelPath({}); // the project loader validated it; nothing sensible to draw
    }
}

void DocumentBinder::showCoverage(const planning::CoverageResult* coverage) {
    if (!coverage || !m_document.hasPanel() ||
        coverage->faceViewCount.size() != m_document.panelMesh()->faceCount()) {
        m_viewport.setFaceColours({});
        return;
    }
    viewport::HeatMapView heat = viewport::makeHeatMapView(*coverage);
    m_viewport.setFaceColours(heat.colours, std::move(heat.detail));
}

std::optional<viewport::ViewpointRef>
DocumentBinder::refFor(const ViewpointKey& address) const {
    if (address.set == document::SetId::None)
        return viewport::ViewpointRef{QUuid(), address.index};
    const auto it = m_setViews.find(address.set);
    if (it == m_setViews.end())
        return std::nullopt;
    return viewport::ViewpointRef{it->second, address.index};
}

std::optional<ViewpointKey> DocumentBinder::keyFor(const viewport::ViewpointRef& ref) const {
    if (ref.isPreview())
        return ViewpointKey{document::SetId::None, ref.index};
    for (const auto& [id, uuid] : m_setViews)
        if (uuid == ref.set)
            return ViewpointKey{id, ref.index};
    return std::nullopt;
}

} // namespace geocover::gui
