#pragma once
// Worker threads by default (sweep and widths, on the command line and in the Python module):
// every core, at most 256.
#include <algorithm>
#include <thread>

namespace normgen::tb {

inline int all_cores() { return static_cast<int>(std::min(256u, std::max(1u, std::thread::hardware_concurrency()))); }

}  // namespace normgen::tb
