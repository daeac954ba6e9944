#include "widgets/travel_dock.h"

#include "document/cell_simulation.h"
#include "document/document.h"
#include "document/travel_staleness.h"
#include "geometry/error.h"
#include "widgets/simulation_settings_dialog.h"
#include "widgets/timeline_widget.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

namespace geocover::gui {

namespace {

enum Column { From, To, Time, Clearance, Contact, Via, Flip, ColumnCount };

QString endName(const document::CellSimulation& s, int index) {
    if (index < 0)
        return TravelDock::tr("home");
    const planning::TravelStop& stop = s.stops[static_cast<std::size_t>(index)];
    return TravelDock::tr("%1 (%2, %3)").arg(index + 1).arg(stop.index.i).arg(stop.index.j);
}

QString number(double v, int decimals) {
    return std::isfinite(v) ? QLocale().toString(v, 'f', decimals) : TravelDock::tr("—");
}

QString contactText(const motion::CollisionReport& c) {
    const QString with = c.obstacle == motion::Obstacle::Link
                             ? QString::fromStdString(c.otherLink)
                             : QString::fromLatin1(motion::obstacleName(c.obstacle));
    return TravelDock::tr("%1 hits %2").arg(QString::fromStdString(c.link), with);
}

QTableWidgetItem* item(const QString& text, bool red = false) {
    auto* out = new QTableWidgetItem(text);
    out->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    if (red)
        out->setForeground(QColor(200, 30, 30));
    return out;
}

} // namespace

TravelDock::TravelDock(document::Document* document, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
    , m_simulate(new QPushButton(tr("Simulate"), this))
    , m_settings(new QPushButton(tr("Settings…"), this))
    , m_cancel(new QPushButton(tr("Cancel"), this))
    , m_progress(new QProgressBar(this))
    , m_status(new QLabel(this))
    , m_stale(new QLabel(this))
    , m_cycleTime(new QLabel(this))
    , m_collisions(new QLabel(this))
    , m_flips(new QLabel(this))
    , m_clearance(new QLabel(this))
    , m_unreachable(new QLabel(this))
    , m_moves(new QTableWidget(this))
    , m_timeline(new TimelineWidget(this)) {
    m_simulate->setObjectName(QStringLiteral("simulateRobot"));
    m_simulate->setToolTip(tr("Simulate the robot's program over the travel path: joint "
                              "solutions, collisions and cycle time"));
    m_settings->setObjectName(QStringLiteral("simulationSettings"));
    m_settings->setToolTip(tr("How the program is simulated: collision margin, floor, camera "
                              "body, home pose, joint speed, trigger time"));
    m_cancel->setObjectName(QStringLiteral("cancelSimulation"));
    m_progress->setObjectName(QStringLiteral("simulationProgress"));
    m_progress->setRange(0, 1000);
    m_status->setObjectName(QStringLiteral("simulationStatus"));
    m_status->setWordWrap(true);
    m_stale->setObjectName(QStringLiteral("travelPathStale"));
    m_stale->setWordWrap(true);
    m_stale->setStyleSheet(QStringLiteral("color: rgb(200, 30, 30)"));
    m_cycleTime->setObjectName(QStringLiteral("simCycleTime"));
    m_collisions->setObjectName(QStringLiteral("simCollisions"));
    m_flips->setObjectName(QStringLiteral("simFlips"));
    m_clearance->setObjectName(QStringLiteral("simClearance"));
    m_unreachable->setObjectName(QStringLiteral("simPassedOver"));
    m_moves->setObjectName(QStringLiteral("simulationMoves"));
    m_moves->setColumnCount(ColumnCount);
    m_moves->setHorizontalHeaderLabels({tr("From"), tr("To"), tr("Time (s)"), tr("Clearance (mm)"),
                                        tr("Contact"), tr("Via (mm)"), tr("Flip")});
    m_moves->verticalHeader()->setVisible(false);
    m_moves->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_moves->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_moves->setToolTip(tr("Double-click a move to play from its start"));

    auto* run = new QHBoxLayout;
    run->addWidget(m_simulate);
    run->addWidget(m_settings);
    run->addWidget(m_progress, 1);
    run->addWidget(m_cancel);
    auto* figures = new QFormLayout;
    figures->addRow(tr("Cycle time (s):"), m_cycleTime);
    figures->addRow(tr("Collisions:"), m_collisions);
    figures->addRow(tr("Configuration flips:"), m_flips);
    figures->addRow(tr("Smallest clearance (mm):"), m_clearance);
    figures->addRow(tr("Viewpoints passed over:"), m_unreachable);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(run);
    layout->addWidget(m_stale);
    layout->addWidget(m_status);
    layout->addLayout(figures);
    layout->addWidget(m_moves, 1);
    layout->addWidget(m_timeline);

    using document::Document;
    connect(m_simulate, &QPushButton::clicked, this, &TravelDock::simulate);
    connect(m_settings, &QPushButton::clicked, this, &TravelDock::editSimulationSettings);
    connect(document, &Document::cellChanged, this,
            [this] { m_settings->setEnabled(m_document && m_document->cell()); });
    connect(m_cancel, &QPushButton::clicked, this, [this] {
        if (m_document)
            m_document->cancelSimulation();
    });
    connect(document, &Document::simulationProgress, this, [this](double fraction) {
        m_progress->setRange(0, 1000);
        m_progress->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
    });
    connect(document, &Document::simulationFinished, this, &TravelDock::finished);
    connect(document, &Document::simulationChanged, this, &TravelDock::showSimulation);
    connect(m_timeline, &TimelineWidget::timeChanged, this, &TravelDock::playbackChanged);
    connect(m_moves, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        if (m_shown && row >= 0 && static_cast<std::size_t>(row) < m_playback.moveCount())
            m_timeline->setTime(m_playback.moveStart(static_cast<std::size_t>(row)));
    });
    for (const auto signal :
         {&Document::placementChanged, &Document::travelSettingsChanged, &Document::documentReset})
        connect(document, signal, this, &TravelDock::showStaleness);
    for (const auto signal : {&Document::setAdded, &Document::setRemoved, &Document::setChanged})
        connect(document, signal, this, &TravelDock::showStaleness);
    setRunning(false);
    m_settings->setEnabled(document->cell().has_value());
    showSimulation();
    showStaleness();
}

QString TravelDock::stalenessMessage(document::TravelStaleness staleness) {
    switch (staleness) {
    case document::TravelStaleness::Current:
        return {};
    case document::TravelStaleness::PlacementChanged:
        return tr("the panel placement changed since it was planned");
    case document::TravelStaleness::ViewpointsChanged:
        return tr("it does not visit the saved viewpoints as they are now (moved, or a set "
                  "shown or hidden)");
    }
    return {};
}

void TravelDock::showStaleness() {
    document::TravelStaleness stale = document::TravelStaleness::Current;
    try {
        if (m_document)
            stale = document::travelStaleness(*m_document);
    } catch (const InputError&) {
        // An unreadable stored path: the simulation's request says why.
    }
    m_stale->setVisible(stale != document::TravelStaleness::Current);
    m_stale->setText(tr("The travel path is out of date: %1. Plan it again (Travel → Plan "
                        "Path) before simulating or exporting.")
                         .arg(stalenessMessage(stale)));
}

void TravelDock::editSimulationSettings() {
    if (!m_document || !m_document->cell()) {
        emit problem(tr("Simulation settings: choose a robot first (the Robot dock)"));
        return;
    }
    auto* dialog = new SimulationSettingsDialog(m_document->cell()->simulation, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this,
            [this, dialog] { applySimulationSettings(dialog->settings()); });
    dialog->open();
}

void TravelDock::applySimulationSettings(const document::CellSimulationSettings& settings) {
    if (!m_document || !m_document->cell())
        return;
    document::RobotCell cell = *m_document->cell();
    cell.simulation = settings;
    try {
        m_document->setCell(cell, tr("Change simulation settings"));
    } catch (const InputError& e) {
        emit problem(tr("Simulation settings: %1").arg(QString::fromStdString(e.what())));
    }
}

void TravelDock::simulate() {
    if (!m_document || m_document->isSimulationRunning())
        return;
    try {
        m_document->requestSimulation();
    } catch (const InputError& e) {
        const QString message = tr("Simulation: %1").arg(QString::fromStdString(e.what()));
        m_status->setText(message);
        emit problem(message);
        return;
    }
    m_progress->setRange(0, 0); // busy until the first report (the collision scene is built)
    m_status->setText(tr("Simulating…"));
    setRunning(true);
}

void TravelDock::finished(bool ok, const QString& message) {
    setRunning(false);
    if (ok)
        m_status->setText(tr("Simulated: %1").arg(message));
    else if (message == document::Document::tr("cancelled"))
        m_status->setText(tr("Simulation cancelled"));
    else {
        m_status->setText(tr("Simulation: %1").arg(message));
        emit problem(m_status->text());
    }
}

void TravelDock::setRunning(bool running) {
    m_simulate->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_progress->setVisible(running);
}

void TravelDock::showSimulation() {
    m_shown = m_document ? m_document->simulation() : nullptr;
    m_moves->setRowCount(0);
    const QString none = tr("—");
    if (!m_shown) {
        for (QLabel* l : {m_cycleTime, m_collisions, m_flips, m_clearance, m_unreachable})
            l->setText(none);
        if (!m_document || !m_document->isSimulationRunning())
            m_status->setText(tr("Not simulated: plan a travel path, choose a robot, then "
                                 "Simulate"));
        m_playback = {};
        m_timeline->setProgram(0.0, {}, {});
        emit playbackChanged();
        return;
    }
    const document::CellSimulation& s = *m_shown;
    const motion::SimulationResult& r = s.result;
    m_cycleTime->setText(number(r.cycleTimeS, 1));
    m_collisions->setText(QLocale().toString(r.collisions));
    m_flips->setText(QLocale().toString(s.flips()));
    m_clearance->setText(number(r.minClearanceMm, 1));
    m_unreachable->setText(QLocale().toString(s.unreachable()));
    m_moves->setRowCount(static_cast<int>(r.moves.size()));
    for (std::size_t k = 0; k < r.moves.size(); ++k) {
        const motion::MoveReport& m = r.moves[k];
        const int row = static_cast<int>(k);
        const bool hit = m.collision.has_value();
        m_moves->setItem(row, From, item(endName(s, m.from)));
        m_moves->setItem(row, To, item(endName(s, m.to)));
        m_moves->setItem(row, Time, item(number(m.timeS, 2)));
        m_moves->setItem(row, Clearance, item(number(m.minClearanceMm, 1)));
        m_moves->setItem(row, Contact, item(hit ? contactText(*m.collision) : QString(), hit));
        m_moves->setItem(row, Via, item(m.viaLiftMm ? number(*m.viaLiftMm, 0) : QString()));
        m_moves->setItem(row, Flip, item(m.flip ? tr("flip") : QString(), m.flip));
    }
    m_playback = motion::PlaybackTimeline(r, s.settings.home, s.holdS());
    std::vector<double> steps;
    std::vector<std::pair<double, double>> collisions;
    for (std::size_t k = 0; k < m_playback.moveCount(); ++k) {
        steps.push_back(m_playback.moveEnd(k));
        if (const auto contact = m_playback.contactTime(k))
            collisions.emplace_back(*contact, m_playback.moveEnd(k));
    }
    m_timeline->setProgram(m_playback.duration(), std::move(steps), collisions);
    emit playbackChanged();
}

std::optional<motion::PlaybackState> TravelDock::playbackState() const {
    if (!m_shown)
        return std::nullopt;
    return m_playback.stateAt(m_timeline->time());
}

} // namespace geocover::gui
