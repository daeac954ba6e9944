#pragma once

#include "robot/reachability.h"

#include <QColor>
#include <QCoreApplication>
#include <QString>

namespace geocover::gui {

/// How the workstation words a viewpoint's reachability (the table's Reach column, its tooltip
/// and the Robot dock's summary).
class ReachText {
    Q_DECLARE_TR_FUNCTIONS(geocover::gui::ReachText)

public:
    /// "reachable", "singular", "joint limits", "out of reach" (translated).
    static QString status(robot::ReachStatus status);
    /// Why in a sentence, for the tooltip.
    static QString reason(robot::ReachStatus status);
    /// The tooltip: the reason, then for a reachable viewpoint the joints (degrees), the
    /// configuration (shoulder, elbow, wrist and KUKA S/T or ABB confdata), the roll used, the
    /// score and its margins.
    static QString toolTip(const robot::RobotModel& model, const robot::ViewpointReach& reach);
    /// Green for reachable, red otherwise (the viewport's dots are the same colours).
    static QColor colour(robot::ReachStatus status);
};

} // namespace geocover::gui
