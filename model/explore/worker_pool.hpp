#pragma once
// Runs one task on several threads, this one among them, and joins them all before returning:
// an exception in any thread (a line the arithmetic refuses) is rethrown here, in the caller's
// thread, after the join, never left to std::terminate ("terminate called without an active
// exception"). `stop`, if given, is raised on the first exception so the others finish early.
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace normgen::explore {

template <typename Work>
void run_workers(int threads, const Work& work, std::atomic<bool>* stop = nullptr) {
    std::exception_ptr first;
    std::mutex mutex;
    const auto guarded = [&] {
        try {
            work();
        } catch (...) {
            const std::lock_guard<std::mutex> lock(mutex);
            if (!first) first = std::current_exception();
            if (stop) *stop = true;
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(guarded);
    guarded();
    for (auto& t : pool) t.join();
    if (first) std::rethrow_exception(first);
}

}  // namespace normgen::explore
