// Reliability, round 3 (docs/robustness.md): one test per failure class, each on the binary.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/run_binary.hpp"

namespace {
using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;
namespace fs = std::filesystem;

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// Exit 2, nothing on standard output, one line on standard error that contains `message`.
void expect_input_error(const std::string& args, const std::string& message) {
    const auto r = run_normgen(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
}

// A fresh empty directory of this test.
std::string fresh_dir(const std::string& name) {
    const std::string dir = temp_path(name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Class 1: NaN compares false with both bounds of CLI11's Range; every floating option of every
// command goes through one check that wants a finite number and prints the range it enforces.
TEST(Reliability, NonFiniteValuesFailTheRangeOfEveryFloatingOption) {
    for (const char* nan : {"nan", "-nan", "inf", "-inf"}) {
        const std::string v = nan;
        expect_input_error("widths --pixels 8 --psi-max-deg " + v,
                           "--psi-max-deg must be a number in [0, 179.9], got '" + v + "'");
        expect_input_error("widths --pixels 8 --psi-min-deg " + v,
                           "--psi-min-deg must be a number in [0, 179.9], got '" + v + "'");
        expect_input_error("widths --pixels 8 --target-shade8 " + v,
                           "--target-shade8 must list numbers in [1e-09, 255], got '" + v + "'");
        expect_input_error("widths --pixels 8 --target-deg " + v,
                           "--target-deg must list numbers in [1e-12, 180], got '" + v + "'");
        expect_input_error("render --surface sphere --size 8 --csv " + temp_path("r.csv") + " --specular-exp " + v,
                           "--specular-exp must be a number in [1, 1000], got '" + v + "'");
        expect_input_error("run --clock-ns " + v, "--clock-ns must be a number in (0, 1e+09], got '" + v + "'");
        expect_input_error("sweep --threshold-shade8 " + v,
                           "--threshold-shade8 must be a number in (0, 1e+09], got '" + v + "'");
        expect_input_error("sweep --psi-deg " + v, "--psi-deg must list numbers in [0, 179.9], got '" + v + "'");
        expect_input_error("compare --reset-fraction " + v,
                           "--reset-fraction must be a number in [0, 1], got '" + v + "'");
        expect_input_error("ref --na " + v + ",0,1", "--na components must be finite");
    }
    EXPECT_FALSE(fs::exists(temp_path("r.csv")));
    // The range as the code enforces it (it said "Value 0 not in range 0.000000 to 255.000000").
    expect_input_error("widths --pixels 8 --target-shade8 0",
                       "--target-shade8 must list numbers in [1e-09, 255], got '0'");
    expect_input_error("widths --pixels 8 --threads 0", "--threads must be an integer in [1, 256], got 0");
    expect_input_error("render --surface sphere --size 7 --csv " + temp_path("r.csv"),
                       "--size must be an integer in [8, 2048], got 7");
    // A line file's vectors are checked the same way.
    std::ofstream(temp_path("nan.lines")) << "nan,0,1 0,0,1\n";
    expect_input_error("ref --lines " + temp_path("nan.lines"), "must be finite");
}

// Class 2: exit 2 for a lost standard output leaves no output under its final name.
TEST(Reliability, ALostStandardOutputLeavesNoFileUnderItsFinalName) {
    const std::string dir = fresh_dir("lost_stdout");
    const std::vector<std::string> commands = {
        "ref --pixels 3 --csv " + dir + "/r.csv",
        "run --pixels 3 --csv " + dir + "/c.csv --vcd " + dir + "/v",
        "render --surface sphere --size 8 --csv " + dir + "/a.csv",
        "verilog --out " + dir + "/new/deeper",
    };
    for (const std::string& c : commands) {
        const auto r = run_normgen(c, "/dev/full");
        EXPECT_EQ(r.exit_code, 2) << c << ": " << r.err;
        EXPECT_NE(r.err.find("cannot write standard output"), std::string::npos) << c << ": " << r.err;
        EXPECT_EQ(r.err.find("wrote"), std::string::npos) << c << ": " << r.err;
        EXPECT_EQ(entries(dir), std::vector<std::string>{}) << c;  // verilog's directories removed too
    }
    // A full disk under `verilog --out newdir` removes the directories it created.
    const auto r = run_normgen("verilog --out " + dir + "/x/y", "/dev/null");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(entries(dir + "/x/y").size(), 18u);
}

// Class 3: --version and --help check their writes.
TEST(Reliability, VersionAndHelpFailWhenTheirOutputIsLost) {
    for (const char* c : {"--version", "--help", "run --help", "widths --help", "render --help", "help sweep"}) {
        const auto r = run_normgen(c, "/dev/full");
        EXPECT_EQ(r.exit_code, 2) << c << ": " << r.err;
        EXPECT_NE(r.err.find("cannot write standard output"), std::string::npos) << c << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1) << c << ": " << r.err;
    }
}

// Class 4: one parser path: a flag given a value, an option given twice, an unknown option are
// refused alike by the commands on typed CLI11 options (widths, render) and the others.
TEST(Reliability, EveryCommandRefusesAValueForAFlagTheSameWay) {
    const std::string csv = " --csv " + temp_path("x.csv");
    expect_input_error("widths --pixels 8 --no-progress=1", "--no-progress takes no value");
    expect_input_error("sweep --no-progress=1", "--no-progress takes no value");
    expect_input_error("render --surface sphere --size 8" + csv + " --quiet=1", "--quiet takes no value");
    expect_input_error("run --quiet=0", "--quiet takes no value");
    expect_input_error("widths --pixels 8 --pixels 9", "--pixels given twice");
    expect_input_error("render --surface sphere --size 8 --size 9" + csv, "--size given twice");
    expect_input_error("widths --pixels 8 --bogus", "unknown option '--bogus' (see --help)");
    expect_input_error("widths --csv --pixels 8", "--csv needs a value, got the option '--pixels'");
    expect_input_error("widths --pixels", "--pixels needs a value");
}

// Class 6: every line of a text input is read with a cap on its length and on the row count.
TEST(Reliability, LineFilesAreReadWithCapsStatedInTheMessage) {
    expect_input_error("run --lines /dev/zero --pixels 3", "--lines /dev/zero row 1: longer than 4096 characters");
    expect_input_error("sweep --lines /dev/zero", "--lines /dev/zero row 1: longer than 4096 characters");
    expect_input_error("ref --lines /dev/zero", "--lines /dev/zero row 1: longer than 4096 characters");
    const std::string blank = temp_path("blank.lines");
    std::ofstream(blank) << std::string(4000001, '\n');
    expect_input_error("ref --lines " + blank, "more than 4000000 rows (comments and blank rows count)");
    std::ofstream(temp_path("ok.lines")) << "# a comment\n\n0,0,1 1,0,0\n";
    EXPECT_EQ(run_normgen("ref --quiet --lines " + temp_path("ok.lines")).exit_code, 0);
}

pid_t start_normgen(const std::vector<std::string>& args, const std::string& dir) {
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(dir.c_str()) != 0) _exit(126);
        std::vector<char*> argv{const_cast<char*>(NORMGEN_BINARY)};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execv(NORMGEN_BINARY, argv.data());
        _exit(127);
    }
    return pid;
}

// The pid of a running child of `parent` whose command line contains `name`, or 0.
pid_t child_named(pid_t parent, const std::string& name) {
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string stat = read_file(e.path().string() + "/stat");
        const std::size_t close = stat.rfind(')');
        if (close == std::string::npos) continue;
        int ppid = 0;
        char state = 0;
        if (std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) != 2 || ppid != parent) continue;
        if (read_file(e.path().string() + "/cmdline").find(name) != std::string::npos)
            return std::stoi(e.path().filename());
    }
    return 0;
}

bool running(pid_t pid) {
    const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
    const std::size_t close = stat.rfind(')');
    return close != std::string::npos && stat[close + 2] != 'Z';
}

// Class 7: a signal while vcd2fst converts ends vcd2fst too and leaves the old FST and nothing else.
TEST(Reliability, ASignalDuringTheFstConversionEndsTheConverterAndLeavesTheOldFile) {
    if (system("command -v vcd2fst >/dev/null") != 0) GTEST_SKIP() << "vcd2fst not installed (tools/setup.sh)";
    const std::string dir = fresh_dir("fst_signal");
    std::ofstream(dir + "/l.fst") << "old";
    const pid_t pid =
        start_normgen({"run", "--pixels", "65538", "--repeat", "5", "--rows", "0", "--vcd", "l.fst"}, dir);
    pid_t converter = 0;
    for (int i = 0; i < 1200 && !converter; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        converter = child_named(pid, "vcd2fst");
    }
    ASSERT_NE(converter, 0) << "vcd2fst never started";
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    EXPECT_FALSE(running(converter)) << "vcd2fst " << converter << " runs on";
    EXPECT_EQ(entries(dir), std::vector<std::string>{"l.fst"});
    EXPECT_EQ(read_file(dir + "/l.fst"), "old");
}

// Class 8: a dangling symlink to a creatable path writes its target, as a link to an existing file does.
TEST(Reliability, SymlinksAreWrittenThroughAlsoWhenTheirTargetDoesNotExistYet) {
    const std::string dir = fresh_dir("links");
    fs::create_symlink("made.csv", dir + "/dangling.csv");
    fs::create_symlink("existing.csv", dir + "/to_existing.csv");
    std::ofstream(dir + "/existing.csv") << "old\n";
    fs::create_symlink("nowhere/x.csv", dir + "/nowhere.csv");
    for (const char* link : {"dangling.csv", "to_existing.csv"}) {
        const auto r = run_normgen("ref --quiet --pixels 3 --csv " + dir + "/" + link);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        EXPECT_TRUE(fs::is_symlink(dir + "/" + link));
    }
    EXPECT_NE(read_file(dir + "/made.csv").find("x_code"), std::string::npos);
    EXPECT_NE(read_file(dir + "/existing.csv").find("x_code"), std::string::npos);
    expect_input_error("ref --pixels 3 --csv " + dir + "/nowhere.csv",
                       "(a symlink to '" + dir + "/nowhere/x.csv') directory '" + dir + "/nowhere' does not exist");
    fs::remove(dir + "/made.csv");
    expect_input_error("sweep --csv " + dir + "/dangling.csv --per-pixel-csv " + dir + "/made.csv",
                       "name the same file");
    EXPECT_FALSE(fs::exists(dir + "/made.csv"));
    std::ofstream(dir + "/made.csv") << "x";
    EXPECT_EQ(entries(dir),
              (std::vector<std::string>{"dangling.csv", "existing.csv", "made.csv", "nowhere.csv", "to_existing.csv"}));
}

// Also seen: verilog --out - made a directory named '-'; verilog under a file; widths' work cap.
TEST(Reliability, VerilogOutputDirectoryAndWidthsWorkAreChecked) {
    expect_input_error("verilog --out -", "--out takes a directory, not '-'");
    std::ofstream(temp_path("plain")) << "x";
    expect_input_error("verilog --out " + temp_path("plain") + "/sub", "is not a directory");
    expect_input_error("widths --pixels 3..16384", "--pixels: the query has");
}

}  // namespace
