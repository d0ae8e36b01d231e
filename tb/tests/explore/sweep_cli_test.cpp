// `normgen sweep` as a user runs it: every invalid option exits 2 with one line naming the
// option, a good run writes its CSV through a temporary beside it (FILE.partial-XXXXXX).
#include <gtest/gtest.h>

#include <glob.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "tests/cli/run_binary.hpp"

namespace {
struct Outcome {
    int exit_code;
    std::string stdout_text, stderr_text;
};

Outcome run_sweep(const std::string& args) {
    // One file per process: ctest runs the tests of this binary in parallel.
    const std::string err_path = normgen::test::temp_path("sweep_cli_stderr.txt");
    const std::string command = std::string(NORMGEN_BINARY) + " sweep --no-progress " + args + " 2>" + err_path;
    Outcome o{-1, "", ""};
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return o;
    std::array<char, 4096> buffer{};
    for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) o.stdout_text.append(buffer.data(), n);
    const int status = pclose(pipe);
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(err_path);
    std::ostringstream text;
    text << err.rdbuf();
    o.stderr_text = text.str();
    std::remove(err_path.c_str());
    return o;
}

struct BadInput {
    const char* args;
    const char* message;  // what the one-line error must contain
};
}  // namespace

TEST(SweepCli, EveryInvalidOptionExitsTwoWithOneLineNamingIt) {
    const BadInput cases[] = {
        {"--widths 5", "--widths must list integers in [6, 48], got 5"},
        {"--widths 8,,10", "--widths has an empty item"},
        {"--widths 12..10", "--widths: the range '12..10' is empty"},
        {"--widths 8..12:0", "--widths: the step of '8..12:0' must be at least 1"},
        {"--widths 16,16", "--widths lists 16 twice"},
        {"--cos-widths 49", "--cos-widths must list integers in [6, 48], got 49"},
        {"--rounding up", "--rounding must be truncate or nearest, got 'up'"},
        {"--carry-in 2", "--carry-in must list integers in [0, 1], got 2"},
        {"--pixels 2", "--pixels must list integers in [3, 1048576], got 2"},
        {"--pixels 2000000", "--pixels must list integers in [3, 1048576], got 2000000"},
        {"--psi-deg 180", "--psi-deg must list numbers in [0, 179.9], got '180'"},
        {"--psi-deg -1", "--psi-deg must list numbers in [0, 179.9], got '-1'"},
        {"--psi-deg 10 --random-pairs 3", "--psi-deg, --random-pairs and --lines exclude each other"},
        {"--seed 3", "--seed needs --random-pairs"},
        {"--random-pairs 0", "--random-pairs must be an integer in [1, 1000000], got 0"},
        {"--random-pairs 2 --seed -1", "--seed must be an integer in [0, 4611686018427387904], got -1"},
        {"--forms foo", "--forms: unknown form 'foo'"},
        {"--forms restart", "--forms: restart needs period K"},
        {"--forms restart:2", "--forms restart:period K must list integers in [3, 1048576], got 2"},
        {"--forms deering:100", "--forms: the deering table size must be a power of two, got 100"},
        {"--forms deering:131072", "--forms deering:table size T must list integers in [2, 65536]"},
        {"--forms patent,patent", "--forms lists patent twice"},
        {"--threads 0", "--threads must be an integer in [1, 256], got 0"},
        {"--threshold-shade8 0", "--threshold-shade8 must be a number in (0"},
        {"--csv /nonexistent-dir/x.csv",
         "--csv: cannot write '/nonexistent-dir/x.csv': directory '/nonexistent-dir' does not exist"},
        {"--per-pixel-csv /tmp/x.csv --widths 6..48 --carry-in 0,1 --pixels 100000",
         "--per-pixel-csv: the grid has 8600000 pixel rows, more than 5000000"},
        {"--widths 6..48 --cos-widths 6..48 --rounding truncate,nearest --carry-in 0,1 --pixels 3..1000 --psi-deg 1,2,3",
         "narrow --widths, --cos-widths, --pixels, --psi-deg, --random-pairs or --lines: the grid has 22143624 points, "
         "more than 10000000"},
        {"--bogus 1", "unknown option '--bogus'"},
        {"--widths", "--widths needs a value"},
    };
    for (const BadInput& c : cases) {
        const Outcome o = run_sweep(c.args);
        EXPECT_EQ(o.exit_code, 2) << c.args;
        EXPECT_NE(o.stderr_text.find(std::string("normgen sweep: error: ") + c.message), std::string::npos)
            << c.args << " gave: " << o.stderr_text;
        EXPECT_EQ(std::count(o.stderr_text.begin(), o.stderr_text.end(), '\n'), 1) << c.args;
        EXPECT_TRUE(o.stdout_text.empty()) << c.args;
    }
}

TEST(SweepCli, WritesTheCsvAndNoPartialFile) {
    const std::string path = normgen::test::temp_path("sweep_cli.csv");
    std::remove(path.c_str());
    const Outcome o = run_sweep(
        "--forms patent,reinsch --widths 10,12 --carry-in 0,1 --pixels 20 --psi-deg 30 --threads 2 --csv " + path);
    EXPECT_EQ(o.exit_code, 0) << o.stderr_text;
    std::ifstream csv(path);
    ASSERT_TRUE(csv.good());
    int data_rows = 0;
    for (std::string line; std::getline(csv, line);)
        if (line.rfind("patent,", 0) == 0 || line.rfind("reinsch,", 0) == 0) ++data_rows;
    EXPECT_EQ(data_rows, 2 * 2 + 2);  // patent over 2 W x 2 carry-ins, reinsch over 2 W
    glob_t left{};
    EXPECT_EQ(glob((path + ".partial*").c_str(), 0, nullptr, &left), GLOB_NOMATCH);
    globfree(&left);
}

TEST(SweepCli, HelpListsEveryOption) {
    const Outcome o = run_sweep("--help");
    EXPECT_EQ(o.exit_code, 0);
    for (const char* option :
         {"--forms", "--widths", "--cos-widths", "--rounding", "--carry-in", "--pixels", "--psi-deg", "--random-pairs",
          "--seed", "--threshold-shade8", "--threads", "--csv", "--per-pixel-csv", "--no-progress"})
        EXPECT_NE(o.stdout_text.find(option), std::string::npos) << option;
}
