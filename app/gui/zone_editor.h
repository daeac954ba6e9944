#pragma once

#include "planning/inspection_zone.h"
#include "widgets/zone_tools.h"

#include <QObject>
#include <QPoint>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

class QRubberBand;

namespace geocover::document {
class Document;
}
namespace geocover::viewport {
class Viewport;
}

namespace geocover::gui {

/// Edits the Document's inspection zone from the viewport while active: the left button runs
/// the ZoneTools' tool (patch, brush or box; Ctrl removes), the panel shows the zone (in it:
/// blue, outside: the heat map's grey), and each stroke becomes one undo step when the button
/// comes up. Inactive, it leaves the viewport to the window (stroke mode off, colours given
/// back through `restoreColours`).
class ZoneEditor : public QObject {
    Q_OBJECT
public:
    ZoneEditor(document::Document& document, viewport::Viewport& view, ZoneTools& tools,
               QObject* parent = nullptr);
    ~ZoneEditor() override;

    void setActive(bool active);
    bool isActive() const { return m_active; }

    /// The colours the panel shows for a zone.
    static std::vector<std::array<std::uint8_t, 3>> zoneColours(const planning::FaceMask& zone);
    static std::array<std::uint8_t, 3> inZoneColour();

signals:
    /// The editor let go of the panel's colours: the window shows its heat map again (or none).
    void restoreColours();
    /// An edit was refused (e.g. nothing would be left in the zone).
    void failed(const QString& message);

private:
    void begin(QPoint at, Qt::KeyboardModifiers modifiers);
    void extend(QPoint at);
    void finish(QPoint at);
    void applyAt(QPoint at);
    void commit(planning::FaceMask zone, const QString& text);
    void showZone(const planning::FaceMask& zone);
    void refresh(); ///< the document's zone changed
    double panelArea() const;
    void defaultBrushRadius();

    document::Document& m_document;
    viewport::Viewport& m_view;
    ZoneTools& m_tools;
    bool m_active = false;
    bool m_removing = false;
    std::optional<planning::FaceMask> m_working; ///< the zone during a stroke
    std::optional<QPoint> m_lastPoint;           ///< where the brush last painted
    QPoint m_boxStart;
    QRubberBand* m_band = nullptr;
};

} // namespace geocover::gui
