// The inspection zone of the Document: the default one derived on demand, the engineer's edits
// as undo steps.
#include "document/commands/settings_commands.h"
#include "document/document.h"
#include "geometry/error.h"
#include "geometry/panel_mesh.h"

#include <QUndoStack>
#include <algorithm>

namespace geocover::document {

namespace {

using ZonePointer = std::shared_ptr<const planning::FaceMask>;
using SetZoneCommand = SetValueCommand<ZonePointer>;

const planning::FaceMask kNoZone;

} // namespace

const planning::FaceMask& Document::inspectionZone() const {
    if (!hasPanel())
        return kNoZone;
    return m_data.panel.zone ? *m_data.panel.zone : defaultZone();
}

const planning::FaceMask& Document::defaultZone() const {
    // Derived from the mesh, the side and the sharp angle; every change to those resets it.
    if (!m_defaultZone) {
        planning::ZoneOptions options;
        options.flipOuterSide = m_data.outerSideFlipped;
        options.sharpAngleDeg = m_data.planning.searchAngleDeg;
        m_defaultZone = std::make_shared<const planning::FaceMask>(
            planning::defaultInspectionZone(*m_data.panel.mesh, options));
    }
    return *m_defaultZone;
}

void Document::setInspectionZone(planning::FaceMask zone, const QString& text) {
    if (!hasPanel())
        throw InputError("inspection zone: there is no panel");
    const std::size_t faces = m_data.panel.mesh->faceCount();
    if (zone.size() != faces)
        throw InputError(QString("inspection zone: %1 flags for a panel of %2 faces")
                             .arg(zone.size())
                             .arg(faces)
                             .toStdString());
    for (std::uint8_t& flag : zone)
        flag = flag ? 1 : 0;
    if (std::none_of(zone.begin(), zone.end(), [](std::uint8_t f) { return f != 0; }))
        throw InputError("inspection zone: no face is left in the zone (nothing to inspect)");
    if (zone == inspectionZone())
        return;
    // Stored as the default when it is the default, so it keeps following the inspected side.
    ZonePointer after = zone == defaultZone()
                            ? nullptr
                            : std::make_shared<const planning::FaceMask>(std::move(zone));
    m_undo->push(new SetZoneCommand(*this, &Document::applyZone, m_data.panel.zone,
                                    std::move(after),
                                    text.isEmpty() ? tr("Edit inspection zone") : text));
}

void Document::resetInspectionZone() {
    if (m_data.panel.zone)
        m_undo->push(new SetZoneCommand(*this, &Document::applyZone, m_data.panel.zone, nullptr,
                                        tr("Reset inspection zone")));
}

void Document::applyZone(const ZonePointer& zone) {
    if (zone == m_data.panel.zone)
        return;
    m_data.panel.zone = zone;
    touched();
    abandonAutoCoverage(tr("the inspection zone changed"));
    emit zoneChanged();
}

} // namespace geocover::document
