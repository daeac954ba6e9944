#pragma once

#include "pluginapi/importer_plugin.h"

#include <Message_ProgressIndicator.hxx>
#include <exception>

namespace geocover::plugins::step {

/// OpenCASCADE's progress indicator fed to the importer API's monitor: every OCCT algorithm
/// given a range from Start() advances it (Show() reports the position, throttled to steps of
/// 0.5 % and never decreasing) and polls Cancel through UserBreak(), which BRepMesh calls from
/// its worker threads between faces and between refinement passes of a face.
class MonitorProgress : public Message_ProgressIndicator {
    DEFINE_STANDARD_RTTI_INLINE(MonitorProgress, Message_ProgressIndicator)

public:
    explicit MonitorProgress(const pluginapi::ImportMonitor& monitor)
        : m_monitor(monitor)
        , m_unwinding(std::uncaught_exceptions()) {}

    /// Throws planning::Cancelled when the user asked to stop; called between the steps, since
    /// an OCCT algorithm that was broken off simply returns a partial result.
    void throwIfCancelled() const;
    /// Reports the end (1.0) once everything is done.
    void finish();

protected:
    Standard_Boolean UserBreak() override { return m_monitor.isCancelled(); }
    void Show(const Message_ProgressScope& scope, const Standard_Boolean force) override;

private:
    const pluginapi::ImportMonitor& m_monitor;
    int m_unwinding;          ///< exceptions in flight when the import began
    double m_reported = -1.0; ///< guarded by OCCT's indicator mutex (Show is never concurrent)
};

} // namespace geocover::plugins::step
