// normgen.sweep: `normgen sweep`'s grid options read by the command's own reader (tb/app/sweep/grid_options.cpp),
// the sweep with the GIL released (progress and Ctrl-C through the engine's progress hook), the
// summary CSV text its writer makes.
#include <sstream>
#include <utility>

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "app/python/options.hpp"
#include "app/common/threads.hpp"
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/sweep_csv.hpp>
#include <normgen/explore/sweep_shard.hpp>
#include "app/common/device_request.hpp"
#include "app/sweep/grid_options.hpp"

namespace py = pybind11;

namespace normgen::python {

namespace {
using ProgressHook =
    std::function<void(long long points_done, long long points_total, long long normals_done, double seconds)>;

// The sweep's per-pixel rows are held in memory: at most this many (as `normgen sweep --per-pixel-csv`;
// here the keyword per_pixel).
constexpr long long max_per_pixel_rows = 5000000;

// The summary CSV, and with `per_pixel` the per-pixel CSV (else empty), as text.
std::pair<std::string, std::string> sweep_of(const tb::SweepOptions& o, const std::string& command, bool per_pixel,
                                             const ProgressHook& progress) {
    const int setup_guard_bits = tb::setup_guard_bits(o.setup);
    const explore::SweepGrid grid = tb::sweep_grid_of(o);
    explore::SweepOptions options;
    options.threads = tb::sweep_threads(o);
    const explore::Shard shard = tb::sweep_shard_of(o);
    options.threshold_shade8 = grid.threshold_shade8;
    options.setup_guard_bits = setup_guard_bits;
    options.trace_pixels = per_pixel;
    options.progress_interval_s = 0.2;  // Ctrl-C is seen within this
    options.progress = [&progress](const explore::SweepProgress& p) {
        check_interrupt();
        if (progress) {
            py::gil_scoped_acquire gil;
            progress(p.points_done, p.points_total, p.normals_done, p.seconds);
        }
    };
    std::ostringstream csv, pixel_csv;
    {
        py::gil_scoped_release unlocked;
        const auto points = explore::make_form_points(grid);  // every limit from the grid's counts first
        const explore::ShardPlan plan = explore::plan_shard(grid, points, shard);
        if (per_pixel) {  // tb::sweep_session's limit
            long double rows = 0;
            for (const long long n : grid.pixels)
                rows += static_cast<long double>(n) * static_cast<long double>(plan.grid_points / grid.pixels.size());
            if (rows > max_per_pixel_rows)
                throw InputError("--per-pixel: the grid has " + std::to_string(static_cast<long long>(rows)) +
                                 " pixel rows, more than " + std::to_string(max_per_pixel_rows) + ": narrow the grid");
        }
        const auto lines = explore::make_lines(grid);
        const auto results = explore::run_sweep_range(lines, points, plan.range, options);
        std::ostringstream threshold;
        threshold << grid.threshold_shade8;
        explore::HeaderKeys keys = {{"command", command},
                                    {"threshold_shade8_lsb", threshold.str()},
                                    {"shade8_lsb", "255*|N-ideal| (worst case of N.L over unit L)"}};
        if (setup_guard_bits != ref::setup_exact) {
            keys.push_back({"setup", "device"});
            keys.push_back({"setup_guard_bits", setup_guard_bits == ref::setup_auto_guard_bits
                                                    ? std::string("auto")
                                                    : std::to_string(setup_guard_bits)});
        }
        explore::write_summary_csv(csv, lines, points, results, keys, plan.range.begin);
        if (per_pixel) explore::write_per_pixel_csv(pixel_csv, lines, points, results, keys, plan.range.begin);
    }
    return {csv.str(), pixel_csv.str()};
}

std::pair<std::string, std::string> sweep(const py::dict& given, const std::string& command, bool per_pixel,
                                          const ProgressHook& progress) {
    tb::SweepOptions o;
    cli::Command c("normgen sweep", "");
    cli::add_sweep_options(c, o);
    c.parse(command_line_of(given));
    return c.telling([&] { return sweep_of(o, command, per_pixel, progress); });
}
}  // namespace

void bind_sweep(py::module_& m) {
    m.def("_sweep", &sweep, py::arg("options"), py::arg("command"), py::arg("per_pixel"),
          py::arg("progress") = ProgressHook(),
          "`normgen sweep`'s summary CSV and per-pixel CSV (with per_pixel) as text.");
}

}  // namespace normgen::python
