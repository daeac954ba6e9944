#pragma once

#include <QSlider>
#include <QWidget>
#include <utility>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QTimer;

namespace geocover::gui {

/// A slider whose groove is marked red over given stretches (where the program collides).
class MarkedSlider : public QSlider {
    Q_OBJECT

public:
    explicit MarkedSlider(QWidget* parent = nullptr);
    /// Stretches [from, to] in the slider's own units.
    void setMarks(std::vector<std::pair<int, int>> marks);
    const std::vector<std::pair<int, int>>& marks() const { return m_marks; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<std::pair<int, int>> m_marks;
};

/// Playback controls for a program of known duration (docs/motion.md, "Playback"): play, pause,
/// a move back or forward, a scrub slider with the colliding stretches marked red, and the speed
/// (×1, ×2, ×5, ×10 of real time). A QTimer on the GUI thread advances the time; whoever shows
/// the program listens to timeChanged().
class TimelineWidget : public QWidget {
    Q_OBJECT

public:
    explicit TimelineWidget(QWidget* parent = nullptr);

    /// A program of `durationS` whose moves arrive at `stepTimes` (ascending, seconds) and
    /// collide over `collisions` (seconds); duration 0: no program (the controls disabled).
    void setProgram(double durationS, std::vector<double> stepTimes,
                    const std::vector<std::pair<double, double>>& collisions);
    double time() const { return m_time; }
    double duration() const { return m_duration; }
    /// Moves to t (clamped) and says so.
    void setTime(double t);
    bool isPlaying() const;
    double speed() const;

    void play();
    void pause();
    /// To the next (previous) move's arrival.
    void stepForward();
    void stepBack();
    /// Playback speed by its index in ×1, ×2, ×5, ×10.
    void setSpeedIndex(int index);

    MarkedSlider* slider() const { return m_slider; }

signals:
    void timeChanged(double t);

private:
    void tick();
    void updateLabel();
    void updateEnabled();

    QPushButton* m_play;
    QPushButton* m_back;
    QPushButton* m_forward;
    MarkedSlider* m_slider;
    QComboBox* m_speed;
    QLabel* m_label;
    QTimer* m_timer;
    double m_duration = 0.0;
    double m_time = 0.0;
    std::vector<double> m_steps;
    qint64 m_lastTick = 0; ///< ms since epoch of the last timer tick
};

} // namespace geocover::gui
