#pragma once

#include "document/robot_cell.h"

#include <QDialog>
#include <array>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace geocover::gui {

/// Travel → Simulation Settings (the Travel dock's Settings…): how the robot cell's program is
/// simulated — the collision margin, the floor, the camera body, the home pose, the share of the
/// joints' speed, their acceleration, the camera trigger, the watch distance, the flip penalty
/// and whether the clearance is measured at every viewpoint (document::CellSimulationSettings,
/// geocover-cli simulate's options). Restore Defaults gives the CLI's defaults back.
class SimulationSettingsDialog : public QDialog {
    Q_OBJECT

public:
    explicit SimulationSettingsDialog(const document::CellSimulationSettings& settings,
                                      QWidget* parent = nullptr);

    /// What the form shows. Accelerations saved per joint stay as they were unless the field
    /// was edited (the form has one value for every joint).
    document::CellSimulationSettings settings() const;
    void setSettings(const document::CellSimulationSettings& settings);

private:
    void updateEnabled();

    QDoubleSpinBox* m_margin;
    QComboBox* m_floor;
    QDoubleSpinBox* m_floorZ;
    std::array<QDoubleSpinBox*, 3> m_cameraBox{};
    QComboBox* m_home;
    std::array<QDoubleSpinBox*, 6> m_homeJoints{};
    QDoubleSpinBox* m_speed;
    QDoubleSpinBox* m_accel;
    QDoubleSpinBox* m_trigger;
    QDoubleSpinBox* m_watch;
    QDoubleSpinBox* m_flipPenalty;
    QCheckBox* m_measureEvery;
    /// The saved per-joint accelerations and what the field showed for them.
    std::optional<std::array<double, 6>> m_savedAccel;
    double m_shownAccel = 0.0;
};

} // namespace geocover::gui
