#include "widgets/zone_tools.h"

#include <QButtonGroup>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace geocover::gui {

ZoneTools::ZoneTools(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* help = new QLabel(tr("Left button on the panel adds to the zone; hold Ctrl to remove. "
                               "Alt + drag orbits, the middle button pans."),
                            this);
    help->setWordWrap(true);
    layout->addWidget(help);

    auto* toolRow = new QHBoxLayout;
    m_tools = new QButtonGroup(this);
    const std::pair<Tool, QString> tools[] = {
        {Tool::Patch, tr("&Patch")}, {Tool::Brush, tr("&Brush")}, {Tool::Box, tr("Bo&x")}};
    for (const auto& [tool, text] : tools) {
        auto* button = new QToolButton(this);
        button->setText(text);
        button->setCheckable(true);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        m_tools->addButton(button, static_cast<int>(tool));
        toolRow->addWidget(button);
    }
    m_tools->button(static_cast<int>(Tool::Patch))
        ->setToolTip(tr("Click a patch bounded by sharp edges (or drag across several)"));
    m_tools->button(static_cast<int>(Tool::Brush))
        ->setToolTip(tr("Paint on the surface within the brush radius"));
    m_tools->button(static_cast<int>(Tool::Box))
        ->setToolTip(tr("Drag a box: the faces seen inside it"));
    m_tools->button(static_cast<int>(Tool::Patch))->setChecked(true);
    toolRow->addStretch();
    layout->addLayout(toolRow);
    connect(m_tools, &QButtonGroup::idClicked, this,
            [this](int id) { emit toolChanged(static_cast<Tool>(id)); });

    auto* form = new QFormLayout;
    m_radius = new QDoubleSpinBox(this);
    m_radius->setRange(1.0, 100000.0);
    m_radius->setDecimals(0);
    m_radius->setSuffix(tr(" mm"));
    m_radius->setValue(50.0);
    form->addRow(tr("Brush &radius:"), m_radius);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    auto* whole = new QPushButton(tr("&Whole Panel"), this);
    auto* reset = new QPushButton(tr("&Default"), this);
    reset->setToolTip(tr("The default zone: the outer skin on the inspected side"));
    auto* invert = new QPushButton(tr("&Invert"), this);
    buttons->addWidget(whole);
    buttons->addWidget(reset);
    buttons->addWidget(invert);
    layout->addLayout(buttons);
    connect(whole, &QPushButton::clicked, this, &ZoneTools::wholePanelRequested);
    connect(reset, &QPushButton::clicked, this, &ZoneTools::defaultZoneRequested);
    connect(invert, &QPushButton::clicked, this, &ZoneTools::invertRequested);

    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    layout->addStretch();
}

ZoneTools::Tool ZoneTools::tool() const {
    return static_cast<Tool>(m_tools->checkedId());
}

void ZoneTools::setTool(Tool tool) {
    if (auto* button = m_tools->button(static_cast<int>(tool))) {
        button->setChecked(true);
        emit toolChanged(tool);
    }
}

double ZoneTools::brushRadiusMm() const {
    return m_radius->value();
}

void ZoneTools::setBrushRadiusMm(double radiusMm) {
    m_radius->setValue(radiusMm);
}

void ZoneTools::setSummary(double zoneMm2, double panelMm2, bool custom) {
    const double percent = panelMm2 > 0.0 ? 100.0 * zoneMm2 / panelMm2 : 0.0;
    m_summary->setText((custom ? tr("Zone (edited): %1 m² of %2 m² (%3 %)")
                               : tr("Zone (default): %1 m² of %2 m² (%3 %)"))
                           .arg(zoneMm2 * 1e-6, 0, 'f', 3)
                           .arg(panelMm2 * 1e-6, 0, 'f', 3)
                           .arg(percent, 0, 'f', 1));
}

QString ZoneTools::summary() const {
    return m_summary->text();
}

} // namespace geocover::gui
