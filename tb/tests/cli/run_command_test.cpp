// `normgen run`, `ref` and `netlist` as a user calls them: exit codes, report, CSV contract, VCD.
#include <gtest/gtest.h>

#include <glob.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;

TEST(RunCommand, CorrectedLinePassesAndReportsEveryNormal) {
    const auto r = run_normgen("run --na 0,0,1 --nb 1,0,0 --pixels 10 --width 16 --cos-width 16 --rounding truncate");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("result: PASS (0 error(s))"), std::string::npos);
    EXPECT_NE(r.out.find("strobes per line 8 "), std::string::npos);
    EXPECT_NE(r.out.find("0 mismatches"), std::string::npos);
    // t = 2 of the worked example in docs/number-formats.md (n = 10 here: phi = 10 degrees)
    EXPECT_NE(r.out.find("    9 "), std::string::npos);
}

TEST(RunCommand, PatentVariantFailsWithTheCheckersFindings) {
    const auto r = run_normgen("run --variant patent --pixels 8 --rows 0");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.out.find("result: FAIL"), std::string::npos);
    // The checkers' findings go to stderr, one line each, without SystemC's source location.
    EXPECT_NE(r.err.find("Error: normgen/handshake: busy-through-reset"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("stuck-busy"), std::string::npos);
    EXPECT_EQ(r.err.find("In file:"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("stuck-busy"), std::string::npos) << "findings are not mixed into the report";
    EXPECT_NE(r.out.find("note: OP3"), std::string::npos);
}

TEST(RunCommand, BadInputIsExitTwoWithTheOptionNamed) {
    for (const char* args : {"run --width 99", "run --pixels 2", "run --na 0,0,0", "run --variant nope",
                             "run --clock-ns -5", "run --bogus", "run --width", "ref --nb 1,2"}) {
        const auto r = run_normgen(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_NE(r.err.find("error:"), std::string::npos) << args << ": " << r.err;
    }
}

TEST(RunCommand, CsvHasTheContractedHeaderAndOneRowPerPixel) {
    const std::string csv = temp_path("line.csv");
    const auto r = run_normgen("run --pixels 12 --rows 0 --csv " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(read_file(csv));
    std::string line, columns;
    std::vector<std::string> keys;
    int rows = 0;
    while (std::getline(in, line)) {
        if (line.rfind("# ", 0) == 0 && line.find('=') != std::string::npos)
            keys.push_back(line.substr(2, line.find('=') - 2));
        else if (line[0] != '#' && columns.empty()) columns = line;
        else if (line[0] != '#') ++rows;
    }
    for (const char* key : {"width", "frac_bits", "cos_width", "cos_frac_bits", "cos_code", "counter", "variant",
                            "rounding", "carry_in", "model", "pixels"})
        EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
    EXPECT_EQ(columns.rfind("t,x_code,y_code,z_code,x,y,z,", 0), 0u) << columns;
    EXPECT_EQ(rows, 12);
    glob_t left{};  // no temporary (CSV.partial-XXXXXX) beside it
    EXPECT_EQ(glob((csv + ".partial*").c_str(), 0, nullptr, &left), GLOB_NOMATCH);
    globfree(&left);
}

TEST(RunCommand, VcdHasPatentScopesAndPs) {
    const std::string vcd = temp_path("line.vcd");
    ASSERT_EQ(run_normgen("run --pixels 5 --rows 0 --vcd " + vcd).exit_code, 0);
    const std::string text = read_file(vcd);
    EXPECT_NE(text.find("1 ps"), std::string::npos);
    for (const char* name : {"pin_34_valid", "pin_35_busy", "net_36", "net_37", "$scope module control_unit_15",
                             "$scope module register_46", "$scope module multiplier_10", "$scope module counter_14"})
        EXPECT_NE(text.find(name), std::string::npos) << name;
}

TEST(NetlistCommand, PrintsOnePortSignalPairPerLeafPort) {
    const auto r = run_normgen("netlist");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 119);
    EXPECT_NE(r.out.find("tb.device.control_unit_15.inverter_43.out tb.device.net_36\n"), std::string::npos);
}

TEST(RefCommand, TinyAndHugeVectorsAreNormalisedNotRejected) {
    // Their squares under- or overflow; normgen scales by a power of two before normalising.
    const auto unit = run_normgen("ref --rows 0 --na 0.5,0.5,0.5 --nb 1,0,0");
    ASSERT_EQ(unit.exit_code, 0) << unit.err;
    for (const std::string na : {"1e-200,1e-200,1e-200", "1e308,1e308,1e308", "4.9e-324,4.9e-324,4.9e-324"}) {
        const auto r = run_normgen("ref --rows 0 --na " + na + " --nb 1,0,0");
        EXPECT_EQ(r.exit_code, 0) << na << ": " << r.err;
        EXPECT_EQ(r.out, unit.out) << na << ": the same line as any other vector of that direction";
    }
}
