// Accuracy in 8-bit shade LSB and degrees: the closing verdict of run and ref against
// --target-shade8, the CSV's err_shade8_lsb column it is computed from, the quiet report lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <vector>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
std::string last_line(const std::string& text) {
    const std::size_t end = text.find_last_not_of('\n');
    const std::size_t begin = text.rfind('\n', end);
    return text.substr(begin == std::string::npos ? 0 : begin + 1,
                       end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

struct Worst {
    double shade8 = -1;
    long long t = -1;
};

// The worst in-line strobed row of a line CSV, by its err_shade8_lsb column; every row's value
// checked against 255 |decoded - ideal| from its x, y, z and ideal columns.
Worst worst_of_csv(const std::string& path) {
    std::istringstream in(read_file(path));
    Worst worst;
    bool header = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        if (!header) {
            EXPECT_EQ(split(line).back(), "err_shade8_lsb");
            header = true;
            continue;
        }
        const auto c = split(line);
        const double dx = std::stod(c[4]) - std::stod(c[7]), dy = std::stod(c[5]) - std::stod(c[8]),
                     dz = std::stod(c[6]) - std::stod(c[9]);
        const double shade8 = std::stod(c[16]);
        EXPECT_NEAR(shade8, 255 * std::sqrt(dx * dx + dy * dy + dz * dz), 1e-9) << line;
        const long long t = std::stoll(c[0]);
        if (t >= 2 && c[14] == "1" && shade8 > worst.shade8) worst = {shade8, t};
    }
    return worst;
}
}  // namespace

TEST(Verdict, RefSaysSixteenBitsMissTheTargetAndWhere) {
    const std::string csv = temp_path("verdict_ref.csv");
    const auto r = run_normgen("ref --pixels 256 --width 16 --cos-width 16 --rows 0 --csv " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.err;  // the verdict does not change the exit code
    const std::string verdict = last_line(r.out);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(verdict, m,
                                  std::regex("^verdict: worst ([0-9.e+]+) shade LSB at t = ([0-9]+) "
                                             "\\(worst angle ([0-9.]+) deg\\): above the 0.5 target")))
        << verdict;
    const Worst worst = worst_of_csv(csv);
    EXPECT_EQ(std::stoll(m[2]), worst.t);
    EXPECT_NEAR(std::stod(m[1]), worst.shade8, worst.shade8 * 5e-3);  // printed to 3 digits
    EXPECT_NEAR(std::stod(m[3]), 36.8, 0.05);                          // the end of the line, 36.8 degrees off
    EXPECT_NE(verdict.find("normgen widths --pixels 256"), std::string::npos) << verdict;
}

TEST(Verdict, TheTargetDecidesAboveOrWithin) {
    const auto loose = run_normgen("ref --pixels 256 --width 16 --cos-width 16 --rows 0 --target-shade8 200");
    ASSERT_EQ(loose.exit_code, 0) << loose.err;
    EXPECT_NE(last_line(loose.out).find(": within the 200 target"), std::string::npos) << loose.out;
    const auto run = run_normgen("run --pixels 64 --na 0,0,1 --nb 0.6,0.8,0 --rows 0");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(std::regex_search(last_line(run.out), std::regex("^verdict: worst [0-9.e-]+ shade LSB at t = [0-9]+ .*"
                                                                 ": within the 0.5 target")))
        << run.out;
    EXPECT_NE(run.out.find("\nresult: PASS"), std::string::npos);
}

TEST(Verdict, AccuracyLineNamesShadeFirstAndRegisterLsbAsSuch) {
    const auto r = run_normgen("run --pixels 16 --rows 0 --width 20");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(
        std::regex_search(r.out, std::regex("accuracy vs ideal slerp \\(t = 2..n-1\\): max [0-9.e-]+ shade LSB "
                                            "\\(8-bit\\) at t = [0-9]+, .*; register: max [0-9.]+ LSB of W=20\\n")))
        << r.out;
}

TEST(Verdict, BadTargetIsOneLineAndExitTwo) {
    for (const char* bad : {"0", "-1", "256", "nan", "x"}) {
        const auto r = run_normgen(std::string("ref --target-shade8 ") + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("--target-shade8"), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "");
    }
}

TEST(QuietReport, NoEmptyReloadLineOnOneLineAndNoWarningsLineWithoutWarnings) {
    const auto one = run_normgen("run --pixels 8 --rows 0");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_EQ(one.out.find("next load"), std::string::npos) << one.out;  // nothing loads after the only line
    EXPECT_EQ(one.out.find("reported as warnings"), std::string::npos) << one.out;
    EXPECT_EQ(one.err.find("Warning"), std::string::npos);
    const auto two = run_normgen("run --pixels 8 --rows 0 --repeat 2");
    ASSERT_EQ(two.exit_code, 0) << two.err;
    EXPECT_TRUE(std::regex_search(two.out, std::regex("  35 falls -> next load \\(27 rises\\): [0-9]+ ns\\n")))
        << two.out;
}

TEST(QuietReport, AnFstRunSaysWhenItReplacedTheSessionOfAVcd) {
    const std::string base = temp_path("verdict_session");
    const auto vcd = run_normgen("run --pixels 4 --rows 0 --vcd " + base + ".vcd");
    ASSERT_EQ(vcd.exit_code, 0) << vcd.err;
    EXPECT_EQ(vcd.err, "normgen: wrote " + base + ".vcd\nnormgen: wrote " + base + ".gtkw\n");
    const auto fst = run_normgen("run --pixels 4 --rows 0 --vcd " + base + ".fst");
    ASSERT_EQ(fst.exit_code, 0) << fst.err;
    EXPECT_EQ(fst.err, "normgen: wrote " + base + ".fst\nnormgen: wrote " + base + ".gtkw (replacing the session of " +
                           base + ".vcd)\n");
    const auto again = run_normgen("run --pixels 4 --rows 0 --vcd " + base + ".fst");
    EXPECT_EQ(again.err, "normgen: wrote " + base + ".fst\nnormgen: wrote " + base + ".gtkw\n");
}

TEST(QuietReport, GtkwViewIsCheckedBeforeAnyWork) {
    const auto without_vcd = run_normgen("run --pixels 4 --gtkw-view whole");
    EXPECT_EQ(without_vcd.exit_code, 2);
    EXPECT_EQ(without_vcd.err,
              "normgen run: error: --gtkw-view applies with --vcd (it shapes the session FILE.gtkw)\n");
    const std::string base = temp_path("verdict_view");
    const auto unknown = run_normgen("run --pixels 4 --gtkw-view all --vcd " + base);
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_EQ(unknown.err, "normgen run: error: --gtkw-view must be first-line or whole, got 'all'\n");
    EXPECT_EQ(unknown.out, "");
}
