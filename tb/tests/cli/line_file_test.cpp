// --lines FILE on run and ref: every line of the file, as one --na/--nb run of each would give.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>

#include "tests/cli/run_binary.hpp"

using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
const char* const two_lines =
    "# a comment row, then two lines\n"
    "0,0,1 1,0,0\n"
    "\n"
    "0.57677,0.577543,0.577737 0.628907,0.521951,0.576232  # near the diagonal\n";

std::string write_lines(const std::string& name, const std::string& text) {
    const std::string path = temp_path(name);
    std::ofstream(path) << text;
    return path;
}

// The "accuracy vs ideal slerp" line of a one-line report.
std::string accuracy_of(const std::string& report) {
    const auto at = report.find("accuracy vs ideal slerp");
    return at == std::string::npos ? "" : report.substr(at, report.find('\n', at) - at);
}

TEST(LineFile, RefComputesEveryLineAsItsOwnRunWould) {
    const auto r = run_normgen("ref --rows 0 --pixels 40 --lines " + write_lines("ref_lines.txt", two_lines));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("lines: 2"), std::string::npos) << r.out;
    const auto first = run_normgen("ref --rows 0 --pixels 40 --na 0,0,1 --nb 1,0,0");
    EXPECT_EQ(accuracy_of(r.out), accuracy_of(first.out));
    // The second line's row of the table carries the max shade and register errors its own run reports.
    const auto second =
        run_normgen("ref --rows 0 --pixels 40 --na 0.57677,0.577543,0.577737 --nb 0.628907,0.521951,0.576232");
    std::smatch own_shade, own_lsb, row;
    const std::string own_accuracy = accuracy_of(second.out);
    ASSERT_TRUE(std::regex_search(own_accuracy, own_shade, std::regex("max ([0-9.e+-]+) shade LSB")));
    ASSERT_TRUE(std::regex_search(own_accuracy, own_lsb, std::regex("register: max ([0-9.]+) LSB")));
    ASSERT_TRUE(std::regex_search(r.out, row, std::regex("\\n  2 +[0-9.e+-]+ +([0-9.e+-]+) +[0-9.e+-]+ +([0-9.]+) ")));
    EXPECT_EQ(row[1], own_shade[1]);
    EXPECT_EQ(row[2], own_lsb[1]);
}

TEST(LineFile, RunPassesEveryLineOnBothModels) {
    const std::string lines = write_lines("run_lines.txt", two_lines);
    for (const char* model : {"pin", "tlm"}) {
        const auto r = run_normgen(std::string("run --rows 0 --pixels 24 --model ") + model + " --lines " + lines);
        ASSERT_EQ(r.exit_code, 0) << model << ": " << r.err << r.out;
        EXPECT_NE(r.out.find("result: PASS"), std::string::npos) << model;
        EXPECT_NE(r.out.find(" 2 line(s), 44 normals"), std::string::npos) << model << ": " << r.out;
    }
}

TEST(LineFile, BadFilesExitTwoWithOneLineNamingTheRow) {
    const std::pair<std::string, std::string> cases[] = {
        {"1,2 3,4,5\n", "row 1"},
        {"0,0,1\n", "row 1: expected 'ax,ay,az bx,by,bz'"},
        {"0,0,1 1,0,0 extra\n", "expected 'ax,ay,az bx,by,bz'"},
        {"# nothing\n", "no line in the file"},
        {"0,0,1 1,0,0\n0,0,0 1,0,0\n", "row 2: N_A is not a non-zero vector"},
        {"0,0,1 0,0,-1\n", "degrees apart"},
    };
    for (const auto& [text, message] : cases)
        for (const char* command : {"ref", "run", "sweep --no-progress"}) {
            const auto r = run_normgen(std::string(command) + " --lines " + write_lines("bad_lines.txt", text));
            EXPECT_EQ(r.exit_code, 2) << command << " " << text;
            EXPECT_NE(r.err.find(message), std::string::npos) << command << ": " << r.err;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        }
    const std::string lines = write_lines("ok_lines.txt", two_lines);
    for (const char* extra : {"--na 1,0,0", "--misuse load-while-busy", "--reset-after 2"}) {
        const auto r = run_normgen(std::string("run --lines ") + lines + " " + extra);
        EXPECT_EQ(r.exit_code, 2) << extra;
        EXPECT_NE(r.err.find("--lines FILE"), std::string::npos) << extra << ": " << r.err;
    }
    EXPECT_EQ(run_normgen("ref --lines /nonexistent/lines.txt").exit_code, 2);
    EXPECT_EQ(run_normgen("run --lines /nonexistent/lines.txt").exit_code, 2);
}
}  // namespace
