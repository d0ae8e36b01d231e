#pragma once
// Worker threads by default (sweep and widths, on the command line and in the Python module):
// every core, at most max_threads.
#include <algorithm>
#include <thread>

namespace normgen::tb {

constexpr long long max_threads = 256;

inline int all_cores() {
    return static_cast<int>(std::min<long long>(max_threads, std::max(1u, std::thread::hardware_concurrency())));
}

}  // namespace normgen::tb
