#include "document/background_task.h"

#include "planning/cancel.h"

#include <QCoreApplication>
#include <exception>
#include <new>

namespace geocover::document {

TaskFailure currentTaskFailure(const QString& what, const CancelToken& token) noexcept {
    TaskFailure failure;
    try {
        throw; // the exception being handled
    } catch (const planning::Cancelled&) {
        failure.cancelled = true;
    } catch (const std::bad_alloc&) {
        failure.message =
            QCoreApplication::translate("BackgroundTask", "out of memory while %1").arg(what);
    } catch (const std::exception& e) {
        failure.message = QString::fromStdString(e.what());
    } catch (...) {
        failure.message =
            QCoreApplication::translate("BackgroundTask", "unknown error while %1").arg(what);
    }
    if (token.isCancelled()) {
        failure.cancelled = true;
        failure.message.clear();
    }
    if (!failure.cancelled && failure.message.isEmpty())
        failure.message =
            QCoreApplication::translate("BackgroundTask", "failed while %1").arg(what);
    return failure;
}

} // namespace geocover::document
