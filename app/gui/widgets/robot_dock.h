#pragma once

#include "document/robot_cell.h"

#include <QPointer>
#include <QStringList>
#include <QWidget>
#include <array>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace geocover::document {
class Document;
}

namespace geocover::gui {

/// The Robot dock (docs/design.md, "The robot cell"): the cell's robot (the robot library, or a
/// URDF file), solver, base pose and camera mount (x, y, z mm, A, B, C degrees), the viewpoint's
/// freedom (180° roll; roll, tilt and stand-off tolerances) and the thresholds of "reachable",
/// the placement search's step and yaws; Check Reachability and Place Robot Automatically with
/// progress and Cancel; a summary line. Every edit is one Document::setCell (one undo step: the
/// changes of one spin box until its editing finishes merge, so typing "1234" or holding an
/// arrow is one step); the form follows the document (undo, load).
class RobotDock : public QWidget {
    Q_OBJECT

public:
    /// The document must outlive the dock. `solvers`: the kinematics plugin ids.
    RobotDock(document::Document* document, QStringList solvers, QWidget* parent = nullptr);

    /// The library's robots (from the document's RobotProvider) again, e.g. after the robots
    /// folder in Preferences changed.
    void refreshRobots();
    /// The cell the form shows; nullopt when "No robot" is chosen.
    std::optional<document::RobotCell> formCell() const;
    QString summary() const;

signals:
    /// A user action failed (one line, for the message log).
    void problem(const QString& message);

private:
    void buildForm();
    void showCell(); ///< document → form
    /// form → document (one undo step when it differs); `field` ≥ 0: a spin box's edit, merged
    /// with that box's previous one until its editing finishes
    void commit(int field = -1);
    void connectField(QDoubleSpinBox* box);
    void chooseFile(); ///< a user URDF through a file dialog
    void checkReachability();
    void placeRobot();
    void jobProgress(int done, int total);
    void jobFinished(bool finished, const QString& message);
    void updateSummary();
    void updateEnabled();

    QPointer<document::Document> m_document;
    QStringList m_solvers;
    QComboBox* m_robot;
    QComboBox* m_solver;
    std::array<QDoubleSpinBox*, 6> m_base{};
    std::array<QDoubleSpinBox*, 6> m_mount{};
    QCheckBox* m_roll;
    QDoubleSpinBox* m_limitMargin;
    QDoubleSpinBox* m_wristSingular;
    QDoubleSpinBox* m_minManipulability;
    QDoubleSpinBox* m_rollTolerance;
    QDoubleSpinBox* m_tiltTolerance;
    QDoubleSpinBox* m_standoffTolerance;
    QDoubleSpinBox* m_placeStep;
    QDoubleSpinBox* m_placeYawMin;
    QDoubleSpinBox* m_placeYawMax;
    QDoubleSpinBox* m_placeYawStep;
    QDoubleSpinBox* m_placeZMin;
    QDoubleSpinBox* m_placeZMax;
    QDoubleSpinBox* m_placeZStep;
    int m_fields = 0;  ///< spin boxes connected so far (each its merge key)
    int m_editRun = 0; ///< bumped when a box's editing finishes: the next edit is a new step
    QPushButton* m_check;
    QPushButton* m_place;
    QPushButton* m_cancel;
    QProgressBar* m_progress;
    QLabel* m_summary;
    QString m_jobMessage;   ///< the last job's outcome when it did not finish
    bool m_showing = false; ///< the form is being filled from the document
};

} // namespace geocover::gui
