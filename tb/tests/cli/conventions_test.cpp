// The conventions a user expects of a command line: --version, -h, help COMMAND.
#include <gtest/gtest.h>

#include "run_binary.hpp"

using normgen::test::run_normgen;

namespace {
TEST(Conventions, VersionNamesTheToolAndSystemC) {
    const auto r = run_normgen("--version");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out.rfind("normgen " NORMGEN_VERSION " (SystemC ", 0), 0u) << r.out;
}

TEST(Conventions, HelpCommandIsTheCommandsHelpAndDashHIsHelp) {
    for (const char* command : {"run", "ref", "sweep", "widths", "compare", "netlist", "render", "verilog"}) {
        const auto long_form = run_normgen(std::string(command) + " --help");
        ASSERT_EQ(long_form.exit_code, 0) << command;
        EXPECT_FALSE(long_form.out.empty()) << command;
        EXPECT_EQ(run_normgen(std::string("help ") + command).out, long_form.out) << command;
        EXPECT_EQ(run_normgen(std::string(command) + " -h").out, long_form.out) << command;
    }
    EXPECT_EQ(run_normgen("-h").out, run_normgen("--help").out);
    const auto unknown = run_normgen("help bogus");
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("unknown command 'bogus'"), std::string::npos);
}
}  // namespace
