// --quiet, the "wrote" lines on standard error, and FST waveforms through GTKWave's vcd2fst.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
bool exists(const std::string& path) {
    struct stat s {};
    return stat(path.c_str(), &s) == 0;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Quiet, DropsTheReportAndKeepsErrorsAndExitCodes) {
    const auto pass = run_normgen("run --pixels 8 --quiet");
    EXPECT_EQ(pass.exit_code, 0) << pass.err;
    EXPECT_EQ(pass.out, "");
    const auto fail = run_normgen("run --variant patent --pixels 8 --quiet");
    EXPECT_EQ(fail.exit_code, 1);
    EXPECT_EQ(fail.out, "");
    EXPECT_TRUE(has(fail.err, "Error: normgen/handshake")) << fail.err;
    const auto bad = run_normgen("run --width 5 --quiet");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_EQ(bad.err, "normgen run: error: --width must be an integer in [6, 48], got 5\n");
    for (const char* command :
         {"ref --pixels 8 --quiet", "compare --lines 2 --max-pixels 8 --quiet", "run --model tlm --pixels 8 --quiet"}) {
        const auto r = run_normgen(command);
        EXPECT_EQ(r.exit_code, 0) << command << r.err;
        EXPECT_EQ(r.out, "") << command;
    }
    // The CSV on standard output is data, not the report: it stays.
    const auto csv = run_normgen("ref --pixels 5 --csv - --quiet");
    EXPECT_EQ(csv.out.rfind("# normgen line csv", 0), 0u) << csv.out;
}

TEST(WrittenFiles, EachIsNamedOnStandardErrorUnlessQuiet) {
    const std::string csv = temp_path("named.csv"), vcd = temp_path("named");
    const auto r = run_normgen("run --pixels 8 --rows 0 --csv " + csv + " --vcd " + vcd);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const std::string& path : {csv, vcd + ".vcd", vcd + ".gtkw"})
        EXPECT_TRUE(has(r.err, "normgen: wrote " + path + "\n")) << path << "\n" << r.err;
    const auto quiet = run_normgen("run --pixels 8 --quiet --csv " + csv + " --vcd " + vcd);
    ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");
    EXPECT_FALSE(has(run_normgen("ref --pixels 5 --csv -").err, "wrote"));  // standard output is no file
}

TEST(Fst, RunWritesFstThroughVcd2fstAndASessionForIt) {
    const std::string fst = temp_path("wave.fst"), gtkw = temp_path("wave.gtkw");
    const auto r = run_normgen("run --pixels 8 --rows 0 --vcd " + fst);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string data = read_file(fst);
    ASSERT_GT(data.size(), 16u);
    EXPECT_EQ(data[0], '\0');  // the FST header block; a VCD starts with '$'
    EXPECT_TRUE(has(read_file(gtkw), "[dumpfile] \"" + fst + "\"")) << read_file(gtkw).substr(0, 200);
    EXPECT_FALSE(exists(fst + ".vcd"));
    EXPECT_TRUE(has(r.err, "normgen: wrote " + fst + "\n")) << r.err;
    // fst2vcd, GTKWave's inverse, reads the pins back.
    const std::string back = temp_path("back.vcd");
    ASSERT_EQ(std::system(("fst2vcd " + fst + " > " + back + " 2>/dev/null").c_str()), 0);
    EXPECT_TRUE(has(read_file(back), "pin_34_valid"));
}

TEST(Fst, WithoutVcd2fstIsBadInputBeforeAnyWork) {
    const std::string fst = temp_path("none.fst"), err = temp_path("none.err");
    const int status = std::system(
        ("PATH=/nonexistent " NORMGEN_BINARY " run --pixels 8 --vcd " + fst + " >/dev/null 2>" + err).c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_TRUE(has(read_file(err), "normgen run: error: --vcd FILE.fst needs GTKWave's vcd2fst")) << read_file(err);
    EXPECT_FALSE(exists(fst));
    EXPECT_FALSE(exists(temp_path("none.gtkw")));
}
}  // namespace
