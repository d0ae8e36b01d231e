// Output files under faults (docs/robustness.md, "Output files"): a full disk, stale
// or hostile names where the temporaries used to go, the same file under two names, two runs
// writing one file at once, a read-only target, a device as --vcd, a signal mid-run. Every case
// ends in the documented outcome: exit 2 with one line and nothing written, or complete files.
#include <gtest/gtest.h>

#include <dirent.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;
using normgen::test::without_asan_stack_notice;

namespace {
std::string fresh_dir(const std::string& name) {
    const std::string dir = temp_path(name);
    EXPECT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
    return dir;
}

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    if (DIR* d = opendir(dir.c_str())) {
        while (const dirent* e = readdir(d))
            if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.push_back(e->d_name);
        closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The command through /bin/sh in a child whose files may not grow past `limit` bytes: writes then
// fail with EFBIG (SIGXFSZ ignored), a real write fault that needs neither root nor a small disk.
normgen::test::ProcessResult run_with_file_limit(const std::string& args, rlim_t limit) {
    const std::string out = temp_path("limited_stdout.txt"), err = temp_path("limited_stderr.txt");
    const std::string command = std::string(NORMGEN_BINARY) + " " + args + " >" + out + " 2>" + err + " </dev/null";
    const pid_t pid = fork();
    if (pid == 0) {
        const rlimit r{limit, limit};
        setrlimit(RLIMIT_FSIZE, &r);
        signal(SIGXFSZ, SIG_IGN);
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_file(out),
            without_asan_stack_notice(read_file(err))};
}

// One error line, the last one on stderr (the checkers' findings of a simulation that ran may
// come before it, one line each).
void expect_one_error_line(const normgen::test::ProcessResult& r, const std::string& fragment) {
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    std::size_t errors = 0;
    for (std::size_t at = r.err.find(": error: "); at != std::string::npos; at = r.err.find(": error: ", at + 1))
        ++errors;
    EXPECT_EQ(errors, 1u) << r.err;
    const std::size_t last_line = r.err.rfind('\n', r.err.size() - 2);
    EXPECT_NE(r.err.substr(last_line == std::string::npos ? 0 : last_line).find(fragment), std::string::npos) << r.err;
}
}  // namespace

TEST(OutputFiles, AFullDiskUnderTheVcdIsAnErrorAndLeavesNoFile) {
    const std::string dir = fresh_dir("full_vcd");
    // 200 pixels make a VCD of about 200 kB; the CSV and .gtkw fit in the 64 kB.
    const auto r =
        run_with_file_limit("run --rows 0 --pixels 200 --vcd " + dir + "/l.vcd --csv " + dir + "/l.csv", 64 << 10);
    expect_one_error_line(r, "--vcd: cannot write '" + dir + "/l.vcd': File too large");
    EXPECT_EQ(entries(dir), std::vector<std::string>{}) << "no VCD, no .gtkw, no CSV, no temporary";
}

TEST(OutputFiles, AFullDiskUnderACsvIsAnErrorAndLeavesNoFile) {
    const std::string dir = fresh_dir("full_csv");
    expect_one_error_line(run_with_file_limit("ref --rows 0 --pixels 5000 --csv " + dir + "/r.csv", 64 << 10),
                          "--csv: cannot write '" + dir + "/r.csv': File too large");
    expect_one_error_line(
        run_with_file_limit(
            "sweep --no-progress --pixels 2000 --csv " + dir + "/s.csv --per-pixel-csv " + dir + "/p.csv", 64 << 10),
        "--per-pixel-csv: cannot write '" + dir + "/p.csv': File too large");
    EXPECT_EQ(entries(dir), std::vector<std::string>{}) << "the summary is not published without the per-pixel CSV";
}

TEST(OutputFiles, StaleAndHostileNamesAtTheOldTemporariesAreLeftAlone) {
    const std::string dir = fresh_dir("stale");
    // What the fixed temporary names of before would have hit: a directory where SystemC opened
    // BASE.partial.vcd (E701), a read-only .gtkw.partial, a symlink at the CSV's to someone's file.
    ASSERT_EQ(mkdir((dir + "/l.partial.vcd").c_str(), 0755), 0);
    write_file(dir + "/l.gtkw.partial", "not normgen's");
    chmod((dir + "/l.gtkw.partial").c_str(), 0444);
    write_file(dir + "/victim.txt", "precious");
    ASSERT_EQ(symlink((dir + "/victim.txt").c_str(), (dir + "/l.csv.partial").c_str()), 0);
    const auto r = run_normgen("run --rows 0 --pixels 16 --vcd " + dir + "/l.vcd --csv " + dir + "/l.csv");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_file(dir + "/victim.txt"), "precious");
    EXPECT_EQ(read_file(dir + "/l.gtkw.partial"), "not normgen's");
    struct stat s {};
    EXPECT_EQ(lstat((dir + "/l.csv.partial").c_str(), &s), 0);
    EXPECT_TRUE(S_ISLNK(s.st_mode));
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"l.csv", "l.csv.partial", "l.gtkw", "l.gtkw.partial",
                                                      "l.partial.vcd", "l.vcd", "victim.txt"}));
    EXPECT_NE(read_file(dir + "/l.vcd").find("$enddefinitions"), std::string::npos);
}

TEST(OutputFiles, TheSameFileUnderTwoNamesIsRejectedBeforeAnyWork) {
    const std::string dir = fresh_dir("same");
    write_file(dir + "/kept.csv", "old");
    ASSERT_EQ(link((dir + "/kept.csv").c_str(), (dir + "/hard.csv").c_str()), 0);
    ASSERT_EQ(symlink("kept.csv", (dir + "/soft.csv").c_str()), 0);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"run --csv " + dir + "/./x.vcd --vcd " + dir + "/x.vcd", "--csv and --vcd name the same file"},
        {"run --csv " + dir + "/x.gtkw --vcd " + dir + "/x", "--csv and --vcd name the same file"},
        {"run --csv " + dir + "/x.vcd --vcd " + dir + "/x", "--csv and --vcd name the same file"},
        {"sweep --no-progress --csv " + dir + "/s.csv --per-pixel-csv " + dir + "/.." + dir.substr(dir.rfind('/')) +
             "/s.csv",
         "--csv and --per-pixel-csv name the same file"},
        {"sweep --no-progress --csv " + dir + "/kept.csv --per-pixel-csv " + dir + "/hard.csv",
         "--csv and --per-pixel-csv name the same file"},
        {"sweep --no-progress --csv " + dir + "/soft.csv --per-pixel-csv " + dir + "/kept.csv",
         "--csv and --per-pixel-csv name the same file"},
    };
    for (const auto& [args, message] : cases) {
        const auto start = std::chrono::steady_clock::now();
        const auto r = run_normgen(args);
        expect_one_error_line(r, message);
        EXPECT_EQ(r.out, "") << args;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2))
            << args << ": found before the work";
    }
    EXPECT_EQ(read_file(dir + "/kept.csv"), "old");
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"hard.csv", "kept.csv", "soft.csv"}));
}

TEST(OutputFiles, ConcurrentRunsWritingOneCsvLeaveOneCompleteFile) {
    const std::string dir = fresh_dir("concurrent");
    const std::string a_args = "ref --rows 0 --pixels 30000 --na 0,0,1 --nb 1,0,0",
                      b_args = "ref --rows 0 --pixels 20000";
    ASSERT_EQ(run_normgen(a_args + " --csv " + dir + "/a.csv").exit_code, 0);
    ASSERT_EQ(run_normgen(b_args + " --csv " + dir + "/b.csv").exit_code, 0);
    const std::string a = read_file(dir + "/a.csv"), b = read_file(dir + "/b.csv");
    for (int round = 0; round < 5; ++round) {
        const std::string both = "(" + std::string(NORMGEN_BINARY) + " " + a_args + " --csv " + dir + "/x.csv & " +
                                 NORMGEN_BINARY + " " + b_args + " --csv " + dir + "/x.csv & wait) >/dev/null 2>&1";
        EXPECT_EQ(std::system(both.c_str()), 0);
        const std::string x = read_file(dir + "/x.csv");
        EXPECT_TRUE(x == a || x == b) << "round " << round << ": a torn file of " << x.size() << " bytes";
    }
    EXPECT_EQ(entries(dir), (std::vector<std::string>{"a.csv", "b.csv", "x.csv"})) << "no temporary left";
}

TEST(OutputFiles, AReadOnlyTargetIsNotReplaced) {
    const std::string dir = fresh_dir("read_only");
    write_file(dir + "/ro.csv", "mine");
    chmod((dir + "/ro.csv").c_str(), 0444);
    expect_one_error_line(run_normgen("ref --csv " + dir + "/ro.csv"), "it exists and is read-only");
    expect_one_error_line(run_normgen("run --vcd " + dir + "/ro.csv --csv " + dir + "/ro.csv"), "read-only");
    EXPECT_EQ(read_file(dir + "/ro.csv"), "mine");
    EXPECT_EQ(entries(dir), std::vector<std::string>{"ro.csv"});
}

TEST(OutputFiles, ADeviceAsVcdIsRejectedAndNothingIsCreatedBesideIt) {
    const auto r = run_normgen("run --vcd /dev/full");
    expect_one_error_line(r, "--vcd: '/dev/full' is not a regular file");
    EXPECT_EQ(r.out, "");
    struct stat s {};
    EXPECT_NE(stat("/dev/full.vcd", &s), 0);
    EXPECT_NE(stat("/dev/full.gtkw", &s), 0);
    // A CSV may go to a device (written in place); /dev/full then fails the write, not silently.
    expect_one_error_line(run_normgen("ref --rows 0 --csv /dev/full"),
                          "--csv: cannot write '/dev/full': No space left");
}

TEST(OutputFiles, ASignalMidRunRemovesTheTemporaries) {
    for (const int sig : {SIGTERM, SIGINT}) {
        const std::string dir = fresh_dir("signal");
        const std::string command = std::string(NORMGEN_BINARY) + " run --rows 0 --pixels 60000 --repeat 60 --vcd " +
                                    dir + "/big.vcd --csv " + dir + "/big.csv >/dev/null 2>&1";
        const pid_t pid = fork();
        if (pid == 0) {
            execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        // Wait until the VCD's temporary holds data: the tracer is running.
        bool writing = false;
        for (int i = 0; i < 400 && !writing; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(25));
            for (const auto& name : entries(dir)) {
                struct stat s {};
                if (name.rfind("big.vcd.partial-", 0) == 0 && stat((dir + "/" + name).c_str(), &s) == 0 &&
                    s.st_size > 0)
                    writing = true;
            }
        }
        EXPECT_TRUE(writing) << "the run never started writing its VCD";
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
        EXPECT_EQ(entries(dir), std::vector<std::string>{}) << "signal " << sig;
    }
}
