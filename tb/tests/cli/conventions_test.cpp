// The conventions a user expects of a command line: --version, -h, help COMMAND.
#include <gtest/gtest.h>

#include "tests/cli/run_binary.hpp"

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

// --delays typical without --clock-ns runs at the shortest period docs/timing.md derives, and passes.
TEST(Conventions, TypicalDelaysChooseAClockThatWorks) {
    const auto r = run_normgen("run --delays typical --pixels 8 --rows 0");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("at a clock period of 498 ns"), std::string::npos) << r.out;
    EXPECT_EQ(run_normgen("run --delays typical --clock-ns 100 --pixels 8 --rows 0").exit_code, 1);
}

TEST(Conventions, DashIsStandardOutputAfterTheReport) {
    const auto sweep = run_normgen("sweep --no-progress --psi-deg 10 --csv -");
    ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
    const auto plain = run_normgen("sweep --no-progress --psi-deg 10");
    EXPECT_EQ(sweep.out.substr(sweep.out.find('\n', sweep.out.find("# command="))),
              plain.out.substr(plain.out.find('\n', plain.out.find("# command="))));
    const auto ref = run_normgen("ref --pixels 6 --rows 0 --csv -");
    ASSERT_EQ(ref.exit_code, 0) << ref.err;
    const auto report = ref.out.find("accuracy vs ideal slerp"), csv = ref.out.find("# normgen line csv");
    ASSERT_NE(report, std::string::npos);
    ASSERT_NE(csv, std::string::npos);
    EXPECT_LT(report, csv);
}
}  // namespace
