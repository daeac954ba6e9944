#pragma once

#include <QMetaObject>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <atomic>
#include <memory>
#include <optional>
#include <utility>

/// One way to run work in the background (docs/design.md, "Background work"): the Document's
/// previews, automatic coverage and coverage evaluation, the workstation's panel loads and report
/// export all go through it. A task carries a cancel token the work polls, ends in exactly one of
/// a result, "cancelled" or a one-line error (every exception, out-of-memory included, becomes a
/// message: nothing escapes a worker thread), and is delivered on its owner's thread.
namespace geocover::document {

/// A cancel flag shared by whoever asked for the work and the worker that polls it.
class CancelToken {
public:
    CancelToken()
        : m_flag(std::make_shared<std::atomic_bool>(false)) {}
    void cancel() const { m_flag->store(true, std::memory_order_relaxed); }
    bool isCancelled() const { return m_flag->load(std::memory_order_relaxed); }
    /// For the planning functions' "keep going?" callbacks.
    auto keepGoing() const {
        return [flag = m_flag] { return !flag->load(std::memory_order_relaxed); };
    }

private:
    std::shared_ptr<std::atomic_bool> m_flag;
};

/// How a piece of work ended: a result, or cancelled, or an error (one line).
template <class Result> struct TaskOutcome {
    std::optional<Result> result;
    bool cancelled = false;
    QString error;
    bool succeeded() const { return result.has_value(); }
};

/// What the exception being handled means for a task: `cancelled` for planning::Cancelled or
/// when the token was cancelled (work stopped by a cancel may throw anything on its way out),
/// else a one-line message; `what` names the work for the messages that need it ("evaluating
/// coverage" → "out of memory while evaluating coverage"). Call only inside a catch handler.
struct TaskFailure {
    bool cancelled = false;
    QString message;
};
TaskFailure currentTaskFailure(const QString& what, const CancelToken& token) noexcept;

/// Runs `work()` here and now and says how it ended; never throws.
template <class Result, class Work>
TaskOutcome<Result> runGuarded(const QString& what, const CancelToken& token,
                               Work&& work) noexcept {
    TaskOutcome<Result> outcome;
    try {
        outcome.result.emplace(std::forward<Work>(work)());
    } catch (...) {
        outcome.result.reset();
        TaskFailure failure = currentTaskFailure(what, token);
        outcome.cancelled = failure.cancelled;
        outcome.error = std::move(failure.message);
    }
    return outcome;
}

/// One run of background work, shared by its owner and the worker. Owners derive from it to
/// keep the work's inputs beside it (snapshots: the owner's state may change meanwhile).
/// The worker writes the outcome and then marks the task done; the owner reads the outcome only
/// after claim() returned true, which it does once (the queued delivery and a synchronous wait
/// may both try).
template <class Result> class BackgroundTask {
public:
    explicit BackgroundTask(QString what)
        : m_what(std::move(what)) {}
    virtual ~BackgroundTask() = default;
    BackgroundTask(const BackgroundTask&) = delete;
    BackgroundTask& operator=(const BackgroundTask&) = delete;

    const CancelToken& token() const { return m_token; }
    void cancel() const { m_token.cancel(); }
    bool isCancelled() const { return m_token.isCancelled(); }
    bool isDone() const { return m_done.load(std::memory_order_acquire); }
    /// Owner's thread: true once, the first time it is asked after the work is done.
    bool claim() {
        if (m_claimed || !isDone())
            return false;
        m_claimed = true;
        return true;
    }
    /// Valid after claim().
    const TaskOutcome<Result>& outcome() const { return m_outcome; }
    TaskOutcome<Result>& outcome() { return m_outcome; }

    /// Worker's thread: runs the work (it gets the task) and records how it ended.
    template <class Work> void run(Work&& work) noexcept {
        m_outcome = runGuarded<Result>(m_what, m_token, [&] { return work(*this); });
        if (m_token.isCancelled() && !m_outcome.succeeded()) {
            m_outcome.cancelled = true; // a cancelled run that failed on its way out
            m_outcome.error.clear();
        }
        m_done.store(true, std::memory_order_release);
    }

private:
    QString m_what;
    CancelToken m_token;
    TaskOutcome<Result> m_outcome;
    std::atomic<bool> m_done{false};
    bool m_claimed = false; // owner's thread only
};

/// Calls `f` later on `receiver`'s thread (progress from a worker). Dropped when the receiver
/// is destroyed first; the receiver must wait for the pools whose workers post to it.
template <class F> void postToThreadOf(QObject* receiver, F&& f) {
    QMetaObject::invokeMethod(receiver, std::forward<F>(f), Qt::QueuedConnection);
}

/// Runs `work(task)` for `task` on `pool`; then `deliver(task)` on `receiver`'s thread, unless
/// the owner claimed it already (a synchronous wait: pool.waitForDone(), then
/// `if (task->claim()) deliver(task)`). The receiver waits for `pool` before it is destroyed.
template <class Task, class Work, class Deliver>
void runInBackground(QThreadPool& pool, QObject* receiver, std::shared_ptr<Task> task, Work work,
                     Deliver deliver) {
    pool.start([receiver, task, work = std::move(work), deliver = std::move(deliver)]() mutable {
        task->run([&](auto&) { return work(*task); });
        postToThreadOf(receiver, [task, deliver] {
            if (task->claim())
                deliver(task);
        });
    });
}

} // namespace geocover::document
