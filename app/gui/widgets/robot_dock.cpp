#include "widgets/robot_dock.h"

#include "document/cell_reachability.h"
#include "document/document.h"
#include "document/robot_provider.h"
#include "geometry/error.h"
#include "robot/reachability.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace geocover::gui {

namespace {

constexpr double kMaxMm = 100000.0;
const char* const kAxes[6] = {"X", "Y", "Z", "A", "B", "C"};

QDoubleSpinBox* poseBox(QWidget* parent, const QString& name, int axis) {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name + QLatin1String(kAxes[axis]));
    const bool angle = axis >= 3;
    box->setRange(angle ? -180.0 : -kMaxMm, angle ? 180.0 : kMaxMm);
    box->setDecimals(angle ? 2 : 1);
    box->setSingleStep(angle ? 5.0 : 10.0);
    box->setSuffix(angle ? QStringLiteral(" °") : QStringLiteral(" mm"));
    box->setKeyboardTracking(false);
    return box;
}

/// Item data of the robot combo: "id:<id>", "file:<path>", or empty for no robot.
QString robotKey(const document::RobotCell& cell) {
    return cell.robotFile.isEmpty() ? QStringLiteral("id:") + cell.robotId
                                    : QStringLiteral("file:") + cell.robotFile;
}

} // namespace

RobotDock::RobotDock(document::Document* document, QStringList solvers, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
    , m_solvers(std::move(solvers))
    , m_robot(new QComboBox(this))
    , m_solver(new QComboBox(this))
    , m_roll(new QCheckBox(tr("Also turned 180° about the optical axis"), this))
    , m_limitMargin(new QDoubleSpinBox(this))
    , m_wristSingular(new QDoubleSpinBox(this))
    , m_minManipulability(new QDoubleSpinBox(this))
    , m_rollTolerance(new QDoubleSpinBox(this))
    , m_tiltTolerance(new QDoubleSpinBox(this))
    , m_standoffTolerance(new QDoubleSpinBox(this))
    , m_placeStep(new QDoubleSpinBox(this))
    , m_placeYawMin(new QDoubleSpinBox(this))
    , m_placeYawMax(new QDoubleSpinBox(this))
    , m_placeYawStep(new QDoubleSpinBox(this))
    , m_placeZMin(new QDoubleSpinBox(this))
    , m_placeZMax(new QDoubleSpinBox(this))
    , m_placeZStep(new QDoubleSpinBox(this))
    , m_check(new QPushButton(tr("Check Reachability"), this))
    , m_place(new QPushButton(tr("Place Robot Automatically"), this))
    , m_cancel(new QPushButton(tr("Cancel"), this))
    , m_progress(new QProgressBar(this))
    , m_summary(new QLabel(this)) {
    buildForm();
    refreshRobots();
    showCell();
    if (!document)
        return;
    using document::Document;
    connect(document, &Document::cellChanged, this, &RobotDock::showCell);
    connect(document, &Document::documentReset, this, &RobotDock::showCell);
    connect(document, &Document::reachabilityChanged, this, &RobotDock::updateSummary);
    connect(document, &Document::robotJobProgress, this, &RobotDock::jobProgress);
    connect(document, &Document::robotJobFinished, this, &RobotDock::jobFinished);
    for (const auto signal : {&Document::setAdded, &Document::setRemoved})
        connect(document, signal, this, &RobotDock::updateEnabled);
}

void RobotDock::buildForm() {
    m_robot->setObjectName(QStringLiteral("robotModel"));
    m_robot->setToolTip(tr("The robot of the cell: the robot library (and the robots folder of "
                           "Preferences), or a URDF file"));
    auto* file = new QPushButton(tr("URDF…"), this);
    file->setObjectName(QStringLiteral("robotFileButton"));
    file->setToolTip(tr("Use a robot from a URDF file"));
    m_solver->setObjectName(QStringLiteral("robotSolver"));
    m_solver->addItem(tr("Automatic"), QString());
    for (const QString& id : m_solvers)
        m_solver->addItem(id, id);
    m_solver->setToolTip(tr("Inverse kinematics: automatic takes opw (closed form) where it "
                            "applies, else kdl (numeric)"));

    auto* robotRow = new QHBoxLayout;
    robotRow->addWidget(m_robot, 1);
    robotRow->addWidget(file);
    auto* form = new QFormLayout;
    form->addRow(tr("Robot:"), robotRow);
    form->addRow(tr("Solver:"), m_solver);

    auto* poses = new QGroupBox(tr("Base in the world, camera on the flange"), this);
    auto* grid = new QGridLayout(poses);
    grid->addWidget(new QLabel(tr("Base"), poses), 0, 1);
    grid->addWidget(new QLabel(tr("Camera mount"), poses), 0, 2);
    for (int k = 0; k < 6; ++k) {
        grid->addWidget(new QLabel(QLatin1String(kAxes[k]), poses), k + 1, 0);
        m_base[std::size_t(k)] = poseBox(poses, QStringLiteral("base"), k);
        m_mount[std::size_t(k)] = poseBox(poses, QStringLiteral("mount"), k);
        grid->addWidget(m_base[std::size_t(k)], k + 1, 1);
        grid->addWidget(m_mount[std::size_t(k)], k + 1, 2);
    }
    poses->setToolTip(tr("x, y, z (mm) and A, B, C (degrees) with R = Rz(A)·Ry(B)·Rx(C); the "
                         "mount is the camera frame in tool0"));

    m_roll->setObjectName(QStringLiteral("allowRoll180"));
    m_roll->setToolTip(tr("The footprint is symmetric: the robot may hold the camera either way"));
    m_limitMargin->setObjectName(QStringLiteral("limitMargin"));
    m_limitMargin->setRange(0.0, 90.0);
    m_limitMargin->setSuffix(QStringLiteral(" °"));
    m_limitMargin->setToolTip(tr("Every joint stays this far inside its limits"));
    m_wristSingular->setObjectName(QStringLiteral("wristSingular"));
    m_wristSingular->setRange(0.0, 90.0);
    m_wristSingular->setSuffix(QStringLiteral(" °"));
    m_wristSingular->setToolTip(tr("Joints 4 and 6 closer to parallel than this are singular"));
    m_minManipulability->setObjectName(QStringLiteral("minManipulability"));
    m_minManipulability->setRange(0.0, 1.0);
    m_minManipulability->setDecimals(3);
    m_minManipulability->setSingleStep(0.01);
    m_minManipulability->setToolTip(tr("Normalised manipulability below this is singular"));
    const auto setUp = [](QDoubleSpinBox* box, const char* name, double lo, double hi,
                          const QString& suffix, const QString& tip) {
        box->setObjectName(QLatin1String(name));
        box->setRange(lo, hi);
        box->setSuffix(suffix);
        box->setToolTip(tip);
    };
    const QString deg = QStringLiteral(" °"), mm = QStringLiteral(" mm");
    setUp(m_rollTolerance, "rollTolerance", 0.0, robot::kMaxRollToleranceDeg, deg,
          tr("When a viewpoint is not reachable as planned: also try it turned up to this much "
             "about the optical axis (0: off)"));
    setUp(m_tiltTolerance, "tiltTolerance", 0.0, robot::kMaxTiltToleranceDeg, deg,
          tr("When a viewpoint is not reachable as planned: also try the optical axis tilted up "
             "to this much, still looking at the same surface point (0: off)"));
    setUp(m_standoffTolerance, "standoffTolerance", 0.0, robot::kMaxStandoffToleranceMm, mm,
          tr("When a viewpoint is not reachable as planned: also try the camera this much "
             "nearer or farther, within the camera's depth band (0: off)"));
    setUp(m_placeStep, "placementStep", document::kMinPlacementStepMm,
          document::kMaxPlacementStepMm, mm,
          tr("Grid spacing of Place Robot Automatically on the floor"));
    setUp(m_placeYawMin, "placementYawMin", -360.0, 360.0, deg,
          tr("Place Robot Automatically turns the base from this yaw ..."));
    setUp(m_placeYawMax, "placementYawMax", -360.0, 720.0, deg,
          tr("... to this yaw (a full turn: every direction)"));
    setUp(m_placeYawStep, "placementYawStep", 1.0, 360.0, deg,
          tr("Yaw step of Place Robot Automatically"));
    setUp(m_placeZMin, "placementZMin", -document::kMaxPlacementHeightMm,
          document::kMaxPlacementHeightMm, mm,
          tr("With a height step: Place Robot Automatically tries base heights (pedestals) from "
             "this ..."));
    setUp(m_placeZMax, "placementZMax", -document::kMaxPlacementHeightMm,
          document::kMaxPlacementHeightMm, mm, tr("... to this height"));
    setUp(m_placeZStep, "placementZStep", 0.0, document::kMaxPlacementHeightMm, mm,
          tr("Height step of Place Robot Automatically (off: the base keeps its z)"));
    m_placeZStep->setSpecialValueText(tr("off"));
    for (QDoubleSpinBox* box : {m_placeZMin, m_placeZMax, m_placeZStep})
        box->setSingleStep(100.0);
    m_placeStep->setSingleStep(50.0);
    m_placeYawMin->setSingleStep(15.0);
    m_placeYawMax->setSingleStep(15.0);
    m_placeYawStep->setSingleStep(5.0);
    for (QDoubleSpinBox* box :
         {m_limitMargin, m_wristSingular, m_minManipulability, m_rollTolerance, m_tiltTolerance,
          m_standoffTolerance, m_placeStep, m_placeYawMin, m_placeYawMax, m_placeYawStep,
          m_placeZMin, m_placeZMax, m_placeZStep})
        box->setKeyboardTracking(false);
    auto* yaws = new QHBoxLayout;
    yaws->addWidget(m_placeYawMin);
    yaws->addWidget(new QLabel(tr("to"), this));
    yaws->addWidget(m_placeYawMax);
    yaws->addWidget(new QLabel(tr("step"), this));
    yaws->addWidget(m_placeYawStep);
    auto* heights = new QHBoxLayout;
    heights->addWidget(m_placeZMin);
    heights->addWidget(new QLabel(tr("to"), this));
    heights->addWidget(m_placeZMax);
    heights->addWidget(new QLabel(tr("step"), this));
    heights->addWidget(m_placeZStep);
    auto* freedom = new QFormLayout;
    freedom->addRow(tr("Viewpoint:"), m_roll);
    freedom->addRow(tr("Roll tolerance ±:"), m_rollTolerance);
    freedom->addRow(tr("Tilt tolerance ±:"), m_tiltTolerance);
    freedom->addRow(tr("Stand-off tolerance ±:"), m_standoffTolerance);
    freedom->addRow(tr("Limit margin:"), m_limitMargin);
    freedom->addRow(tr("Wrist singularity:"), m_wristSingular);
    freedom->addRow(tr("Min. manipulability:"), m_minManipulability);
    freedom->addRow(tr("Placement step:"), m_placeStep);
    freedom->addRow(tr("Placement yaw:"), yaws);
    freedom->addRow(tr("Placement height:"), heights);

    m_check->setObjectName(QStringLiteral("checkReachability"));
    m_place->setObjectName(QStringLiteral("placeRobot"));
    m_place->setToolTip(tr("Search the base position on the floor (x, y and yaw, and the height "
                           "with a height step) where the most viewpoints are reachable; one "
                           "undo step"));
    m_cancel->setObjectName(QStringLiteral("cancelRobotJob"));
    m_progress->setObjectName(QStringLiteral("robotProgress"));
    m_progress->setVisible(false);
    m_summary->setObjectName(QStringLiteral("robotSummary"));
    m_summary->setWordWrap(true);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_check);
    buttons->addWidget(m_place);
    auto* progressRow = new QHBoxLayout;
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_cancel);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(poses);
    layout->addLayout(freedom);
    layout->addLayout(buttons);
    layout->addLayout(progressRow);
    layout->addWidget(m_summary);
    layout->addStretch();

    connect(m_robot, &QComboBox::activated, this, [this] { commit(); });
    connect(m_solver, &QComboBox::activated, this, [this] { commit(); });
    connect(file, &QPushButton::clicked, this, &RobotDock::chooseFile);
    for (QDoubleSpinBox* box : m_base)
        connectField(box);
    for (QDoubleSpinBox* box : m_mount)
        connectField(box);
    for (QDoubleSpinBox* box :
         {m_limitMargin, m_wristSingular, m_minManipulability, m_rollTolerance, m_tiltTolerance,
          m_standoffTolerance, m_placeStep, m_placeYawMin, m_placeYawMax, m_placeYawStep,
          m_placeZMin, m_placeZMax, m_placeZStep})
        connectField(box);
    connect(m_roll, &QCheckBox::toggled, this, [this] { commit(); });
    connect(m_check, &QPushButton::clicked, this, &RobotDock::checkReachability);
    connect(m_place, &QPushButton::clicked, this, &RobotDock::placeRobot);
    connect(m_cancel, &QPushButton::clicked, this, [this] {
        if (m_document)
            m_document->cancelRobotJob();
    });
}

void RobotDock::connectField(QDoubleSpinBox* box) {
    const int field = m_fields++;
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, field] { commit(field); });
    // The next change of this box (or any other) is an undo step of its own.
    connect(box, &QDoubleSpinBox::editingFinished, this, [this] { ++m_editRun; });
}

void RobotDock::refreshRobots() {
    m_showing = true;
    m_robot->clear();
    m_robot->addItem(tr("No robot"), QString());
    const document::RobotProvider* provider = m_document ? m_document->robotProvider() : nullptr;
    if (provider) {
        try {
            for (const QString& id : provider->robotIds())
                m_robot->addItem(id, QStringLiteral("id:") + id);
        } catch (const std::exception& e) {
            emit problem(QString::fromStdString(e.what()));
        }
    }
    m_showing = false;
    showCell();
}

void RobotDock::showCell() {
    m_showing = true;
    const std::optional<document::RobotCell> cell =
        m_document ? m_document->cell() : std::optional<document::RobotCell>{};
    const document::RobotCell shown = cell.value_or(document::RobotCell{});
    int robot = 0;
    if (cell) {
        const QString key = robotKey(*cell);
        robot = m_robot->findData(key);
        if (robot < 0) { // a file, or a robot the folders no longer hold: still the cell's
            m_robot->addItem(cell->robotName(), key);
            robot = m_robot->count() - 1;
        }
    }
    m_robot->setCurrentIndex(robot);
    const int solver = m_solver->findData(shown.solverId);
    if (solver < 0)
        m_solver->addItem(shown.solverId, shown.solverId);
    m_solver->setCurrentIndex(m_solver->findData(shown.solverId));
    for (std::size_t k = 0; k < 6; ++k) {
        m_base[k]->setValue(shown.base[k]);
        m_mount[k]->setValue(shown.mount[k]);
    }
    m_roll->setChecked(shown.allowRoll180);
    m_limitMargin->setValue(shown.limitMarginDeg);
    m_wristSingular->setValue(shown.wristSingularDeg);
    m_minManipulability->setValue(shown.minManipulability);
    m_rollTolerance->setValue(shown.rollToleranceDeg);
    m_tiltTolerance->setValue(shown.tiltToleranceDeg);
    m_standoffTolerance->setValue(shown.standoffToleranceMm);
    m_placeStep->setValue(shown.placementStepMm);
    m_placeYawMin->setValue(shown.placementYawMinDeg);
    m_placeYawMax->setValue(shown.placementYawMaxDeg);
    m_placeYawStep->setValue(shown.placementYawStepDeg);
    m_placeZMin->setValue(shown.placementZMinMm);
    m_placeZMax->setValue(shown.placementZMaxMm);
    m_placeZStep->setValue(shown.placementZStepMm);
    m_showing = false;
    updateSummary();
}

std::optional<document::RobotCell> RobotDock::formCell() const {
    const QString key = m_robot->currentData().toString();
    if (key.isEmpty())
        return std::nullopt;
    // Fields the form does not show (a newer file's extras) stay as the document has them.
    document::RobotCell cell =
        m_document && m_document->cell() ? *m_document->cell() : document::RobotCell{};
    cell.robotId.clear();
    cell.robotFile.clear();
    if (key.startsWith(QLatin1String("id:")))
        cell.robotId = key.mid(3);
    else
        cell.robotFile = key.mid(5);
    cell.solverId = m_solver->currentData().toString();
    for (std::size_t k = 0; k < 6; ++k) {
        cell.base[k] = m_base[k]->value();
        cell.mount[k] = m_mount[k]->value();
    }
    cell.allowRoll180 = m_roll->isChecked();
    cell.limitMarginDeg = m_limitMargin->value();
    cell.wristSingularDeg = m_wristSingular->value();
    cell.minManipulability = m_minManipulability->value();
    cell.rollToleranceDeg = m_rollTolerance->value();
    cell.tiltToleranceDeg = m_tiltTolerance->value();
    cell.standoffToleranceMm = m_standoffTolerance->value();
    cell.placementStepMm = m_placeStep->value();
    cell.placementYawMinDeg = m_placeYawMin->value();
    cell.placementYawMaxDeg = m_placeYawMax->value();
    cell.placementYawStepDeg = m_placeYawStep->value();
    cell.placementZMinMm = m_placeZMin->value();
    cell.placementZMaxMm = m_placeZMax->value();
    cell.placementZStepMm = m_placeZStep->value();
    return cell;
}

void RobotDock::commit(int field) {
    if (m_showing || !m_document)
        return;
    // One merge key per field and editing run: a box's changes merge until it finishes.
    constexpr int kRuns = 1 << 16;
    const int mergeKey = field < 0 ? -1 : (m_editRun % kRuns) * 64 + field;
    try {
        m_document->setCell(formCell(), {}, mergeKey);
    } catch (const InputError& e) {
        emit problem(QString::fromStdString(e.what()));
        showCell();
    }
}

void RobotDock::chooseFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Robot URDF File"), QString(),
                                                      tr("URDF files (*.urdf);;All files (*)"));
    if (path.isEmpty())
        return;
    const QString key = QStringLiteral("file:") + path;
    if (m_robot->findData(key) < 0)
        m_robot->addItem(QFileInfo(path).fileName(), key);
    m_robot->setCurrentIndex(m_robot->findData(key));
    commit();
}

void RobotDock::checkReachability() {
    if (!m_document)
        return;
    try {
        m_jobMessage.clear();
        m_progress->setRange(0, 0); // busy until the first progress report
        m_document->requestReachability();
    } catch (const InputError& e) {
        emit problem(QString::fromStdString(e.what()));
    }
    updateSummary();
}

void RobotDock::placeRobot() {
    if (!m_document)
        return;
    try {
        m_jobMessage.clear();
        m_progress->setRange(0, 0); // busy until the first progress report
        m_document->requestRobotPlacement();
    } catch (const InputError& e) {
        emit problem(QString::fromStdString(e.what()));
    }
    updateSummary();
}

void RobotDock::jobProgress(int done, int total) {
    m_progress->setRange(0, std::max(1, total));
    m_progress->setValue(done);
}

void RobotDock::jobFinished(bool finished, const QString& message) {
    m_jobMessage = finished ? QString() : message;
    if (!finished && message != document::Document::tr("cancelled"))
        emit problem(tr("Robot: %1").arg(message));
    updateSummary();
}

QString RobotDock::summary() const {
    return m_summary->text();
}

void RobotDock::updateSummary() {
    const auto reach = m_document ? m_document->reachability() : nullptr;
    QString text;
    if (!m_document || !m_document->cell())
        text = tr("Choose a robot to check which viewpoints it reaches.");
    else if (m_document->isRobotJobRunning())
        text = tr("Working…");
    else if (reach)
        text = tr("%1 of %2 viewpoints reachable (singular %3, joint limits %4, out of reach "
                  "%5); solver %6")
                   .arg(reach->reachable())
                   .arg(reach->total())
                   .arg(reach->counts[1])
                   .arg(reach->counts[2])
                   .arg(reach->counts[3])
                   .arg(reach->robot.solverId);
    else
        text = tr("Not checked yet.");
    if (!m_jobMessage.isEmpty())
        text += QLatin1Char(' ') + tr("Last run: %1.").arg(m_jobMessage);
    if (const auto map = m_document ? m_document->baseMap() : nullptr)
        text += QLatin1Char(' ') + tr("Base map: %1 floor cells, best %2 of %3 reachable.")
                                       .arg(map->cells.size())
                                       .arg(map->best.reachable)
                                       .arg(map->viewpoints);
    m_summary->setText(text);
    updateEnabled();
}

void RobotDock::updateEnabled() {
    const bool running = m_document && m_document->isRobotJobRunning();
    const bool ready = m_document && m_document->cell() && !m_document->sets().empty();
    m_check->setEnabled(ready && !running);
    m_place->setEnabled(ready && !running);
    m_cancel->setEnabled(running);
    m_progress->setVisible(running);
}

} // namespace geocover::gui
