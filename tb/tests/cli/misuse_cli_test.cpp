// `normgen run --misuse KIND`: the report names each checker's finding, the exit status follows
// its severity (errors 1, warnings 0), and bad misuse options exit 2 (docs/misuse.md).
#include <gtest/gtest.h>

#include "tests/cli/run_binary.hpp"

using normgen::test::run_normgen;

namespace {
void expect_run(const std::string& args, int exit_code, const std::vector<std::string>& fragments) {
    const auto r = run_normgen("run --pixels 30 --rows 0 " + args);
    EXPECT_EQ(r.exit_code, exit_code) << args << "\n" << r.out << r.err;
    // The checkers' findings are on standard error, the report on standard output.
    for (const auto& f : fragments) {
        const std::string& stream = f.rfind("normgen/", 0) == 0 ? r.err : r.out;
        EXPECT_NE(stream.find(f), std::string::npos) << args << ": no '" << f << "'\n" << r.out << r.err;
    }
}
}  // namespace

TEST(MisuseCli, ErrorsFailTheRunAndNameTheFinding) {
    expect_run("--misuse start-while-busy", 1, {"normgen/handshake: start-while-busy", "strobes per line 28 28"});
    expect_run("--misuse load-while-busy --misuse-after 3", 1,
               {"normgen/protocol: load-while-busy: write strobe 27", "normgen/scoreboard: mismatch"});
    expect_run("--misuse clock-stopped --stop-cycles 5", 1,
               {"normgen/protocol: clock-stopped", "strobes per line 28 28"});
    expect_run("--misuse load-held-low", 1, {"normgen/protocol: load-held-low", "normgen/driver: stuck-busy"});
    expect_run("--misuse start-without-load --counter-width 6", 1,
               {"normgen/protocol: start-without-load", "strobes per line 28 64 28"});
}

TEST(MisuseCli, WarningsKeepTheRunGreen) {
    expect_run("--misuse overlapping-writes", 0, {"normgen/protocol: overlapping-writes", "result: PASS"});
    expect_run("--misuse reset-mid-line --misuse-after 7", 0,
               {"normgen/protocol: reset-while-busy", "strobes per line 7 28", "result: PASS"});
}

TEST(MisuseCli, BadMisuseOptionsExitTwo) {
    const std::pair<std::string, std::string> cases[] = {
        {"--misuse sneeze", "--misuse must be one of clock-stopped, load-held-low"},
        {"--misuse start-while-busy --misuse-after 28", "--misuse-after must be an integer in [0, 27], got 28"},
        {"--misuse overlapping-writes --misuse-after 3", "--misuse-after applies to the mid-line kinds"},
        {"--misuse start-while-busy --stop-cycles 3", "--stop-cycles applies to --misuse clock-stopped only"},
        {"--misuse clock-stopped --stop-cycles 1", "--stop-cycles must be an integer in [2, 1000000], got 1"},
        {"--misuse reset-mid-line --reset-after 3", "--reset-after and --misuse exclude each other"},
        {"--misuse start-without-load --counter-width 24",
         "--misuse start-without-load needs --counter-width at most 22"},
        {"--misuse load-held-low --model tlm", "--misuse applies to --model pin only"},
    };
    for (const auto& [args, message] : cases) {
        const auto r = run_normgen("run --pixels 30 " + args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
        EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
    }
}
