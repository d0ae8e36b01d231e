#pragma once
// The process's CPU time, seconds: steadier than wall time on a shared machine (it leaves out the
// time the process waited for a core).
#include <time.h>

namespace normgen::bench {

inline double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace normgen::bench
