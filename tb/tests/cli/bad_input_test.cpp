// Every class of bad input to the normgen commands (docs/robustness.md): exit code 2, one line on
// standard error naming the option and the allowed range, nothing simulated (standard output
// empty) and no output file left behind.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "tests/cli/run_binary.hpp"

using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
struct Case {
    std::string args;
    std::vector<std::string> message;  // every fragment must be in the one error line
};

bool exists(const std::string& path) {
    struct stat s {};
    return stat(path.c_str(), &s) == 0;
}

void expect_rejected(const Case& c) {
    const auto r = run_normgen(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out << r.err;
    const std::string command = c.args.substr(0, c.args.find(' '));
    EXPECT_EQ(r.err.rfind("normgen " + command + ": error: ", 0), 0u) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    for (const auto& fragment : c.message)
        EXPECT_NE(r.err.find(fragment), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args << ": rejected input must be reported before any work";
}

void expect_all_rejected(const std::vector<Case>& cases) {
    for (const auto& c : cases) expect_rejected(c);
}
}  // namespace

TEST(BadInput, WidthsOutsideTheSupportedRange) {
    expect_all_rejected({
        {"run --width 5", {"--width must be an integer in [6, 48], got 5"}},
        {"run --width 49", {"--width must be an integer in [6, 48], got 49"}},
        {"ref --cos-width 4", {"--cos-width must be an integer in [6, 48], got 4"}},
        {"netlist --counter-width 1", {"--counter-width must be an integer in [2, 32], got 1"}},
        {"compare --counter-width 33", {"--counter-width must be an integer in [2, 32], got 33"}},
        {"run --carry-in 2", {"--carry-in must be an integer in [0, 1], got 2"}},
    });
}

TEST(BadInput, NonNumericAndEmptyIntegers) {
    expect_all_rejected({
        {"run --width abc", {"--width must be an integer in [6, 48], got 'abc'"}},
        {"run --width ''", {"--width must be an integer in [6, 48], got ''"}},
        {"run --width=", {"--width must be an integer in [6, 48], got ''"}},
        {"ref --pixels 1e3", {"--pixels must be an integer, got '1e3'"}},
        {"ref --pixels 99999999999999999999", {"--pixels must be an integer", "got '99999999999999999999'"}},
        {"run --rows -1", {"--rows must be an integer in [0, "}},
    });
}

TEST(BadInput, PixelCountsBelowThree) {
    expect_all_rejected({
        {"run --pixels 2", {"--pixels must be an integer in [3, 65538], got 2"}},
        {"ref --pixels 0", {"--pixels must be an integer in [3, 65538], got 0"}},
        {"run --pixels -7", {"--pixels must be an integer in [3, 65538], got -7"}},
        {"compare --min-pixels 2", {"--min-pixels must be an integer in [3, 65538], got 2"}},
    });
}

TEST(BadInput, PixelCountsBeyondTheCounterWidth) {
    // Counter 14 of K bits counts up to 2^K - 1; with load n-3 the longest line is 2^K + 2 pixels.
    expect_all_rejected({
        {"run --pixels 65539", {"--pixels must be an integer in [3, 65538], got 65539", "16-bit counter 14", "n-3"}},
        {"ref --counter-width 4 --pixels 19", {"--pixels must be an integer in [3, 18], got 19", "4-bit counter 14"}},
        {"ref --counter-width 4 --counter-load n-2 --pixels 18",
         {"--pixels must be an integer in [3, 17], got 18", "4-bit counter 14 holds with load n-2"}},
        {"compare --counter-width 4 --max-pixels 19", {"--max-pixels must be an integer in [3, 18], got 19"}},
    });
}

TEST(BadInput, RunsBeyondTheInMemoryRecordLimit) {
    expect_all_rejected({
        {"run --counter-width 32 --pixels 4294967297", {"--pixels must be an integer in [3, 4194304]", "record limit"}},
        {"ref --counter-width 24 --pixels 5000000", {"--pixels must be an integer in [3, 4194304]", "record limit"}},
        {"run --pixels 1000 --repeat 5000", {"--repeat must be an integer in [1, 4128], got 5000", "4194304 normals"}},
        {"run --pixels 3 --repeat 300000", {"--repeat must be an integer in [1, 220752], got 300000"}},
        {"run --lines 3", {"--lines takes a FILE of lines; a repeat count is --repeat 3 (write ./3"}},
        {"run --repeat 2 --lines ./3", {"--repeat applies to one line (--na/--nb), not to --lines FILE"}},
        {"compare --lines 100000", {"--lines must be an integer in [1, 16384], got 100000"}},
        {"compare --counter-width 32 --max-pixels 100000000", {"--max-pixels must be an integer in [3, 16777216]"}},
    });
}

TEST(BadInput, ZeroVectors) {
    expect_all_rejected({
        {"run --na 0,0,0", {"--na must be a non-zero vector"}},
        {"ref --nb 0,-0,0", {"--nb must be a non-zero vector"}},
    });
}

TEST(BadInput, NanAndInfiniteVectors) {
    expect_all_rejected({
        {"run --na nan,0,1", {"--na components must be finite, got 'nan,0,1'"}},
        {"run --na inf,0,1", {"--na components must be finite, got 'inf,0,1'"}},
        {"ref --nb 0,-inf,1", {"--nb components must be finite"}},
        {"ref --nb 1e400,0,0", {"--nb components must be finite"}},
    });
}

TEST(BadInput, WrongArityVectors) {
    expect_all_rejected({
        {"run --na 1,2", {"--na must have exactly 3 components, got 2 in '1,2'"}},
        {"run --na 1,2,3,4", {"--na must have exactly 3 components, got 4 in '1,2,3,4'"}},
        {"ref --nb 1", {"--nb must have exactly 3 components, got 1"}},
    });
}

TEST(BadInput, NonNumericVectors) {
    expect_all_rejected({
        {"run --na x,y,z", {"--na must be X,Y,Z with three numbers, got 'x,y,z'"}},
        {"run --na 1,,0", {"--na must be X,Y,Z with three numbers, got '1,,0'"}},
        {"ref --nb ''", {"--nb must be X,Y,Z with three numbers, got ''"}},
        {"ref --nb '1,0,0 '", {"--nb must be X,Y,Z with three numbers"}},
    });
}

TEST(BadInput, AntiparallelNormalsAreRejected) {
    // The documented choice: the plane of interpolation is undefined, so no line is made up.
    expect_all_rejected({
        {"run --na 0,0,1 --nb 0,0,-1", {"--na and --nb are antiparallel", "split the line or perturb a normal"}},
        {"ref --na 1,2,3 --nb -2,-4,-6", {"--na and --nb are antiparallel"}},
    });
}

TEST(BadInput, UnknownVariantsAndSwitchValues) {
    expect_all_rejected({
        {"run --variant foo", {"--variant must be patent or corrected, got 'foo'"}},
        {"ref --rounding up", {"--rounding must be truncate or nearest, got 'up'"}},
        {"run --ff-set x", {"--ff-set must be grounded or inactive, got 'x'"}},
        {"run --ff41-d x", {"--ff41-d must be q or qn, got 'x'"}},
        {"run --mux-select x", {"--mux-select must be text or working, got 'x'"}},
        {"run --start-edge x", {"--start-edge must be falling or rising, got 'x'"}},
        {"run --pin27-wiring x", {"--pin27-wiring must be description or claim, got 'x'"}},
        {"run --counter-load n-4", {"--counter-load must be n-2 or n-3, got 'n-4'"}},
        {"run --model gate", {"--model must be pin, tlm or rtl, got 'gate'"}},
        {"run --model rtl --delays typical", {"--delays applies to --model pin only (the rtl device has zero delays)"}},
        {"run --delays slow", {"--delays must be zero or typical, got 'slow'"}},
    });
}

TEST(BadInput, UnknownOptionsAndArguments) {
    expect_all_rejected({
        {"run --bogus", {"unknown option '--bogus' (see --help)"}},
        {"ref positional", {"unknown option 'positional'"}},
        {"netlist --na 1,0,0", {"unknown option '--na'"}},
        {"compare --vcd x.vcd", {"unknown option '--vcd'"}},
        {"sweep --width 8", {"unknown option '--width'"}},
        {"run --help=1", {"--help takes no value"}},
    });
    const auto r = run_normgen("frobnicate");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("normgen: error: unknown command 'frobnicate'"), std::string::npos) << r.err;
}

TEST(BadInput, MissingValueAtTheEnd) {
    expect_all_rejected({
        {"run --pixels", {"--pixels needs a value"}},
        {"ref --na", {"--na needs a value"}},
        {"netlist --width", {"--width needs a value"}},
        {"compare --lines", {"--lines needs a value"}},
        {"sweep --widths", {"--widths needs a value"}},
        {"run --csv", {"--csv needs a value"}},
    });
}

TEST(BadInput, OptionGivenTwice) { expect_all_rejected({{"run --pixels 8 --pixels 9", {"--pixels given twice"}}}); }

TEST(BadInput, ZeroNegativeNanAndUnrepresentableClockPeriods) {
    expect_all_rejected({
        {"run --clock-ns 0", {"--clock-ns must be a number in (0, 1e+09], got '0'"}},
        {"run --clock-ns -5", {"--clock-ns must be a number in (0, 1e+09], got '-5'"}},
        {"run --clock-ns nan", {"--clock-ns must be a number in (0, 1e+09], got 'nan'"}},
        {"run --clock-ns 1e10", {"--clock-ns must be a number in (0, 1e+09], got '1e10'"}},
        {"run --clock-ns 10ns", {"--clock-ns must be a number", "got '10ns'"}},
        // Each half period of clock 32 must be a whole 1 ps, or the simulated clock is not the one asked.
        {"run --clock-ns 0.003", {"--clock-ns must be a multiple of 0.002", "got '0.003'"}},
        {"run --model tlm --clock-ns 0.0001", {"--clock-ns must be a multiple of 0.002"}},
        {"compare --clock-ns 41.7001", {"--clock-ns must be a multiple of 0.002", "got '41.7001'"}},
        {"run --model tlm --quantum-ns 0", {"--quantum-ns must be a number in (0, 1e+09], got '0'"}},
        {"run --model tlm --quantum-ns 0.0001", {"--quantum-ns must be at least 0.001"}},
    });
}

TEST(BadInput, DelayAndTimingLimitLists) {
    expect_all_rejected({
        {"run --delay foo=5ns", {"--delay: unknown block type 'foo' (one of gate, flip-flop"}},
        {"run --delay gate=-1ns", {"--delay gate takes times like 10ns", "(>= 0), got '-1ns'"}},
        {"run --delay gate", {"--delay takes KEY=TIME[,KEY=TIME...], got 'gate'"}},
        {"run --timing-limits setup=nan", {"--timing-limits setup takes times like", "got 'nan'"}},
        {"run --timing-limits skew=1ns", {"--timing-limits: unknown key 'skew' (one of setup, hold, pulse)"}},
    });
}

TEST(BadInput, OptionsOfTheOtherModel) {
    expect_all_rejected({
        {"run --quantum-ns 5", {"--quantum-ns applies to --model tlm only"}},
        {"run --model tlm --vcd x.vcd", {"--vcd applies to --model pin only"}},
        {"run --model tlm --delays typical", {"--delays applies to --model pin only"}},
        {"compare --variant patent", {"the TLM model does not imitate a device that cannot work"}},
    });
}

TEST(BadInput, ResetAfterBeyondTheLine) {
    // 16 pixels, corrected counter load n-3: 14 strobes, so a reset after 0..13 of them.
    expect_all_rejected({
        {"run --pixels 16 --reset-after 14", {"--reset-after must be an integer in [0, 13], got 14", "14 strobes"}},
        {"run --model tlm --pixels 5 --reset-after 3", {"--reset-after must be an integer in [0, 2], got 3"}},
        {"run --reset-after -1", {"--reset-after must be an integer in [0, 13], got -1"}},
    });
}

TEST(BadInput, CompareRandomLineOptions) {
    expect_all_rejected({
        {"compare --min-pixels 100 --max-pixels 50", {"--max-pixels must be an integer in [100, 65538], got 50"}},
        {"compare --reset-fraction -0.5", {"--reset-fraction must be a number in [0, 1], got '-0.5'"}},
        {"compare --reset-fraction 2", {"--reset-fraction must be a number in [0, 1], got '2'"}},
        {"compare --lines 0", {"--lines must be an integer in [1, "}},
        {"compare --seed -1", {"--seed must be an integer in [0, "}},
    });
}

TEST(BadInput, UnwritableCsvIsReportedBeforeAnyWorkAndLeavesNoFile) {
    const std::string missing_dir = temp_path("no_such_dir") + "/line.csv";
    const std::string under_file = std::string(NORMGEN_BINARY) + "/line.csv";  // a parent that is not a directory
    const std::string directory = testing::TempDir();
    expect_all_rejected({
        {"run --csv " + missing_dir, {"--csv: cannot write '" + missing_dir + "'", "does not exist"}},
        {"run --model tlm --csv " + missing_dir, {"--csv: cannot write", "does not exist"}},
        {"ref --csv " + missing_dir, {"--csv: cannot write", "does not exist"}},
        {"ref --csv " + under_file, {"--csv: cannot write", "is not a directory"}},
        {"run --csv " + directory, {"--csv: '" + directory + "' is a directory, not a file name"}},
        {"ref --csv ''", {"--csv needs a file name"}},
        {"sweep --no-progress --csv " + missing_dir, {"--csv: cannot write", "does not exist"}},
        {"sweep --no-progress --per-pixel-csv " + directory, {"--per-pixel-csv: '", "is a directory"}},
    });
    for (const auto& path : {missing_dir, under_file}) {
        EXPECT_FALSE(exists(path));
        EXPECT_FALSE(exists(path + ".partial"));
    }
}

TEST(BadInput, UnwritableVcdIsReportedBeforeSimulatingAndLeavesNoFile) {
    const std::string missing_dir = temp_path("no_such_dir") + "/line.vcd";
    expect_all_rejected({
        {"run --vcd " + missing_dir, {"--vcd: cannot write '" + missing_dir + "'", "does not exist"}},
        {"run --vcd ''", {"--vcd needs a file name"}},
        {"run --vcd " + testing::TempDir(), {"--vcd: '", "is a directory"}},
    });
    const std::string vcd = temp_path("clash.vcd"), gtkw = temp_path("clash.gtkw");
    expect_rejected({"run --vcd " + vcd + " --csv " + gtkw, {"--csv and --vcd name the same file"}});
    for (const auto& path : {vcd, gtkw, vcd + ".partial", temp_path("clash.partial.vcd"), gtkw + ".partial"})
        EXPECT_FALSE(exists(path)) << path;
}

TEST(BadInput, BadInputAfterAGoodOutputPathLeavesNoFile) {
    // The CSV and VCD are opened under their temporary names before the line is set up in full;
    // a later rejection removes them again.
    const std::string csv = temp_path("late.csv"), vcd = temp_path("late.vcd");
    expect_rejected({"run --csv " + csv + " --vcd " + vcd + " --delay gate=-1ns", {"--delay gate takes times"}});
    for (const auto& path : {csv, csv + ".partial", vcd, temp_path("late.partial.vcd"), temp_path("late.gtkw"),
                             temp_path("late.gtkw.partial")})
        EXPECT_FALSE(exists(path)) << path;
}

// docs/robustness.md, reliability round 2, classes 8-10.
TEST(BadInput, MisuseTimingWithoutAMisuseIsNotIgnored) {
    expect_all_rejected({
        {"run --misuse-after 3", {"--misuse-after needs --misuse"}},
        {"run --stop-cycles 3", {"--stop-cycles needs --misuse"}},
        {"run --reset-after 3 --misuse-after 3", {"--misuse-after needs --misuse"}},
    });
}

TEST(BadInput, ARepeatedKeyInADelayListIsNotSilentlyTheLast) {
    expect_all_rejected({
        {"run --delay gate=1ns,gate=2ns", {"--delay: 'gate' given twice in 'gate=1ns,gate=2ns'"}},
        {"run --delays typical --timing-limits setup=1ns,hold=1ns,setup=2ns", {"--timing-limits: 'setup' given twice"}},
    });
}

TEST(BadInput, AnOptionWhereAValueBelongsIsAMissingValue) {
    expect_all_rejected({
        {"run --csv --pixels 8", {"--csv needs a value, got the option '--pixels'"}},
        {"sweep --per-pixel-csv --no-progress", {"--per-pixel-csv needs a value, got the option '--no-progress'"}},
    });
}

TEST(BadInput, AValueWithANewlineStillGivesOneLine) {
    expect_all_rejected({
        {"run --width '1\n2'", {"--width must be an integer in [6, 48], got '1\\n2'"}},
        {"ref --csv '" + temp_path("no\ndir") + "/x.csv'", {"--csv: cannot write", "no\\ndir", "does not exist"}},
        {"run --delay 'gate=1ns\nx'", {"--delay gate takes times", "1ns\\nx"}},
        // A typed option of widths or render has the same message: a tab in it is escaped too.
        {"render --surface sphere --csv x.csv --size '1\t2'", {"--size must be an integer in [8, 2048], got '1\\t2'"}},
    });
}

TEST(BadInput, LimitsAreCheckedBeforeAnythingIsBuilt) {
    // Once built the whole grid before the cap, or ended in bad_alloc (docs/robustness.md, class 9).
    const auto start = std::chrono::steady_clock::now();
    expect_all_rejected({
        {"sweep --no-progress --carry-in 0,1 --random-pairs 100000 --pixels 3..1000:10",
         {"the grid has 20000000 points, more than 10000000"}},
        {"sweep --no-progress --carry-in 0,1 --random-pairs 1000000 --pixels 3..3000:100",
         {"the grid has 60000000 points"}},
        {"sweep --no-progress --carry-in 0,1 --pixels 1000000,1000001 --psi-deg 10,20 --per-pixel-csv " +
             temp_path("pp.csv"),
         {"--per-pixel-csv: the grid has 8000004 pixel rows"}},
        // 2^22 strobes of the wrapped counter 14 plus the line itself: past the record limit.
        {"run --misuse start-without-load --counter-width 22",
         {"the run would record", "per-run record limit 4194304"}},
    });
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}
