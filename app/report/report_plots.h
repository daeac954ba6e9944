#pragma once

#include <QColor>
#include <QImage>
#include <QStringList>
#include <vector>

namespace geocover::report {

/// A bar chart drawn with QPainter (no chart module needed): one bar a value, labelled under
/// the axis; values as shares of their sum (percent) on the vertical axis.
QImage barChart(const QString& title, const QStringList& labels, const std::vector<double>& values,
                const QColor& colour);

} // namespace geocover::report
