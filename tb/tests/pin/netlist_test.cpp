// The elaborated wiring against the netlist transcribed from the patent's description (model/pin/netlist.txt).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "sim/netlist_dump.hpp"
#include "tests/support/pin_harness.hpp"

using namespace normgen;

namespace {
using Netlist = std::map<std::string, std::string>;

std::string expand(std::string text, const std::map<std::string, std::string>& values) {
    for (const auto& [key, value] : values)
        for (std::size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), value);
    return text;
}

Netlist transcribed_netlist() {
    std::ifstream in(NORMGEN_NETLIST_TABLE);
    EXPECT_TRUE(in) << NORMGEN_NETLIST_TABLE;
    const std::map<std::string, std::string> slices[3] = {{{"{s}", "x"},
                                                           {"{A}", "1"},
                                                           {"{M}", "2"},
                                                           {"{P}", "3"},
                                                           {"{C}", "4"},
                                                           {"{N0}", "pin_16_x_n0"},
                                                           {"{N1}", "pin_17_x_n1"},
                                                           {"{OUT}", "pin_24_x"}},
                                                          {{"{s}", "y"},
                                                           {"{A}", "5"},
                                                           {"{M}", "6"},
                                                           {"{P}", "7"},
                                                           {"{C}", "8"},
                                                           {"{N0}", "pin_18_y_n0"},
                                                           {"{N1}", "pin_19_y_n1"},
                                                           {"{OUT}", "pin_25_y"}},
                                                          {{"{s}", "z"},
                                                           {"{A}", "9"},
                                                           {"{M}", "10"},
                                                           {"{P}", "11"},
                                                           {"{C}", "12"},
                                                           {"{N0}", "pin_20_z_n0"},
                                                           {"{N1}", "pin_21_z_n1"},
                                                           {"{OUT}", "pin_26_z"}}};
    Netlist netlist;
    bool in_slice = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        if (line == "slice:") {
            in_slice = true;
            continue;
        }
        std::istringstream fields(line);
        std::string port, signal;
        fields >> port >> signal;
        for (int i = 0; i < (in_slice ? 3 : 1); ++i) {
            const std::string p = "tb." + (in_slice ? expand(port, slices[i]) : port);
            const std::string s = "tb." + (in_slice ? expand(signal, slices[i]) : signal);
            EXPECT_TRUE(netlist.emplace(p, s).second) << "port listed twice: " << p;
        }
    }
    return netlist;
}

Netlist elaborated_netlist(const DeviceConfig& config) {
    tb::TestbenchOptions options;
    options.config = config;
    static std::unique_ptr<tb::Testbench> bench;  // lives until exit: SystemC owns the hierarchy
    bench = std::make_unique<tb::Testbench>("tb", options);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    Netlist netlist;
    for (const auto& [port, signal] : tb::netlist_of(bench->device())) netlist[port] = signal;
    return netlist;
}

std::map<std::string, std::pair<std::string, std::string>> differences(const Netlist& want, const Netlist& got) {
    std::map<std::string, std::pair<std::string, std::string>> diff;
    for (const auto& [port, signal] : want) {
        const auto it = got.find(port);
        const std::string actual = it == got.end() ? "(missing)" : it->second;
        if (actual != signal) diff[port] = {signal, actual};
    }
    for (const auto& [port, signal] : got)
        if (!want.count(port)) diff[port] = {"(not in the table)", signal};
    return diff;
}
}  // namespace

TEST(Netlist, CorrectedDeviceMatchesTheTranscribedTable) {
    const Netlist want = transcribed_netlist();
    const auto diff = differences(want, elaborated_netlist(DeviceConfig::preset("corrected")));
    for (const auto& [port, signals] : diff)
        ADD_FAILURE() << port << ": table says " << signals.first << ", model has " << signals.second;
    EXPECT_EQ(want.size(), 29u + 3u * 30u);  // control, counter, register 13; three slices
}

TEST(Netlist, PatentDeviceDiffersOnlyWhereTheTextDoes) {
    const auto diff = differences(transcribed_netlist(), elaborated_netlist(DeviceConfig::preset("patent")));
    const std::map<std::string, std::string> expected = {
        // OP1: carry-in grounded
        {"tb.device.slice_x.adder_1.carry_in", "tb.device.slice_x.ground"},
        {"tb.device.slice_y.adder_5.carry_in", "tb.device.slice_y.ground"},
        {"tb.device.slice_z.adder_9.carry_in", "tb.device.slice_z.ground"},
        // OP3: S inputs grounded
        {"tb.device.control_unit_15.dff_39.s_n", "tb.device.control_unit_15.ground"},
        {"tb.device.control_unit_15.dff_41.s_n", "tb.device.control_unit_15.ground"},
        // OP8: claim 1 wiring of pin 27
        {"tb.device.slice_x.register_4.and_48.in_1", "tb.device.net_short_27_28"},
        {"tb.device.slice_y.register_7.and_45.in_1", "tb.device.net_floating_input"},
        {"tb.device.short_27_28.in_1", "tb.pin_27_write_n0"},
        {"tb.device.short_27_28.in_2", "tb.pin_28_write_n1"},
        {"tb.device.short_27_28.out", "tb.device.net_short_27_28"},
    };
    EXPECT_EQ(diff.size(), expected.size());
    for (const auto& [port, signal] : expected) {
        const auto it = diff.find(port);
        ASSERT_NE(it, diff.end()) << port << " should differ from the corrected table";
        EXPECT_EQ(it->second.second, signal) << port;
    }
}
