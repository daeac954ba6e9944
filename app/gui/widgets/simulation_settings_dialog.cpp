#include "widgets/simulation_settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

namespace geocover::gui {

namespace {

enum FloorChoice { FloorAtBase, FloorAtHeight, NoFloor };
enum HomeChoice { FamilyHome, OwnHome };

QDoubleSpinBox* spin(QWidget* parent, const QString& name, double lo, double hi, int decimals,
                     const QString& suffix) {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setAccelerated(true);
    return box;
}

QHBoxLayout* row(std::initializer_list<QWidget*> widgets) {
    auto* out = new QHBoxLayout;
    out->setContentsMargins(0, 0, 0, 0);
    for (QWidget* w : widgets)
        out->addWidget(w);
    return out;
}

} // namespace

SimulationSettingsDialog::SimulationSettingsDialog(const document::CellSimulationSettings& settings,
                                                   QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Simulation Settings"));
    setObjectName(QStringLiteral("simulationSettingsDialog"));
    const double far = document::kMaxSimulationLengthMm;
    const QString mm = tr(" mm");
    m_margin = spin(this, QStringLiteral("simMargin"), 0.0, far, 1, mm);
    m_margin->setToolTip(tr("Clearance every robot link and the camera keep from the panel and "
                            "the floor; nearer is a collision"));
    m_floor = new QComboBox(this);
    m_floor->setObjectName(QStringLiteral("simFloor"));
    m_floor->addItems({tr("At the base's height"), tr("At a height of"), tr("No floor")});
    m_floorZ = spin(this, QStringLiteral("simFloorZ"), -far, far, 1, mm);
    for (std::size_t k = 0; k < m_cameraBox.size(); ++k) {
        m_cameraBox[k] = spin(this, QStringLiteral("simCameraBox%1").arg(k), 1.0, far, 1, mm);
        m_cameraBox[k]->setToolTip(tr("The camera body's edge along its X, Y and Z (the optical "
                                      "axis), behind the lens"));
    }
    m_home = new QComboBox(this);
    m_home->setObjectName(QStringLiteral("simHome"));
    m_home->addItems({tr("The robot family's home"), tr("These joint angles")});
    m_home->setToolTip(tr("Where the program starts and ends (KUKA 0, −90, 90, 0, 45, 0°; "
                          "ABB 0, 0, 0, 0, 30, 0°)"));
    for (std::size_t k = 0; k < m_homeJoints.size(); ++k)
        m_homeJoints[k] =
            spin(this, QStringLiteral("simHomeJ%1").arg(k + 1), -360.0, 360.0, 1, tr("°"));
    m_speed = spin(this, QStringLiteral("simSpeed"), 1.0, 100.0, 0, tr(" %"));
    m_speed->setToolTip(tr("Share of the joints' speed limits the PTP moves use"));
    m_accel = spin(this, QStringLiteral("simAccel"), 0.0, 1e5, 0, tr(" °/s²"));
    m_accel->setSpecialValueText(tr("Full speed in 0.5 s"));
    m_accel->setToolTip(tr("Every joint's acceleration; the lowest value: each joint reaches its "
                           "full speed in 0.5 s"));
    m_trigger = spin(this, QStringLiteral("simTrigger"), 0.0, 3600.0, 2, tr(" s"));
    m_trigger->setToolTip(tr("Camera trigger at each viewpoint, added to the dwell"));
    m_watch = spin(this, QStringLiteral("simWatch"), 0.0, far, 0, mm);
    m_watch->setToolTip(tr("Clearances below this distance are measured exactly"));
    m_flipPenalty = spin(this, QStringLiteral("simFlipPenalty"), 0.0, 1e9, 0, tr(" s"));
    m_flipPenalty->setToolTip(tr("What a configuration change costs when the joint solutions "
                                 "are chosen: high values avoid flips at almost any price"));
    m_measureEvery = new QCheckBox(tr("Measure the clearance at every viewpoint"), this);
    m_measureEvery->setObjectName(QStringLiteral("simMeasureEvery"));
    m_measureEvery->setToolTip(tr("Off: only where a shape comes within the watch distance "
                                  "(faster on big panels)"));

    auto* form = new QFormLayout;
    form->addRow(tr("Collision margin:"), m_margin);
    form->addRow(tr("Floor:"), row({m_floor, m_floorZ}));
    form->addRow(tr("Camera body X, Y, Z:"), row({m_cameraBox[0], m_cameraBox[1], m_cameraBox[2]}));
    form->addRow(tr("Home pose:"), m_home);
    form->addRow(tr("A1–A3:"), row({m_homeJoints[0], m_homeJoints[1], m_homeJoints[2]}));
    form->addRow(tr("A4–A6:"), row({m_homeJoints[3], m_homeJoints[4], m_homeJoints[5]}));
    form->addRow(tr("Joint speed:"), m_speed);
    form->addRow(tr("Joint acceleration:"), m_accel);
    form->addRow(tr("Camera trigger:"), m_trigger);
    form->addRow(tr("Watch distance:"), m_watch);
    form->addRow(tr("Flip penalty:"), m_flipPenalty);
    form->addRow(m_measureEvery);

    auto* buttons = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            [this] { setSettings({}); });
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);

    connect(m_floor, &QComboBox::currentIndexChanged, this, [this] { updateEnabled(); });
    connect(m_home, &QComboBox::currentIndexChanged, this, [this] { updateEnabled(); });
    setSettings(settings);
}

void SimulationSettingsDialog::setSettings(const document::CellSimulationSettings& s) {
    m_margin->setValue(s.marginMm);
    m_floor->setCurrentIndex(!s.withFloor ? NoFloor : s.floorZMm ? FloorAtHeight : FloorAtBase);
    m_floorZ->setValue(s.floorZMm.value_or(0.0));
    for (std::size_t k = 0; k < m_cameraBox.size(); ++k)
        m_cameraBox[k]->setValue(s.cameraBoxMm[k]);
    m_home->setCurrentIndex(s.homeDeg ? OwnHome : FamilyHome);
    for (std::size_t k = 0; k < m_homeJoints.size(); ++k)
        m_homeJoints[k]->setValue(s.homeDeg ? (*s.homeDeg)[k] : 0.0);
    m_speed->setValue(100.0 * s.speedFactor);
    m_savedAccel = s.accelDegS2;
    m_accel->setValue(s.accelDegS2 ? *std::min_element(s.accelDegS2->begin(), s.accelDegS2->end())
                                   : 0.0);
    m_shownAccel = m_accel->value();
    m_trigger->setValue(s.triggerS);
    m_watch->setValue(s.watchMm);
    m_flipPenalty->setValue(s.flipPenaltyS);
    m_measureEvery->setChecked(s.measureEveryViewpoint);
    updateEnabled();
}

document::CellSimulationSettings SimulationSettingsDialog::settings() const {
    document::CellSimulationSettings s;
    s.marginMm = m_margin->value();
    s.withFloor = m_floor->currentIndex() != NoFloor;
    if (m_floor->currentIndex() == FloorAtHeight)
        s.floorZMm = m_floorZ->value();
    for (std::size_t k = 0; k < m_cameraBox.size(); ++k)
        s.cameraBoxMm[k] = m_cameraBox[k]->value();
    if (m_home->currentIndex() == OwnHome) {
        s.homeDeg.emplace();
        for (std::size_t k = 0; k < m_homeJoints.size(); ++k)
            (*s.homeDeg)[k] = m_homeJoints[k]->value();
    }
    s.speedFactor = m_speed->value() / 100.0;
    if (m_savedAccel && m_accel->value() == m_shownAccel)
        s.accelDegS2 = m_savedAccel; // untouched: the saved per-joint values
    else if (m_accel->value() > m_accel->minimum()) {
        std::array<double, 6> every{};
        every.fill(m_accel->value());
        s.accelDegS2 = every;
    }
    s.triggerS = m_trigger->value();
    s.watchMm = m_watch->value();
    s.flipPenaltyS = m_flipPenalty->value();
    s.measureEveryViewpoint = m_measureEvery->isChecked();
    return s;
}

void SimulationSettingsDialog::updateEnabled() {
    m_floorZ->setEnabled(m_floor->currentIndex() == FloorAtHeight);
    for (QDoubleSpinBox* box : m_homeJoints)
        box->setEnabled(m_home->currentIndex() == OwnHome);
}

} // namespace geocover::gui
