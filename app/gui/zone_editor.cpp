#include "gui/zone_editor.h"

#include "document/document.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"
#include "planning/coverage.h"
#include "viewport/viewport.h"

#include <QRubberBand>
#include <algorithm>
#include <cmath>

namespace geocover::gui {

namespace {

/// Brush dabs along a drag at most this many pixels apart, so a fast stroke leaves no gaps.
constexpr double kDabSpacingPx = 4.0;

} // namespace

ZoneEditor::ZoneEditor(document::Document& document, viewport::Viewport& view, ZoneTools& tools,
                       QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_view(view)
    , m_tools(tools) {
    connect(&m_view, &viewport::Viewport::strokeStarted, this, [this](QPoint at, auto modifiers) {
        if (m_active)
            begin(at, modifiers);
    });
    connect(&m_view, &viewport::Viewport::strokeMoved, this, [this](QPoint at) {
        if (m_active && m_working)
            extend(at);
    });
    connect(&m_view, &viewport::Viewport::strokeFinished, this, [this](QPoint at) {
        if (m_active && m_working)
            finish(at);
    });
    connect(&m_document, &document::Document::zoneChanged, this, &ZoneEditor::refresh);
    connect(&m_document, &document::Document::documentReset, this, &ZoneEditor::refresh);
    connect(&m_document, &document::Document::panelChanged, this, &ZoneEditor::defaultBrushRadius);
    connect(&m_document, &document::Document::documentReset, this, &ZoneEditor::defaultBrushRadius);
    connect(&m_tools, &ZoneTools::wholePanelRequested, this, [this] {
        if (m_document.hasPanel())
            commit(planning::FaceMask(m_document.panelMesh()->faceCount(), 1),
                   tr("Zone: whole panel"));
    });
    connect(&m_tools, &ZoneTools::defaultZoneRequested, this,
            [this] { m_document.resetInspectionZone(); });
    connect(&m_tools, &ZoneTools::invertRequested, this, [this] {
        planning::FaceMask zone = m_document.inspectionZone();
        for (std::uint8_t& flag : zone)
            flag = flag ? 0 : 1;
        if (!zone.empty())
            commit(std::move(zone), tr("Invert inspection zone"));
    });
    defaultBrushRadius();
    refresh();
}

ZoneEditor::~ZoneEditor() {
    delete m_band; // a top-level widget (it must float over the 3-D window): not a child
}

std::array<std::uint8_t, 3> ZoneEditor::inZoneColour() {
    return {86, 156, 214}; // a clear blue, apart from the heat map's greens and red
}

std::vector<std::array<std::uint8_t, 3>> ZoneEditor::zoneColours(const planning::FaceMask& zone) {
    const auto outside = planning::heatmapColour(planning::HeatClass::OutsideZone);
    std::vector<std::array<std::uint8_t, 3>> colours(zone.size());
    for (std::size_t f = 0; f < zone.size(); ++f)
        colours[f] = zone[f] ? inZoneColour() : outside;
    return colours;
}

void ZoneEditor::setActive(bool active) {
    if (active == m_active)
        return;
    m_active = active;
    m_view.setStrokeMode(active);
    m_working.reset();
    if (m_band)
        m_band->hide();
    if (active)
        showZone(m_document.inspectionZone());
    else
        emit restoreColours();
}

void ZoneEditor::refresh() {
    if (m_document.hasPanel())
        m_tools.setSummary(planning::zoneArea(*m_document.panelMesh(), m_document.inspectionZone()),
                           panelArea(), m_document.hasCustomZone());
    else
        m_tools.setSummary(0.0, 0.0, false);
    if (m_active && !m_working)
        showZone(m_document.inspectionZone());
}

double ZoneEditor::panelArea() const {
    return planning::zoneArea(*m_document.panelMesh(), {});
}

void ZoneEditor::defaultBrushRadius() {
    // A fifth of the camera's footprint: fine enough to trace a boundary, big enough to paint.
    const planning::CameraModel& camera = m_document.camera();
    m_tools.setBrushRadiusMm(std::max(
        1.0, std::round(0.2 * std::min(camera.footprintWidthMm(), camera.footprintHeightMm()))));
}

void ZoneEditor::showZone(const planning::FaceMask& zone) {
    m_view.setFaceColours(zoneColours(zone));
}

void ZoneEditor::begin(QPoint at, Qt::KeyboardModifiers modifiers) {
    if (!m_document.hasPanel())
        return;
    m_removing = modifiers & Qt::ControlModifier;
    m_working = m_document.inspectionZone();
    m_lastPoint.reset();
    if (m_tools.tool() == ZoneTools::Tool::Box) {
        m_boxStart = at;
        if (!m_band)
            m_band = new QRubberBand(QRubberBand::Rectangle);
        m_band->setGeometry(QRect(m_view.mapToGlobal(at), QSize()));
        m_band->show();
        return;
    }
    applyAt(at);
}

void ZoneEditor::extend(QPoint at) {
    if (m_tools.tool() == ZoneTools::Tool::Box) {
        m_band->setGeometry(
            QRect(m_view.mapToGlobal(m_boxStart), m_view.mapToGlobal(at)).normalized());
        return;
    }
    // Dabs between the last one and here, so a quick stroke paints a continuous band.
    const QPoint from = m_lastPoint.value_or(at);
    const double length = std::hypot(at.x() - from.x(), at.y() - from.y());
    const int steps = std::max(1, static_cast<int>(std::ceil(length / kDabSpacingPx)));
    for (int k = 1; k <= steps; ++k) {
        const double t = double(k) / steps;
        applyAt(QPoint(static_cast<int>(std::lround(from.x() + t * (at.x() - from.x()))),
                       static_cast<int>(std::lround(from.y() + t * (at.y() - from.y())))));
    }
}

void ZoneEditor::applyAt(QPoint at) {
    m_lastPoint = at;
    const auto hit = m_view.pickPanel(at);
    if (!hit)
        return;
    const geometry::PanelMesh& mesh = *m_document.panelMesh();
    const bool on = !m_removing;
    if (m_tools.tool() == ZoneTools::Tool::Patch)
        planning::setPatch(mesh, *m_working, hit->face, on,
                           m_document.planningSettings().searchAngleDeg);
    else
        planning::paintZone(mesh, *m_working, hit->face, geometry::surfacePosition(mesh, *hit),
                            m_tools.brushRadiusMm(), on);
    showZone(*m_working);
}

void ZoneEditor::finish(QPoint at) {
    planning::FaceMask zone = std::move(*m_working);
    m_working.reset();
    QString text;
    switch (m_tools.tool()) {
    case ZoneTools::Tool::Box: {
        m_band->hide();
        for (const std::int32_t f : m_view.visibleFacesIn(QRect(m_boxStart, at).normalized()))
            zone[static_cast<std::size_t>(f)] = m_removing ? 0 : 1;
        text = m_removing ? tr("Remove box from zone") : tr("Add box to zone");
        break;
    }
    case ZoneTools::Tool::Brush:
        text = m_removing ? tr("Erase from zone") : tr("Paint zone");
        break;
    case ZoneTools::Tool::Patch:
        text = m_removing ? tr("Remove patch from zone") : tr("Add patch to zone");
        break;
    }
    commit(std::move(zone), text);
}

void ZoneEditor::commit(planning::FaceMask zone, const QString& text) {
    try {
        m_document.setInspectionZone(std::move(zone), text);
    } catch (const InputError& e) {
        emit failed(QString::fromStdString(e.what()));
    }
    refresh(); // shows the document's zone: the edit, or what it was before a refused one
}

} // namespace geocover::gui
