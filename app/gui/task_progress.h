#pragma once

#include <QWidget>
#include <functional>

class QLabel;
class QProgressBar;
class QToolButton;

namespace geocover::gui {

/// The status bar's indicator for long work (import, automatic coverage, coverage
/// evaluation): what runs, how far it is, and a Cancel button. Hidden while nothing runs. One
/// task at a time: the main window does not start a second kind while one runs.
class TaskProgress : public QWidget {
    Q_OBJECT
public:
    explicit TaskProgress(QWidget* parent = nullptr);

    /// Shows `title` with a busy bar; Cancel calls `cancel` (then the caller still calls
    /// finish() when the work has actually stopped).
    void begin(const QString& title, std::function<void()> cancel);
    /// 0..1; negative: busy (no known fraction).
    void setProgress(double fraction, const QString& detail = {});
    void finish();
    bool isRunning() const { return m_running; }
    QString title() const { return m_title; }

    /// Cancels the running task as the Cancel button does (tests, Esc).
    void cancel();

private:
    QLabel* m_label;
    QProgressBar* m_bar;
    QToolButton* m_cancelButton;
    std::function<void()> m_cancel;
    QString m_title;
    bool m_running = false;
};

} // namespace geocover::gui
