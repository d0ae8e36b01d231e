// Every command's help against the code: each range and default the help shows for an option is
// the constant the code checks and falls back to (docs/architecture.md), so the help cannot drift
// from the checks.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/widths_query.hpp>
#include <normgen/ref/device_config.hpp>
#include <normgen/ref/fixed_point.hpp>
#include "app/render/options.hpp"
#include "tests/cli/run_binary.hpp"

namespace {
using normgen::test::run_normgen;

std::string text(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string range(long long min, long long max) { return std::to_string(min) + ".." + std::to_string(max); }

// The help line of `option` in `command --help`.
std::string help_line(const std::string& command, const std::string& option) {
    const auto r = run_normgen(command + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("  " + option + " ", 0) == 0) return line;
    ADD_FAILURE() << command << " --help shows no " << option;
    return "";
}

// "(default 24)" or "(default 24, as run)": the default, not the start of a longer number.
bool shows_default(const std::string& line, const std::string& fallback) {
    const std::string key = "(default " + fallback;
    const std::size_t at = line.find(key);
    return at != std::string::npos && at + key.size() < line.size() &&
           std::string("),;").find(line[at + key.size()]) != std::string::npos;
}

struct Shown {
    std::string command, option, range, fallback;  // fallback empty: the help shows none to check
};

std::vector<Shown> shown() {
    const normgen::DeviceConfig device;
    const std::string widths = range(normgen::ref::min_width, normgen::ref::max_width);
    std::vector<Shown> s;
    for (const char* command : {"run", "ref", "compare", "netlist", "verilog"}) {
        s.push_back({command, "--width", widths, std::to_string(device.arith.width)});
        s.push_back({command, "--cos-width", widths, std::to_string(device.arith.cos_width)});
        s.push_back({command, "--counter-width",
                     range(normgen::ref::min_counter_width, normgen::ref::max_counter_width),
                     std::to_string(device.counter_width)});
    }
    namespace explore = normgen::explore;
    s.push_back({"sweep", "--widths", widths, std::to_string(device.arith.width)});
    s.push_back({"sweep", "--cos-widths", widths, std::to_string(device.arith.cos_width)});
    s.push_back({"sweep", "--pixels", range(3, explore::max_sweep_pixels), ""});
    s.push_back({"sweep", "--psi-deg", "0.." + text(explore::max_psi_deg), ""});
    s.push_back({"sweep", "--random-pairs", range(1, explore::max_random_pairs), ""});
    s.push_back({"widths", "--pixels", range(3, explore::max_widths_pixels), ""});
    s.push_back({"widths", "--psi-min-deg", "[0, " + text(explore::max_psi_deg) + "]", "0"});
    s.push_back({"widths", "--psi-max-deg", "[0, " + text(explore::max_psi_deg) + "]", text(explore::max_psi_deg)});
    s.push_back({"render", "--size", range(normgen::tb::min_render_size, normgen::tb::max_render_size), ""});
    s.push_back({"render", "--width", widths, std::to_string(device.arith.width)});
    s.push_back({"render", "--cos-width", widths, std::to_string(device.arith.cos_width)});
    s.push_back({"render", "--model", "up to " + std::to_string(normgen::tb::max_simulated_size), "ref"});
    return s;
}

TEST(HelpConstants, EveryRangeAndDefaultShownIsTheCodesConstant) {
    for (const Shown& s : shown()) {
        const std::string line = help_line(s.command, s.option);
        EXPECT_NE(line.find(" " + s.range), std::string::npos) << s.command << ' ' << s.option << ": " << line;
        if (!s.fallback.empty()) {
            EXPECT_TRUE(shows_default(line, s.fallback)) << s.command << ' ' << s.option << ": " << line;
        }
    }
}

}  // namespace
