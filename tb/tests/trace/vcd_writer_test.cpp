// normgen's VCD writer against SystemC's own: both trace the same objects in one simulation, and
// the two files must be equal byte for byte after the $date block (but for the decimal copies,
// checked on their own). Its own errors are checked too.
#include <gtest/gtest.h>

#include <systemc>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <normgen/pin/device_trace.hpp>
#include <normgen/ref/input_error.hpp>
#include "tests/support/pin_harness.hpp"
#include "trace/decimal_copy.hpp"
#include "trace/vcd_writer.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::sc_time;

namespace {

// The file without its first three lines ($date, the date, $end): the date differs.
std::string without_date(const std::string& path) {
    std::ifstream in(path);
    std::string line, rest;
    for (int i = 0; std::getline(in, line); ++i)
        if (i >= 3) rest += line + '\n';
    return rest;
}

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "normgen_vcd_writer_" + name; }

// Values a VCD must spell: zero, ones, negatives, the extremes of each width, values that do not
// fit their width (SystemC writes x), and a value held over several steps (no line).
struct Values : sc_core::sc_module {
    sc_core::sc_signal<bool> bit{"bit"};
    sc_core::sc_signal<long> bus_1{"bus_1"}, bus_5{"bus_5"}, bus_24{"bus_24"}, bus_64{"bus_64"};
    sc_core::sc_signal<unsigned long> count_1{"count_1"}, count_16{"count_16"}, count_64{"count_64"};

    explicit Values(sc_core::sc_module_name name) : sc_module(name) {
        sc_core::sc_spawn_options options;
        sc_core::sc_spawn([this] { drive(); }, "drive", &options);
    }

    void drive() {
        const long signed_values[] = {0,
                                      1,
                                      -1,
                                      15,
                                      -16,
                                      16,
                                      -17,
                                      0x7fffff,
                                      -0x800000,
                                      0x800000,
                                      5,
                                      5,
                                      0,
                                      std::numeric_limits<long>::max(),
                                      std::numeric_limits<long>::min()};
        const unsigned long unsigned_values[] = {0, 1, 2, 0xffff, 0x10000, 7, 7, ~0ul, 0};
        for (int step = 0; step < 40; ++step) {
            const long s = signed_values[step % std::size(signed_values)];
            const unsigned long u = unsigned_values[step % std::size(unsigned_values)];
            bit.write(step % 3 == 0);
            bus_1.write(s);
            bus_5.write(s);
            bus_24.write(s);
            bus_64.write(s);
            count_1.write(u);
            count_16.write(u);
            count_64.write(u);
            sc_core::wait(sc_time(step % 4 == 0 ? 0.5 : 1, SC_NS));  // 0.5 ns: a sub-unit time step
        }
    }
};

void trace_values(sc_core::sc_trace_file* f, const Values& v) {
    sc_core::sc_trace(f, v.bit.read(), "top.bit");
    sc_core::sc_trace(f, v.bus_1.read(), "top.buses.bus_1", 1);
    sc_core::sc_trace(f, v.bus_5.read(), "top.buses.bus_5", 5);
    sc_core::sc_trace(f, v.bus_24.read(), "top.buses.bus[24]", 24);
    sc_core::sc_trace(f, v.bus_64.read(), "bus_64", 64);
    sc_core::sc_trace(f, v.count_1.read(), "top.counts.count_1", 1);
    sc_core::sc_trace(f, v.count_16.read(), "top.a_counts.count_16", 16);
    sc_core::sc_trace(f, v.count_64.read(), "top.counts.count_64", 64);
}

TEST(VcdWriter, WritesTheFileSystemCsTracerWrites) {
    Values values("values");
    const std::string ours = temp_path("values_ours.vcd"), theirs = temp_path("values_systemc");
    std::ofstream file(ours);
    trace::VcdWriter writer(file);
    writer.set_time_unit(1, sc_core::SC_NS);
    sc_core::sc_trace_file* systemc = sc_core::sc_create_vcd_trace_file(theirs.c_str());
    sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);  // its sub-unit warning
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    systemc->set_time_unit(1, sc_core::SC_NS);
    trace_values(&writer, values);
    trace_values(systemc, values);
    sc_core::sc_start(sc_time(100, SC_NS));
    writer.close();
    file.close();
    sc_core::sc_close_vcd_trace_file(systemc);
    const std::string expected = without_date(theirs + ".vcd");
    EXPECT_GT(expected.size(), 1000u);
    EXPECT_NE(expected.find("bx "), std::string::npos);  // the set includes values that do not fit
    EXPECT_EQ(without_date(ours), expected);
}

TEST(VcdWriter, WritesTheTestbenchVcdSystemCsTracerWrites) {
    const DeviceConfig config = DeviceConfig::preset("corrected");
    tb::TestbenchOptions options;
    options.config = config;
    options.vcd_path = temp_path("bench_ours.vcd");
    options.vcd_decimal_copies = false;  // SystemC's tracer has none (their format: the test above)
    const std::string theirs = temp_path("bench_systemc");
    tb::Testbench bench("tb", options);
    sc_core::sc_trace_file* systemc = sc_core::sc_create_vcd_trace_file(theirs.c_str());
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    systemc->set_time_unit(1, sc_core::SC_PS);
    pin::trace_device(systemc, bench.device(), bench.pins());
    bench.add_line(test::line_job(config, {0, 0, 1}, {0.6, 0, -0.8}, 24));
    bench.add_line(test::line_job(config, {0.3, 0.4, 0.866}, {1, 0, 0}, 9));
    const tb::RunResult result = bench.run();
    sc_core::sc_close_vcd_trace_file(systemc);
    EXPECT_EQ(result.errors, 0);
    const std::string expected = without_date(theirs + ".vcd");
    EXPECT_GT(expected.size(), 10000u);
    EXPECT_EQ(without_date(options.vcd_path), expected);
}

TEST(VcdWriter, TheTestbenchSaysWhenItsVcdCannotBeOpened) {
    tb::TestbenchOptions options;
    options.config = DeviceConfig::preset("corrected");
    options.vcd_path = temp_path("no_such_dir/x.vcd");
    EXPECT_THROW(tb::Testbench("tb", options), InputError);
}

TEST(VcdWriter, TheTestbenchSaysWhenItsVcdCannotBeWritten) {
    const DeviceConfig config = DeviceConfig::preset("corrected");
    tb::TestbenchOptions options;
    options.config = config;
    options.vcd_path = temp_path("full.vcd");  // a name for /dev/full: every write fails with ENOSPC
    std::remove(options.vcd_path.c_str());
    ASSERT_EQ(symlink("/dev/full", options.vcd_path.c_str()), 0);
    tb::Testbench bench("tb", options);
    bench.add_line(test::line_job(config, {0, 0, 1}, {1, 0, 0}, 8));
    EXPECT_THROW(bench.run(), InputError);
}

// The file's time blocks: identifier -> value text, per "#T" block and the $dumpvars block.
std::vector<std::map<std::string, std::string>> value_blocks(const std::string& text) {
    std::vector<std::map<std::string, std::string>> blocks;
    std::istringstream in(text.substr(text.find("$dumpvars")));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '$') {
            if (line == "$dumpvars") blocks.emplace_back();
            continue;
        }
        if (line[0] == '#') {
            blocks.emplace_back();
        } else if (line[0] == 'b' || line[0] == 'r') {
            const std::size_t space = line.find(' ');
            blocks.back()[line.substr(space + 1)] = line.substr(0, space);
        } else {
            blocks.back()[line.substr(1)] = line.substr(0, 1);
        }
    }
    return blocks;
}

TEST(VcdWriter, DecimalCopiesBesideTheBusesLeaveTheRestAsSystemCWritesIt) {
    Values values("values");
    const std::string ours = temp_path("copies_ours.vcd"), theirs = temp_path("copies_systemc");
    std::ofstream file(ours);
    trace::VcdWriter writer(file);
    writer.set_time_unit(1, sc_core::SC_NS);
    sc_core::sc_trace_file* systemc = sc_core::sc_create_vcd_trace_file(theirs.c_str());
    sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    systemc->set_time_unit(1, sc_core::SC_NS);
    trace_values(&writer, values);
    trace_values(systemc, values);
    writer.add_decimal_copies(
        [](const std::string& name) { return name == "top.buses.bus_5"     ? 3
                                             : name == "top.buses.bus[24]" ? 22
                                                                           : 0; },
        "_decimal");
    sc_core::sc_start(sc_time(100, SC_NS));
    writer.close();
    file.close();
    sc_core::sc_close_vcd_trace_file(systemc);

    // The copies are traces 8 and 9 (aaaai, aaaaj) of buses 2 and 3 (aaaac, aaaad): real variables.
    const std::string text = without_date(ours);
    EXPECT_NE(text.find("$var real    1  aaaai  bus_5_decimal       $end\n"), std::string::npos);
    EXPECT_NE(text.find("$var real    1  aaaaj  bus(24)_decimal       $end\n"), std::string::npos);
    // Without their lines the file is SystemC's, byte for byte.
    std::istringstream in(text);
    std::string line, rest;
    while (std::getline(in, line))
        if (line.find(" aaaai") == std::string::npos && line.find(" aaaaj") == std::string::npos) rest += line + '\n';
    EXPECT_EQ(rest, without_date(theirs + ".vcd"));
    // A copy changes with its bus, nan where the bus shows x.
    int copies = 0, nans = 0;
    for (const auto& block : value_blocks(text)) {
        for (const auto& [bus, copy, bits, fraction] :
             {std::tuple{"aaaac", "aaaai", 5, 3}, std::tuple{"aaaad", "aaaaj", 24, 22}}) {
            ASSERT_EQ(block.count(bus), block.count(copy));
            if (!block.count(bus)) continue;
            const std::string code = block.at(bus).substr(1);
            std::string expected = "rnan";
            if (code != "x") {
                long value = std::stol(code, nullptr, 2);
                if (code.size() == static_cast<std::size_t>(bits) && code[0] == '1') value -= 1l << bits;
                expected = "r" + trace::decimal_text(value, fraction);
            }
            EXPECT_EQ(block.at(copy), expected);
            ++copies;
            nans += expected == "rnan";
        }
    }
    EXPECT_GT(copies, 40);
    EXPECT_GT(nans, 2);
}

TEST(DecimalCopy, TheFewestDecimalsThatTellAdjacentCodesApart) {
    for (int f = 1; f <= 63; ++f) {
        const int d = trace::decimal_digits(f);
        EXPECT_LT(std::pow(10.0L, -d), std::pow(2.0L, -f)) << f;
        EXPECT_GE(std::pow(10.0L, 1 - d), std::pow(2.0L, -f)) << f;
    }
    EXPECT_EQ(trace::decimal_digits(0), 0);
    EXPECT_EQ(trace::decimal_digits(18), 6);  // W = 20
    EXPECT_EQ(trace::decimal_digits(22), 7);  // W = 24
    EXPECT_EQ(trace::decimal_digits(46), 14);  // W = 48
}

TEST(DecimalCopy, TextIsTheCodeRoundedAndReadsBackToIt) {
    EXPECT_EQ(trace::decimal_text(1643781, 22), "0.3919079");  // 0.39190793037414551
    EXPECT_EQ(trace::decimal_text(2516582, 22), "0.5999999");  // 0.59999990463256836
    EXPECT_EQ(trace::decimal_text(-2516582, 22), "-0.5999999");
    EXPECT_EQ(trace::decimal_text(1 << 21, 22), "0.5");
    EXPECT_EQ(trace::decimal_text(-(1 << 22), 22), "-1");
    EXPECT_EQ(trace::decimal_text(0, 22), "0");
    EXPECT_EQ(trace::decimal_text(1, 22), "0.0000002");  // 2.38e-7
    EXPECT_EQ(trace::decimal_text(5 << 22, 22), "5");
    EXPECT_EQ(trace::decimal_text(10 << 22, 22), "10");
    EXPECT_EQ(trace::decimal_text(1, 2), "0.3");  // 0.25: the one half-way case, away from zero
    EXPECT_EQ(trace::decimal_text(-1, 2), "-0.3");
    EXPECT_EQ(trace::decimal_text(3, 0), "3");
    // Every width: random codes and the extremes read back to themselves, and neighbours differ.
    std::mt19937_64 random(18419);
    for (int f = 1; f <= 46; ++f) {
        const long limit = 1l << (f + 1);  // a normal's range, [-2, 2)
        std::vector<long> codes{-limit, -limit + 1, -1, 0, 1, limit - 2, limit - 1};
        for (int i = 0; i < 200; ++i) codes.push_back(static_cast<long>(random() % (2 * limit)) - limit);
        for (long code : codes) {
            const std::string text = trace::decimal_text(code, f);
            EXPECT_EQ(std::lround(std::strtold(text.c_str(), nullptr) * std::pow(2.0L, f)), code) << f << ' ' << text;
            EXPECT_NE(text, trace::decimal_text(code + 1, f)) << f;
        }
    }
}

TEST(VcdWriter, WritesNothingAfterClose) {
    sc_core::sc_signal<long> bus("bus");
    std::ostringstream out;
    trace::VcdWriter writer(out);
    sc_core::sc_trace(&writer, bus.read(), "bus", 24);
    sc_core::sc_start(sc_time(1, SC_NS));
    writer.close();
    const std::string closed = out.str();
    EXPECT_NE(closed.find("$dumpvars"), std::string::npos);
    bus.write(5);
    sc_core::sc_start(sc_time(1, SC_NS));
    EXPECT_EQ(out.str(), closed);
}

TEST(VcdWriter, ATypeItDoesNotTraceIsAnError) {
    const int value = 0;
    std::ostringstream out;
    trace::VcdWriter writer(out);
    EXPECT_THROW(sc_core::sc_trace(&writer, value, "value", 8), sc_core::sc_report);
    EXPECT_THROW(sc_core::sc_trace(&writer, 0L, "wide", 65), sc_core::sc_report);
}

}  // namespace
