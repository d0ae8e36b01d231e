// explore::run_workers: an exception in any search thread reaches the caller after every thread
// has joined (it ended the process in std::terminate, exit 134, from `widths --psi-max-deg nan`).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include <normgen/explore/worker_pool.hpp>

namespace {
using normgen::explore::run_workers;

TEST(WorkerPool, AnExceptionInAnotherThreadReachesTheCaller) {
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> ran{0};
    std::atomic<bool> stop{false};
    EXPECT_THROW(run_workers(
                     4,
                     [&] {
                         ++ran;
                         if (std::this_thread::get_id() != caller) throw std::invalid_argument("bad line");
                     },
                     &stop),
                 std::invalid_argument);
    EXPECT_EQ(ran, 4);  // every thread ran and was joined
    EXPECT_TRUE(stop);
}

TEST(WorkerPool, AnExceptionInTheCallingThreadWaitsForTheOthers) {
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> finished{0};
    EXPECT_THROW(run_workers(3,
                             [&] {
                                 if (std::this_thread::get_id() == caller) throw std::runtime_error("here");
                                 ++finished;
                             }),
                 std::runtime_error);
    EXPECT_EQ(finished, 2);
}
}  // namespace
