// Throughput of the sweep engine on lines of 256 pixels, metrics included, with the lane engine
// and one point at a time, against the straightforward use of the reference API
// (ref::setup_line, ref::reference_line, per-pixel LineSetup::ideal and ref::measure_error) in
// the same run. Usage: sweep_bench [seconds per case]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "bench/cpu_seconds.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/lane_engine.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/explore/sweep.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
using Clock = std::chrono::steady_clock;

// A grid like the exploration's: many of its configurations are far off (errors of degrees,
// where the angle metric leaves its series for angle_squared.hpp's atan2), some accurate.
SweepGrid patent_grid() {
    SweepGrid g;
    g.forms = parse_forms("patent");
    g.widths = {12, 16, 20, 24};
    g.cos_widths = {12, 16, 20, 24};
    g.roundings = {ref::Rounding::truncate, ref::Rounding::nearest};
    g.carry_ins = {0, 1};
    g.pixels = {256};
    g.psi_deg = {1, 10, 30, 45, 60, 90, 120, 170};
    return g;
}

using bench::cpu_seconds;

// normals/s of wall-clock time, and of the process's CPU time (steadier on a shared machine:
// it leaves out the time the process waited for a core).
struct Rate {
    double wall, cpu;
};
// Runs `pass` (which returns the normals it produced) until `seconds` have passed.
template <typename Pass>
Rate normals_per_second(double seconds, Pass pass) {
    long long normals = 0;
    const auto start = Clock::now();
    const double cpu_start = cpu_seconds();
    double elapsed = 0;
    do {
        normals += pass();
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < seconds);
    const double n = static_cast<double>(normals);
    return {n / elapsed, n / (cpu_seconds() - cpu_start)};
}

// The baseline: what a first version would write with the reference API.
struct BaselineSummary {
    double max_angle_deg = 0, sum_angle2 = 0, max_lsb = 0;
};
BaselineSummary baseline_point(const LinePoint& line, const FormPoint& point) {
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith = point.arith;
    config.counter_width = ref::max_counter_width;
    const ref::LineSetup s = ref::setup_line(line.na, line.nb, line.pixels, config);
    BaselineSummary b;
    const auto add = [&](long long t, const std::array<ref::code_t, 3>& code) {
        const ref::NormalError e = ref::measure_error(code, s.ideal(t), point.arith);
        b.max_angle_deg = std::max(b.max_angle_deg, e.angle_deg);
        b.sum_angle2 += e.angle_deg * e.angle_deg;
        b.max_lsb = std::max(b.max_lsb, e.max_lsb);
    };
    add(0, s.n0);
    add(1, s.n1);
    for (const auto& normal : ref::reference_line(s, point.arith, s.pixels - 2)) add(normal.t, normal.code);
    return b;
}

bool same_summary(const LineSummary& a, const LineSummary& b) {
    return a.max_angle_deg == b.max_angle_deg && a.rms_angle_deg == b.rms_angle_deg && a.max_err_lsb == b.max_err_lsb &&
           a.max_err_shade8_lsb == b.max_err_shade8_lsb && a.max_norm_err == b.max_norm_err &&
           a.first_pixel_over_threshold == b.first_pixel_over_threshold && a.overflow_count == b.overflow_count &&
           a.pixels == b.pixels;
}

long long normals_of(const std::vector<LinePoint>& lines, std::size_t points) {
    long long n = 0;
    for (const auto& l : lines) n += l.pixels * static_cast<long long>(points);
    return n;
}
}  // namespace

int main(int argc, char** argv) {
    const double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
    if (!(seconds > 0)) {
        std::fprintf(stderr, "usage: sweep_bench [seconds per case > 0]\n");
        return 2;
    }
    const SweepGrid grid = patent_grid();
    const auto lines = make_lines(grid);
    const auto points = make_form_points(grid);
    const long long per_pass = normals_of(lines, points.size());
    SweepOptions one_thread;

    // Both paths must give the same metrics: a benchmark of a wrong engine would be worthless.
    const auto results = run_sweep(lines, points, one_thread);
    int disagreements = 0;
    for (std::size_t p = 0; p < points.size(); ++p)
        for (std::size_t l = 0; l < lines.size(); ++l) {
            const BaselineSummary b = baseline_point(lines[l], points[p]);
            const LineSummary& s = results[p * lines.size() + l].summary;
            const double rms = std::sqrt(b.sum_angle2 / static_cast<double>(lines[l].pixels));
            if (b.max_lsb != s.max_err_lsb || std::fabs(b.max_angle_deg - s.max_angle_deg) > 1e-12 * b.max_angle_deg ||
                std::fabs(rms - s.rms_angle_deg) > 1e-12 * rms)
                ++disagreements;
        }
    std::printf("grid: %zu lines of 256 pixels x %zu patent configurations; metric disagreements: %d\n", lines.size(),
                points.size(), disagreements);

    SweepOptions scalar_engine;
    scalar_engine.lane_engine = false;
    const auto scalar_results = run_sweep(lines, points, scalar_engine);
    for (std::size_t k = 0; k < results.size(); ++k)
        if (!same_summary(results[k].summary, scalar_results[k].summary)) ++disagreements;
    const LaneIsa isa = best_lane_isa();
    std::printf("lane engine (%s) against the scalar engine: %s\n",
                isa == LaneIsa::avx512 ? "AVX-512"
                : isa == LaneIsa::avx2 ? "AVX2"
                                       : "SSE2",
                disagreements == 0 ? "every summary equal" : "DIFFERENT");

    const Rate engine = normals_per_second(seconds, [&] {
        run_sweep(lines, points, one_thread);
        return per_pass;
    });
    const Rate scalar = normals_per_second(seconds, [&] {
        run_sweep(lines, points, scalar_engine);
        return per_pass;
    });
    const Rate baseline = normals_per_second(seconds, [&] {
        double sink = 0;
        for (const auto& point : points)
            for (const auto& line : lines) sink += baseline_point(line, point).sum_angle2;
        return sink >= 0 ? per_pass : 0;
    });
    std::printf(
        "patent, 1 thread: sweep engine %.3g normals/s (lanes; %.3g per CPU s), %.3g (one point at a time; %.3g "
        "per CPU s; lanes %.2fx), baseline (reference API) %.3g normals/s, ratio %.1f\n",
        engine.wall, engine.cpu, scalar.wall, scalar.cpu, engine.cpu / scalar.cpu, baseline.wall,
        engine.wall / baseline.wall);

    SweepGrid accurate = patent_grid();
    accurate.widths = {26, 27, 28, 29};
    accurate.cos_widths = {26, 27, 28, 29};
    const auto accurate_points = make_form_points(accurate);
    const Rate accurate_rate = normals_per_second(seconds, [&] {
        run_sweep(lines, accurate_points, one_thread);
        return normals_of(lines, accurate_points.size());
    });
    const Rate accurate_scalar = normals_per_second(seconds, [&] {
        run_sweep(lines, accurate_points, scalar_engine);
        return normals_of(lines, accurate_points.size());
    });
    std::printf(
        "patent, 1 thread, accurate configurations only (W, C 26..29, errors < 0.6 degrees): %.3g normals/s "
        "(lanes; %.3g per CPU s), %.3g (one point at a time; %.3g per CPU s; lanes %.2fx)\n",
        accurate_rate.wall, accurate_rate.cpu, accurate_scalar.wall, accurate_scalar.cpu,
        accurate_rate.cpu / accurate_scalar.cpu);

    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    SweepOptions all_cores;
    all_cores.threads = cores;
    const Rate parallel = normals_per_second(seconds, [&] {
        run_sweep(lines, points, all_cores);
        return per_pass;
    });
    std::printf("patent, %d threads: %.3g normals/s (%.3g per core; %.3g per CPU s)\n", cores, parallel.wall,
                parallel.wall / cores, parallel.cpu);

    // Every line new (random pairs, one configuration each): the ideal slerp is not amortised.
    SweepGrid cold = patent_grid();
    cold.widths = {16};
    cold.cos_widths = {16};
    cold.roundings = {ref::Rounding::truncate};
    cold.carry_ins = {1};
    cold.random_pairs = 512;
    const auto cold_lines = make_lines(cold);
    const auto cold_points = make_form_points(cold);
    const Rate cold_rate = normals_per_second(seconds, [&] {
        run_sweep(cold_lines, cold_points, one_thread);
        return normals_of(cold_lines, cold_points.size());
    });
    std::printf(
        "patent, 1 thread, one configuration per line (slerp table not shared): %.3g normals/s (%.3g per CPU s)\n",
        cold_rate.wall, cold_rate.cpu);

    for (const char* name : {"reinsch", "restart:16", "lyon", "deering:256", "linear-renorm", "slerp"}) {
        SweepGrid g = patent_grid();
        g.forms = parse_forms(name);
        const auto form_points = make_form_points(g);
        const Rate rate = normals_per_second(seconds / 2, [&] {
            run_sweep(lines, form_points, one_thread);
            return normals_of(lines, form_points.size());
        });
        std::printf("%s, 1 thread: %.3g normals/s (%.3g per CPU s)\n", name, rate.wall, rate.cpu);
    }
    return disagreements == 0 ? 0 : 1;
}
