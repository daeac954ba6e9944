#include "widgets/timeline_widget.h"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTimer>
#include <algorithm>
#include <cmath>

namespace geocover::gui {

namespace {

constexpr int kTicksPerSecond = 100; // slider units: centiseconds
constexpr int kFrameMs = 33;         // about 30 frames a second
constexpr double kSpeeds[] = {1.0, 2.0, 5.0, 10.0};

QString clock(double s) {
    const int cs = static_cast<int>(std::lround(std::max(0.0, s) * 10.0));
    return QStringLiteral("%1:%2.%3")
        .arg(cs / 600)
        .arg((cs / 10) % 60, 2, 10, QLatin1Char('0'))
        .arg(cs % 10);
}

} // namespace

MarkedSlider::MarkedSlider(QWidget* parent)
    : QSlider(Qt::Horizontal, parent) {}

void MarkedSlider::setMarks(std::vector<std::pair<int, int>> marks) {
    m_marks = std::move(marks);
    update();
}

void MarkedSlider::paintEvent(QPaintEvent* event) {
    QSlider::paintEvent(event);
    if (m_marks.empty() || maximum() <= minimum())
        return;
    QStyleOptionSlider option;
    initStyleOption(&option);
    const QRect groove =
        style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
    const QRect handle =
        style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
    // The handle's centre travels from half a handle in to half a handle short of the end.
    const double left = groove.left() + 0.5 * handle.width();
    const double span = std::max(1.0, groove.width() - double(handle.width()));
    const auto x = [&](int v) {
        return left + span * double(v - minimum()) / double(maximum() - minimum());
    };
    QPainter painter(this);
    const QColor red(225, 40, 40, 200);
    const int h = std::max(4, groove.height() / 2);
    for (const auto& [from, to] : m_marks) {
        const double x0 = x(from), x1 = std::max(x(to), x0 + 2.0);
        painter.fillRect(QRectF(x0, groove.center().y() - 0.5 * h, x1 - x0, h), red);
    }
}

TimelineWidget::TimelineWidget(QWidget* parent)
    : QWidget(parent)
    , m_play(new QPushButton(tr("Play"), this))
    , m_back(new QPushButton(tr("◀|"), this))
    , m_forward(new QPushButton(tr("|▶"), this))
    , m_slider(new MarkedSlider(this))
    , m_speed(new QComboBox(this))
    , m_label(new QLabel(this))
    , m_timer(new QTimer(this)) {
    m_play->setObjectName(QStringLiteral("playbackPlay"));
    m_play->setCheckable(true);
    m_play->setToolTip(tr("Play or pause the robot's program"));
    m_back->setObjectName(QStringLiteral("playbackBack"));
    m_back->setToolTip(tr("Back to the previous move's end"));
    m_forward->setObjectName(QStringLiteral("playbackForward"));
    m_forward->setToolTip(tr("On to the next move's end"));
    m_slider->setObjectName(QStringLiteral("playbackSlider"));
    m_slider->setToolTip(tr("Time in the program; red where the robot collides"));
    m_speed->setObjectName(QStringLiteral("playbackSpeed"));
    m_speed->setToolTip(tr("Playback speed, times real time"));
    for (const double s : kSpeeds)
        m_speed->addItem(tr("×%1").arg(s));
    m_label->setObjectName(QStringLiteral("playbackTime"));
    m_label->setMinimumWidth(
        m_label->fontMetrics().horizontalAdvance(QStringLiteral("00:00.0 / 00:00.0")));
    m_timer->setInterval(kFrameMs);
    m_timer->setTimerType(Qt::PreciseTimer);

    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(m_back);
    row->addWidget(m_play);
    row->addWidget(m_forward);
    row->addWidget(m_slider, 1);
    row->addWidget(m_label);
    row->addWidget(m_speed);

    connect(m_play, &QPushButton::toggled, this, [this](bool on) { on ? play() : pause(); });
    connect(m_back, &QPushButton::clicked, this, &TimelineWidget::stepBack);
    connect(m_forward, &QPushButton::clicked, this, &TimelineWidget::stepForward);
    connect(m_slider, &QSlider::sliderMoved, this,
            [this](int v) { setTime(double(v) / kTicksPerSecond); });
    connect(m_slider, &QSlider::actionTriggered, this, [this](int action) {
        if (action != QAbstractSlider::SliderMove) // page and arrow steps: the new position
            QTimer::singleShot(0, this,
                               [this] { setTime(double(m_slider->value()) / kTicksPerSecond); });
    });
    connect(m_timer, &QTimer::timeout, this, &TimelineWidget::tick);
    setProgram(0.0, {}, {});
}

void TimelineWidget::setProgram(double durationS, std::vector<double> stepTimes,
                                const std::vector<std::pair<double, double>>& collisions) {
    pause();
    m_duration = std::max(0.0, durationS);
    m_steps = std::move(stepTimes);
    std::sort(m_steps.begin(), m_steps.end());
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, static_cast<int>(std::ceil(m_duration * kTicksPerSecond)));
    m_slider->setPageStep(kTicksPerSecond);
    std::vector<std::pair<int, int>> marks;
    for (const auto& [from, to] : collisions)
        marks.emplace_back(static_cast<int>(from * kTicksPerSecond),
                           static_cast<int>(std::ceil(to * kTicksPerSecond)));
    m_slider->setMarks(std::move(marks));
    m_time = -1.0; // so setTime reports
    setTime(0.0);
    updateEnabled();
}

void TimelineWidget::setTime(double t) {
    t = std::clamp(t, 0.0, m_duration);
    if (t == m_time)
        return;
    m_time = t;
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(static_cast<int>(std::lround(t * kTicksPerSecond)));
    }
    updateLabel();
    emit timeChanged(t);
}

bool TimelineWidget::isPlaying() const {
    return m_timer->isActive();
}

double TimelineWidget::speed() const {
    return kSpeeds[std::clamp(m_speed->currentIndex(), 0, 3)];
}

void TimelineWidget::setSpeedIndex(int index) {
    m_speed->setCurrentIndex(std::clamp(index, 0, 3));
}

void TimelineWidget::play() {
    if (m_duration <= 0.0)
        return;
    if (m_time >= m_duration)
        setTime(0.0); // from the start again
    m_lastTick = QDateTime::currentMSecsSinceEpoch();
    m_timer->start();
    const QSignalBlocker block(m_play);
    m_play->setChecked(true);
    m_play->setText(tr("Pause"));
}

void TimelineWidget::pause() {
    m_timer->stop();
    const QSignalBlocker block(m_play);
    m_play->setChecked(false);
    m_play->setText(tr("Play"));
}

void TimelineWidget::stepForward() {
    pause();
    const auto next = std::upper_bound(m_steps.begin(), m_steps.end(), m_time + 1e-6);
    setTime(next == m_steps.end() ? m_duration : *next);
}

void TimelineWidget::stepBack() {
    pause();
    const auto previous = std::lower_bound(m_steps.begin(), m_steps.end(), m_time - 1e-6);
    setTime(previous == m_steps.begin() ? 0.0 : *std::prev(previous));
}

void TimelineWidget::tick() {
    // Real elapsed time, not the timer's nominal interval: a busy frame does not slow the clock.
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const double elapsed = double(now - m_lastTick) / 1000.0;
    m_lastTick = now;
    setTime(m_time + elapsed * speed());
    if (m_time >= m_duration)
        pause();
}

void TimelineWidget::updateLabel() {
    m_label->setText(tr("%1 / %2").arg(clock(m_time), clock(m_duration)));
}

void TimelineWidget::updateEnabled() {
    const bool on = m_duration > 0.0;
    for (QWidget* w : std::initializer_list<QWidget*>{m_play, m_back, m_forward, m_slider})
        w->setEnabled(on);
}

} // namespace geocover::gui
