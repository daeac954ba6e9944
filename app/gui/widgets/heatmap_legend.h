#pragma once

#include "planning/coverage.h"

#include <QWidget>

class QLabel;

namespace geocover::gui {

/// The heat map's legend under the viewport: one colour chip per class (covered ×1, ×2, ×3+,
/// uncovered, uncoverable, outside the zone) and the two
/// coverage figures. Hidden while no heat map is shown.
class HeatmapLegend : public QWidget {
    Q_OBJECT
public:
    explicit HeatmapLegend(QWidget* parent = nullptr);

    /// Shows the legend for a coverage result, or hides it for nullptr.
    void showCoverage(const planning::CoverageResult* coverage);
    /// The text of the summary label (tests).
    QString summary() const;

private:
    QLabel* m_summary = nullptr;
    std::vector<QLabel*> m_entries; ///< in HeatClass order
};

} // namespace geocover::gui
