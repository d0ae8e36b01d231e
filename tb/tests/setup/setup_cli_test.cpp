// --setup exact|device on run, ref and sweep: exact is today's output byte for byte, device loads
// the set-up unit's codes (and the scoreboard's reference uses them), bad values exit 2 on one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "tests/cli/run_binary.hpp"

using normgen::test::run_normgen;

namespace {
const std::string line = " --pixels 200 --na 0.3,0.2,0.9 --nb 0.5,-0.5,0.7 --width 20 --cos-width 20";

std::string field(const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    if (at == std::string::npos) return "";
    return text.substr(at + key.size(), text.find_first_of(" \n", at + key.size()) - at - key.size());
}

void expect_usage_error(const std::string& args, const std::string& fragment) {
    const auto r = run_normgen(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}
}  // namespace

TEST(SetupCli, ExactIsTheDefaultByteForByte) {
    for (const std::string& args :
         {"ref" + line + " --rows 5",
          std::string("sweep --forms patent,restart:16,reinsch --widths 18 --pixels 64 --no-progress")}) {
        const auto plain = run_normgen(args), exact = run_normgen(args + " --setup exact");
        ASSERT_EQ(plain.exit_code, 0) << plain.err;
        // The sweep's header names its command line; everything else is the same.
        std::string a = plain.out, b = exact.out;
        const auto strip_command = [](std::string s) {
            const auto at = s.find("# command=");
            return at == std::string::npos ? s : s.erase(at, s.find('\n', at) - at);
        };
        EXPECT_EQ(strip_command(a), strip_command(b)) << args;
        EXPECT_EQ(exact.exit_code, 0);
    }
}

TEST(SetupCli, DeviceRunsPassTheScoreboardWithTheUnitsCodes) {
    const auto exact = run_normgen("run" + line + " --rows 0");
    ASSERT_EQ(exact.exit_code, 0) << exact.err;
    // Coarse guard bits: the unit's cos phi differs from the correctly rounded one, and the
    // scoreboard still agrees, so its reference is loaded with the same codes.
    for (const std::string& model : {"pin", "tlm"}) {
        const auto device =
            run_normgen("run" + line + " --rows 0 --setup device --setup-guard-bits 0 --model " + model);
        ASSERT_EQ(device.exit_code, 0) << device.err;
        EXPECT_NE(device.out.find("result: PASS"), std::string::npos) << device.out;
        if (model == "pin") {
            EXPECT_NE(device.out.find("0 mismatches against the reference"), std::string::npos) << device.out;
            EXPECT_NE(field(device.out, "cos_code="), field(exact.out, "cos_code="));
        }
    }
    const auto fine = run_normgen("run" + line + " --rows 0 --setup device");
    ASSERT_EQ(fine.exit_code, 0) << fine.err;
    EXPECT_NE(fine.out.find("set-up: the set-up unit of docs/setup-unit.md, F=40 (21 guard bits)"), std::string::npos)
        << fine.out;
    EXPECT_EQ(exact.out.find("set-up:"), std::string::npos);
    EXPECT_EQ(field(fine.out, "cos_code="), field(exact.out, "cos_code="));  // 1/32 LSB: the nearest code here
}

TEST(SetupCli, PerPixelCsvNamesTheSetUp) {
    const std::string path = normgen::test::temp_path("device.csv");
    const auto r = run_normgen("ref" + line + " --rows 0 --setup device --setup-guard-bits 5 --csv " + path);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string csv = normgen::test::read_file(path);
    EXPECT_NE(csv.find("# code_encoding=twos_complement_raw_unsigned\n# setup=device\n# setup_guard_bits=5\n"),
              std::string::npos)
        << csv;
    std::remove(path.c_str());
}

TEST(SetupCli, SweepThroughTheUnitSaysSoAndDiffersAtCoarseGuardBits) {
    const std::string args =
        "sweep --forms patent,restart:16,reinsch-scaled:12 --widths 19 --cos-widths 16 --pixels 256 "
        "--psi-deg 30 --no-progress";
    const auto exact = run_normgen(args), device = run_normgen(args + " --setup device --setup-guard-bits 0");
    ASSERT_EQ(device.exit_code, 0) << device.err;
    EXPECT_NE(device.out.find("# setup=device\n# setup_guard_bits=0\n"), std::string::npos) << device.out;
    EXPECT_EQ(exact.out.find("# setup="), std::string::npos);
    EXPECT_NE(exact.out.substr(exact.out.find("\nform,")), device.out.substr(device.out.find("\nform,")));
}

TEST(SetupCli, BadValuesExitTwoOnOneLine) {
    expect_usage_error("ref --setup fast", "--setup must be exact or device");
    expect_usage_error("ref --setup-guard-bits 3", "--setup-guard-bits applies to --setup device only");
    expect_usage_error("run --setup device --setup-guard-bits 99", "--setup-guard-bits");
    expect_usage_error("ref --setup device --width 48 --cos-width 48", "--setup-guard-bits");
    expect_usage_error("sweep --setup sometimes --no-progress", "--setup must be exact or device");
}
