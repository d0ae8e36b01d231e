// The VCD of a reference run read by independent readers: GTKWave's vcd2fst converts it, and
// the edges tools/vcd/edges.py (the vcdvcd package) extracts from it match the checkers' record.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <normgen/ref/line_setup.hpp>
#include "sim/testbench.hpp"

namespace normgen::tb {
namespace {

std::string read_file(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// The integers of the JSON array under "key" inside the object under "parent" (edges.py's flat layout).
std::vector<long long> json_array(const std::string& json, const std::string& parent, const std::string& key) {
    const auto at = json.find("\"" + parent + "\"");
    EXPECT_NE(at, std::string::npos) << parent;
    std::smatch m;
    const std::string rest = json.substr(at);
    EXPECT_TRUE(std::regex_search(rest, m, std::regex("\"" + key + "\": \\[([^\\]]*)\\]"))) << key;
    std::vector<long long> out;
    const std::string items = m[1];
    const std::regex integer("-?[0-9]+");
    for (std::sregex_iterator i(items.begin(), items.end(), integer), end; i != end; ++i)
        out.push_back(std::stoll(i->str()));
    return out;
}

std::vector<long long> in_ps(const std::vector<sc_core::sc_time>& times) {
    std::vector<long long> out;
    for (const auto& t : times) out.push_back(static_cast<long long>(t.value()));  // resolution 1 ps
    return out;
}

TEST(VcdReaders, EdgesFromTheVcdMatchTheCheckerRecord) {
    const std::string vcd = "vcd_edges_test.vcd", json = "vcd_edges_test.json", fst = "vcd_edges_test.fst";
    TestbenchOptions options;
    options.vcd_path = vcd;
    options.timing_checks = TimingLimits::for_zero_delay();
    auto bench = std::make_unique<Testbench>("tb", options);
    const auto setup = ref::setup_line({0.6, 0.0, 0.8}, {0.0, 0.6, 0.8}, 6, options.config);
    const LineJob job{setup, options.config.variant.strobes_per_line(6)};
    bench->add_line(job);
    bench->add_line(job);  // back to back: two 35 pulses
    ASSERT_EQ(bench->run().errors, 0);
    const TimingRecord record = bench->timing_checker()->record();
    const long long monitor_strobes =
        bench->checker().figures().strobes_per_line.at(0) + bench->checker().figures().strobes_per_line.at(1);
    bench.reset();  // closes the VCD

    ASSERT_EQ(std::system(("vcd2fst " + vcd + " " + fst + " > /dev/null").c_str()), 0);
    EXPECT_GT(read_file(fst).size(), 0u);

    const std::string command =
        std::string(NORMGEN_PYTHON) + " " + NORMGEN_TOOLS_DIR + "/vcd/edges.py " + vcd + " --out " + json;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::string text = read_file(json);
    const auto strobes = json_array(text, "strobes", "rise_ps");
    EXPECT_EQ(strobes, in_ps(record.strobe_rises));
    EXPECT_EQ(static_cast<long long>(strobes.size()), monitor_strobes);
    EXPECT_EQ(static_cast<long long>(strobes.size()), 2 * job.expected_strobes);
    EXPECT_EQ(json_array(text, "busy", "rise_ps"), in_ps(record.busy_rises));
    EXPECT_EQ(json_array(text, "busy", "fall_ps"), in_ps(record.busy_falls));
    EXPECT_EQ(record.busy_falls.size(), 2u);
}

}  // namespace
}  // namespace normgen::tb
