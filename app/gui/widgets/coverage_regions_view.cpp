#include "widgets/coverage_regions_view.h"

#include <QHeaderView>
#include <QLocale>

namespace geocover::gui {
namespace {

constexpr int kCentroidRole = Qt::UserRole;
constexpr int kFaceRole = Qt::UserRole + 1;

} // namespace

CoverageRegionsView::CoverageRegionsView(QWidget* parent) : QTreeWidget(parent) {
    setObjectName(QStringLiteral("coverageRegions"));
    setHeaderLabels({tr("Region"), tr("Area (cm²)"), tr("Centroid X, Y, Z (mm)")});
    setRootIsDecorated(true);
    setUniformRowHeights(true);
    header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setToolTip(tr("Click a region to fly the view there"));
    const auto choose = [this](QTreeWidgetItem* item) {
        if (!item || !item->data(0, kCentroidRole).isValid())
            return;
        const QList<QVariant> c = item->data(0, kCentroidRole).toList();
        emit regionChosen(geometry::Vec3(c[0].toDouble(), c[1].toDouble(), c[2].toDouble()),
                          item->data(0, kFaceRole).toInt());
    };
    connect(this, &QTreeWidget::itemClicked, this, [choose](QTreeWidgetItem* item, int) {
        choose(item);
    });
    connect(this, &QTreeWidget::itemActivated, this, [choose](QTreeWidgetItem* item, int) {
        choose(item);
    });
}

void CoverageRegionsView::setCoverage(const planning::CoverageResult* coverage) {
    clear();
    if (!coverage)
        return;
    addGroup(tr("Uncovered (%n)", nullptr, static_cast<int>(coverage->uncovered.size())),
             coverage->uncovered);
    addGroup(tr("Uncoverable (%n)", nullptr, static_cast<int>(coverage->uncoverable.size())),
             coverage->uncoverable);
    expandAll();
}

void CoverageRegionsView::addGroup(const QString& title,
                                   const std::vector<planning::UncoveredRegion>& regions) {
    auto* group = new QTreeWidgetItem(this, {title});
    const QLocale locale;
    int n = 0;
    for (const planning::UncoveredRegion& r : regions) {
        auto* item = new QTreeWidgetItem(
            group, {QString::number(++n), locale.toString(r.areaMm2 / 100.0, 'f', 1),
                    QStringLiteral("%1, %2, %3")
                        .arg(locale.toString(r.centroid.x(), 'f', 1),
                             locale.toString(r.centroid.y(), 'f', 1),
                             locale.toString(r.centroid.z(), 'f', 1))});
        item->setData(0, kCentroidRole,
                      QList<QVariant>{r.centroid.x(), r.centroid.y(), r.centroid.z()});
        item->setData(0, kFaceRole, r.seedFace);
    }
}

int CoverageRegionsView::regionCount() const {
    int n = 0;
    for (int g = 0; g < topLevelItemCount(); ++g)
        n += topLevelItem(g)->childCount();
    return n;
}

} // namespace geocover::gui
