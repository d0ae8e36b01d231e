// Standard output is checked like a file (docs/robustness.md, reliability round 2, class 7): every command whose report, CSV or
// help is lost to /dev/full exits 2 with one line saying so, never 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <sys/wait.h>

#include <cstdlib>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;
using normgen::test::without_asan_stack_notice;

namespace {
normgen::test::ProcessResult run_into_dev_full(const std::string& args) {
    const std::string err = temp_path("dev_full_stderr.txt");
    const int status = std::system((std::string(NORMGEN_BINARY) + " " + args + " >/dev/full 2>" + err).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), "",
            without_asan_stack_notice(read_file(err))};
}
}  // namespace

TEST(StandardOutput, EveryCommandFailsWhenItsOutputIsLost) {
    for (const std::string args :
         {"sweep --no-progress --pixels 20", "ref --rows 0", "netlist", "run --rows 0 --pixels 8",
          "compare --lines 2 --max-pixels 8", "--help", "run --help", "sweep --help"}) {
        const auto r = run_into_dev_full(args);
        EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
        EXPECT_NE(r.err.find("error: cannot write standard output"), std::string::npos) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    }
}

TEST(StandardOutput, AWorkingStandardOutputKeepsTheExitCode) {
    EXPECT_EQ(run_normgen("ref --rows 0").exit_code, 0);
    EXPECT_EQ(run_normgen("run --variant patent --pixels 8 --rows 0").exit_code, 1);
}
