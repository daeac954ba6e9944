#include "occt_progress.h"

#include "planning/cancel.h"

#include <exception>

namespace geocover::plugins::step {

namespace {

// Finer steps only cost the GUI thread events: 200 reports for a whole import.
constexpr double kReportStep = 0.005;

} // namespace

void MonitorProgress::throwIfCancelled() const {
    if (m_monitor.isCancelled())
        throw planning::Cancelled();
}

void MonitorProgress::finish() {
    if (m_reported < 1.0) {
        m_reported = 1.0;
        m_monitor.report(1.0);
    }
}

void MonitorProgress::Show(const Message_ProgressScope&, const Standard_Boolean force) {
    // A scope that closes, whether its work is done or not, advances the position to its end:
    // after a Cancel, or while an error unwinds the import, that is not progress to report.
    if (std::uncaught_exceptions() > m_unwinding || m_monitor.isCancelled())
        return;
    const double position = GetPosition();
    if (position < m_reported + kReportStep && !(force && position > m_reported))
        return;
    m_reported = position;
    m_monitor.report(position);
}

} // namespace geocover::plugins::step
