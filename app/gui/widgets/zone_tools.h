#pragma once

#include <QWidget>

class QButtonGroup;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace geocover::gui {

/// The Inspection Zone dock's controls: which tool the left button uses on the panel (a patch
/// between sharp edges, a brush on the surface, a box in the view), the brush radius, whole-
/// panel / default / invert, and the zone's figures. It only asks; the zone editor acts.
class ZoneTools : public QWidget {
    Q_OBJECT
public:
    enum class Tool { Patch, Brush, Box };

    explicit ZoneTools(QWidget* parent = nullptr);

    Tool tool() const;
    void setTool(Tool tool);
    double brushRadiusMm() const;
    void setBrushRadiusMm(double radiusMm);
    /// The zone's area of the panel's and whether it is the engineer's or the default.
    void setSummary(double zoneMm2, double panelMm2, bool custom);
    QString summary() const;

signals:
    void toolChanged(geocover::gui::ZoneTools::Tool tool);
    void wholePanelRequested();
    void defaultZoneRequested();
    void invertRequested();

private:
    QButtonGroup* m_tools = nullptr;
    QDoubleSpinBox* m_radius = nullptr;
    QLabel* m_summary = nullptr;
};

} // namespace geocover::gui
