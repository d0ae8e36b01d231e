// `normgen widths` end to end (the session a user runs, table and all) on the two queries the
// device-widths work is held to, over the whole span domain 3..n, against the same queries over
// lines of exactly n pixels (the narrower question answered before) in the same run. Wall and CPU
// seconds of each; the ratio says what the domain costs. Usage: widths_bench [threads]
#include <systemc>  // declares sc_main, which libsystemc calls, extern "C"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "bench/cpu_seconds.hpp"
#include "app/common/threads.hpp"
#include "app/widths/session.hpp"

using namespace normgen;

namespace {
using bench::cpu_seconds;

struct Seconds {
    double wall, cpu;
};

Seconds run(tb::WidthsOptions request) {
    request.no_progress = true;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    std::ostringstream table;
    tb::widths_session(tb::widths_request(request, "widths_bench"), table);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), cpu_seconds() - cpu_start};
}

void query(const char* name, tb::WidthsOptions request) {
    const Seconds domain = run(request);
    const std::string& pixels = *request.pixels;
    request.min_pixels = std::stoll(pixels.substr(pixels.rfind(',') + 1));  // lines of n only (one n)
    const bool one_n = pixels.find(',') == std::string::npos;
    std::printf("%-44s 3..n: %6.1f s wall %6.1f s CPU", name, domain.wall, domain.cpu);
    if (one_n) {
        const Seconds exact = run(request);
        std::printf("   n only: %6.1f s wall %6.1f s CPU   ratio %.2f (CPU)", exact.wall, exact.cpu,
                    domain.cpu / exact.cpu);
    }
    std::printf("\n");
}
}  // namespace

// libsystemc (which the session library pulls in) provides main and calls sc_main.
int sc_main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each query's line as it ends
    const int threads = argc > 1 ? std::atoi(argv[1]) : tb::all_cores();
    std::printf("widths_bench: default forms, %d threads\n", threads);
    tb::WidthsOptions r;
    r.threads = threads;
    r.pixels = "1024";
    query("--pixels 1024", r);
    r.pixels = "64,256,1024";
    query("--pixels 64,256,1024", r);
    r.pixels = "1920";
    r.target_shade8 = "1,2";
    query("--pixels 1920 --target-shade8 1,2", r);
    return 0;
}
