#include "widgets/reach_text.h"

#include "robot/arm_configuration.h"

#include <QLocale>
#include <QStringList>

namespace geocover::gui {

QString ReachText::status(robot::ReachStatus status) {
    switch (status) {
    case robot::ReachStatus::Reachable:
        return tr("reachable");
    case robot::ReachStatus::Singular:
        return tr("singular");
    case robot::ReachStatus::JointLimits:
        return tr("joint limits");
    case robot::ReachStatus::OutOfReach:
        return tr("out of reach");
    }
    return {};
}

QString ReachText::reason(robot::ReachStatus status) {
    switch (status) {
    case robot::ReachStatus::Reachable:
        return tr("Reachable within the joint limits, away from singularities.");
    case robot::ReachStatus::Singular:
        return tr("Singular: every solution within the limits is too close to a singularity.");
    case robot::ReachStatus::JointLimits:
        return tr("Joint limits: the pose has solutions, none inside the limits and margin.");
    case robot::ReachStatus::OutOfReach:
        return tr("Out of reach: no joint solution reaches this pose.");
    }
    return {};
}

QString ReachText::toolTip(const robot::RobotModel& model, const robot::ViewpointReach& reach) {
    QString text = reason(reach.status);
    if (!reach.reachable())
        return text;
    const QLocale locale;
    QStringList joints;
    for (const double q : reach.joints)
        joints << locale.toString(q * 180.0 / M_PI, 'f', 1);
    const robot::ArmConfiguration c = robot::armConfiguration(model, reach.joints);
    QString config =
        tr("shoulder %1, elbow %2, wrist %3")
            .arg(c.shoulderBack ? tr("back") : tr("front"), c.elbowDown ? tr("down") : tr("up"),
                 c.wristFlipped ? tr("flipped") : tr("not flipped"));
    const std::string family = robot::controllerFamily(model);
    if (family == "kuka")
        config += tr(" (KUKA S %1, T %2)").arg(c.kukaStatus).arg(c.kukaTurn);
    else if (family == "abb")
        config += tr(" (ABB confdata %1, %2, %3, %4)")
                      .arg(c.abbConfdata[0])
                      .arg(c.abbConfdata[1])
                      .arg(c.abbConfdata[2])
                      .arg(c.abbConfdata[3]);
    text += QLatin1Char('\n') + tr("Joints (°): %1").arg(joints.join(QStringLiteral(", ")));
    text += QLatin1Char('\n') + tr("Configuration: %1").arg(config);
    text += QLatin1Char('\n') + tr("Camera roll: %1°").arg(locale.toString(reach.rollDeg, 'f', 0));
    text += QLatin1Char('\n') + tr("Score: %1 (limit margin %2°, wrist %3°, manipulability %4)")
                                    .arg(locale.toString(reach.quality.score, 'f', 2),
                                         locale.toString(reach.quality.limitMarginDeg, 'f', 1),
                                         locale.toString(reach.quality.wristDeg, 'f', 1),
                                         locale.toString(reach.quality.manipulability, 'f', 2));
    return text;
}

QColor ReachText::colour(robot::ReachStatus status) {
    // The viewport's dots (viewport::reachableColour), kept here so the widgets need no Qt 3D.
    return status == robot::ReachStatus::Reachable ? QColor(40, 200, 70) : QColor(225, 40, 40);
}

} // namespace geocover::gui
