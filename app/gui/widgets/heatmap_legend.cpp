#include "widgets/heatmap_legend.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>

namespace geocover::gui {
namespace {

using planning::HeatClass;

constexpr HeatClass kClasses[] = {HeatClass::Once,        HeatClass::Twice,
                                  HeatClass::ThreeOrMore, HeatClass::Uncovered,
                                  HeatClass::Uncoverable, HeatClass::OutsideZone};

QString className(HeatClass c) {
    switch (c) {
    case HeatClass::Once:
        return HeatmapLegend::tr("covered ×1");
    case HeatClass::Twice:
        return HeatmapLegend::tr("×2");
    case HeatClass::ThreeOrMore:
        return HeatmapLegend::tr("×3+");
    case HeatClass::Uncovered:
        return HeatmapLegend::tr("uncovered");
    case HeatClass::Uncoverable:
        return HeatmapLegend::tr("uncoverable");
    case HeatClass::OutsideZone:
        break;
    }
    return HeatmapLegend::tr("outside the zone");
}

QLabel* chip(HeatClass c, QWidget* parent) {
    auto* label = new QLabel(parent);
    const auto rgb = planning::heatmapColour(c);
    label->setFixedSize(14, 14);
    label->setStyleSheet(QStringLiteral("background: rgb(%1, %2, %3); border: 1px solid #333;")
                             .arg(rgb[0])
                             .arg(rgb[1])
                             .arg(rgb[2]));
    return label;
}

} // namespace

HeatmapLegend::HeatmapLegend(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("heatmapLegend"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    for (const HeatClass c : kClasses) {
        layout->addWidget(chip(c, this));
        auto* text = new QLabel(className(c), this);
        layout->addWidget(text);
        layout->addSpacing(8);
        m_entries.push_back(text);
    }
    layout->addStretch(1);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("heatmapSummary"));
    layout->addWidget(m_summary);
    hide();
}

void HeatmapLegend::showCoverage(const planning::CoverageResult* coverage) {
    if (!coverage) {
        hide();
        return;
    }
    const QLocale locale;
    m_summary->setText(tr("zone %1 % covered · coverable part %2 % · uncoverable %3 cm²")
                           .arg(locale.toString(100.0 * coverage->coverage, 'f', 1),
                                locale.toString(100.0 * coverage->coverableCoverage, 'f', 1),
                                locale.toString(
                                    (coverage->areaMm2 - coverage->coverableAreaMm2) / 100.0, 'f',
                                    0)));
    show();
}

QString HeatmapLegend::summary() const { return m_summary->text(); }

} // namespace geocover::gui
