#pragma once

#include "document/travel_staleness.h"
#include "motion/playback.h"

#include <QPointer>
#include <QWidget>
#include <memory>
#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace geocover::document {
class Document;
struct CellSimulation;
struct CellSimulationSettings;
} // namespace geocover::document

namespace geocover::gui {

class TimelineWidget;

/// The Travel dock (issue 16): Simulate runs the Document's simulation of the travel path with
/// the robot cell (progress, Cancel; refused while the travel path is out of date, which the dock
/// says in red: document::travelStaleness); then the cycle time, collisions, flips, the smallest
/// clearance and a table of the moves (time, clearance, contact, via point, flip), and the
/// timeline that plays the program back (docs/motion.md, "Playback"). The dock computes the
/// pose at the timeline's time (motion::PlaybackTimeline); PlaybackView draws it.
class TravelDock : public QWidget {
    Q_OBJECT

public:
    /// The document must outlive the dock.
    explicit TravelDock(document::Document* document, QWidget* parent = nullptr);

    /// Starts the simulation (Travel → Simulate Robot); a refusal goes to problem().
    void simulate();
    /// Opens the Simulation Settings dialog for the cell (Travel → Simulation Settings, the
    /// dock's Settings…); OK makes its settings the cell's, one undo step. Without a cell, a
    /// problem().
    void editSimulationSettings();
    /// The cell's simulation settings become `settings` (one undo step, nothing when equal); a
    /// refusal goes to problem().
    void applySimulationSettings(const document::CellSimulationSettings& settings);
    TimelineWidget& timeline() const { return *m_timeline; }
    /// The program at the timeline's time; nullopt without a simulation.
    std::optional<motion::PlaybackState> playbackState() const;
    const motion::PlaybackTimeline& playback() const { return m_playback; }
    /// The simulation shown (null: none).
    const std::shared_ptr<const document::CellSimulation>& shown() const { return m_shown; }
    QTableWidget& movesTable() const { return *m_moves; }
    /// Why a travel path is out of date, translated, as the end of a sentence; empty for a
    /// current one (document::stalenessText in English).
    static QString stalenessMessage(document::TravelStaleness staleness);

signals:
    void problem(const QString& message);
    /// The pose to draw changed (the time moved, or a simulation came or went).
    void playbackChanged();

private:
    void showSimulation(); ///< document → figures, table, timeline
    void showStaleness();  ///< whether the stored travel path is out of date
    void finished(bool ok, const QString& message);
    void setRunning(bool running);

    QPointer<document::Document> m_document;
    QPushButton* m_simulate;
    QPushButton* m_settings;
    QPushButton* m_cancel;
    QProgressBar* m_progress;
    QLabel* m_status;
    QLabel* m_stale;
    QLabel* m_cycleTime;
    QLabel* m_collisions;
    QLabel* m_flips;
    QLabel* m_clearance;
    QLabel* m_unreachable;
    QTableWidget* m_moves;
    TimelineWidget* m_timeline;
    std::shared_ptr<const document::CellSimulation> m_shown;
    motion::PlaybackTimeline m_playback;
};

} // namespace geocover::gui
