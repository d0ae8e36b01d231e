#pragma once
// Worker threads by default, as sweep and widths on the command line: every core, at most 256.
#include <algorithm>
#include <thread>

namespace normgen::python {

inline int all_cores() { return static_cast<int>(std::min(256u, std::max(1u, std::thread::hardware_concurrency()))); }

}  // namespace normgen::python
