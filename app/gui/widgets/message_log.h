#pragma once

#include <QStringList>
#include <QWidget>
#include <array>

class QTreeWidget;
class QPushButton;

namespace geocover::gui {

/// A read-only log of timestamped messages (time, level icon and colour, text) with a Clear
/// button. It can also take over the process's qWarning/qCritical output.
class MessageLog : public QWidget {
    Q_OBJECT

public:
    /// Severity of one log line.
    enum class Level { Info, Warning, Error };
    Q_ENUM(Level)

    /// Lines kept; older ones are dropped first (a chatty warning must not eat the memory).
    static constexpr int kMaxLines = 5000;

    explicit MessageLog(QWidget* parent = nullptr);
    /// Uninstalls the Qt message handler if this log installed it.
    ~MessageLog() override;

    /// Lines of this level in the log now (after Clear: 0).
    int count(Level level) const;
    /// Every line, oldest first, as "hh:mm:ss level text" with the level in English
    /// ("info", "warning", "error"), for tests and copying.
    QStringList lines() const;

    /// Routes qWarning/qCritical of every thread into this log (queued onto its thread), then
    /// passes them on to the handler installed before. One log at a time: a second call on
    /// another log takes over. Undone by the destructor or uninstallQtMessageHandler().
    void installQtMessageHandler();
    void uninstallQtMessageHandler();

public slots:
    void append(geocover::gui::MessageLog::Level level, const QString& text);
    void clear();

signals:
    /// After a line was added.
    void appended(geocover::gui::MessageLog::Level level, const QString& text);

private:
    QTreeWidget* m_view;
    QPushButton* m_clear;
    std::array<int, 3> m_counts{};
    bool m_scrollPending = false;
};

} // namespace geocover::gui
