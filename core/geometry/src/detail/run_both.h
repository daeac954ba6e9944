#pragma once

// Two independent pieces of work on two threads (plain std::thread: geometry has no pool).

#include <exception>
#include <thread>
#include <utility>

namespace geocover::geometry::detail {

/// Runs first on a new thread and second on this one, and returns when both are done; when
/// !parallel (small inputs, where a thread costs more than it saves), one after the other.
/// An exception from either is rethrown here (first's when both throw) after both have ended.
template <class First, class Second> void runBoth(bool parallel, First&& first, Second&& second) {
    if (!parallel) {
        first();
        second();
        return;
    }
    std::exception_ptr firstError;
    std::thread worker([&] {
        try {
            first();
        } catch (...) {
            firstError = std::current_exception();
        }
    });
    std::exception_ptr secondError;
    try {
        second();
    } catch (...) {
        secondError = std::current_exception();
    }
    worker.join();
    if (firstError)
        std::rethrow_exception(firstError);
    if (secondError)
        std::rethrow_exception(secondError);
}

} // namespace geocover::geometry::detail
