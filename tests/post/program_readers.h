#pragma once

// Small readers for the programs the post-processors write, written for the tests only and
// independent of the product code (own Euler, quaternion and machine kinematics): each parses
// the text back, refuses anything its controller would not accept in the subset GeoCover
// writes, and returns the program as steps with poses in the panel frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QByteArray>
#include <QMap>
#include <QString>
#include <QStringList>
#include <array>
#include <optional>
#include <stdexcept>
#include <vector>

namespace geocover::testing {

using Vec = Eigen::Vector3d;
using Rot = Eigen::Matrix3d;

/// A syntax or semantic error, "<file>:<line>: <reason>".
class ReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Step {
    enum class Kind { Move, TriggerOn, TriggerOff, Pulse, Wait, Call };
    Kind kind = Kind::Move;
    QString motion;                 ///< PTP / LIN / MoveJ / MoveL / MoveAbsJ / G0 / G1
    Vec position = Vec::Zero();     ///< camera position, panel frame (mm)
    Rot rotation = Rot::Identity(); ///< tool frame, panel frame (KRL, RAPID)
    Vec opticalAxis = Vec::UnitZ(); ///< panel frame; the only orientation G-code carries
    double speedMmS = 0.0;
    double seconds = 0.0;      ///< Wait, Pulse; a RAPID move's \T (0: none)
    int output = 0;            ///< trigger output number (KRL, G-code)
    QString target;            ///< Call: the called routine; RAPID trigger: the signal
    double rotary[2] = {0, 0}; ///< G-code: tilt and C as written
    /// A move to a joint target (KRL E6AXIS, RAPID MoveAbsJ): its axes in degrees; the step then
    /// has no pose of its own (position and rotation stay zero and identity).
    std::optional<std::array<double, 6>> jointsDeg;
    int line = 0;
};

struct Program {
    QString name;
    std::vector<Step> steps;
    QStringList comments;
    Rot baseRotation = Rot::Identity(); ///< KRL $BASE / RAPID uframe
    Vec baseOrigin = Vec::Zero();
    Rot toolRotation = Rot::Identity(); ///< KRL $TOOL / RAPID tframe
    Vec toolOrigin = Vec::Zero();
    int longestLine = 0;
    int longestName = 0;
    double ptpVelocityPercent = 0.0;     ///< KRL BAS #VEL_PTP (0: not set)
    double ptpAccelerationPercent = 0.0; ///< KRL BAS #ACC_PTP (0: not set)
};

/// Rz(a)·Ry(b)·Rx(c) in degrees, written out.
Rot zyxRotation(double a, double b, double c);
/// The tool frame of docs/design.md from a pose's axes: X = right, Z = axis, Y = Z × X.
Rot expectedToolFrame(const Vec& axis, const Vec& right);
/// Degrees between two rotations.
double angleBetween(const Rot& a, const Rot& b);

/// NAME.src with NAME.dat; file names only name the errors.
Program readKrl(const QByteArray& src, const QByteArray& dat, const QString& srcName,
                const QString& datName);
/// One RAPID module.
Program readRapid(const QByteArray& mod, const QString& name);

/// What the G-code reader must know to turn machine coordinates back into panel poses.
struct Machine {
    QString layout = QStringLiteral("ac-head"); ///< ac-head, bc-head, ac-table, bc-table
    double pivotMm = 0.0;
    Rot wobjRotation = Rot::Identity();
    Vec wobjOrigin = Vec::Zero();
};
Program readGcode(const QByteArray& text, const QString& name, const Machine& machine);

} // namespace geocover::testing
