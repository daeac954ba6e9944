#pragma once

#include "geometry/mesh.h"
#include "planning/coverage.h"

#include <QTreeWidget>

namespace geocover::gui {

/// The Coverage Regions dock: the uncovered (coverable but unseen) and the uncoverable regions
/// of the last coverage evaluation, each with its area and centroid (panel frame), largest
/// first; choosing one asks the window to fly the view there.
class CoverageRegionsView : public QTreeWidget {
    Q_OBJECT
public:
    explicit CoverageRegionsView(QWidget* parent = nullptr);

    /// Lists the regions of a result, or nothing for nullptr.
    void setCoverage(const planning::CoverageResult* coverage);
    /// Rows listed (both groups).
    int regionCount() const;

signals:
    /// A region was chosen (clicked or activated): its centroid and the face nearest to it.
    void regionChosen(geocover::geometry::Vec3 centroid, int seedFace);

private:
    void addGroup(const QString& title, const std::vector<planning::UncoveredRegion>& regions);
};

} // namespace geocover::gui
