// Delays long against the clock (docs/robustness.md, reliability round 2, class 1): the timing checker once lost a register's
// write edge when the clock fell between the edge and the register storing (one delta later)
// and wrote through a dangling reference. Such runs must end in exit 1 with the findings.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_binary.hpp"

using normgen::test::run_normgen;

TEST(LongDelays, DelaysLongerThanTheClockFailTheChecksWithoutCrashing) {
    for (const std::string args :
         {"run --rows 0 --delay gate=100ns --pixels 4", "run --rows 0 --delay gate=1us --pixels 16",
          "run --rows 0 --delays typical --clock-ns 10", "run --rows 0 --delays typical --clock-ns 30",
          "run --rows 0 --delays typical --clock-ns 0.002"}) {
        const auto r = run_normgen(args);
        EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
        EXPECT_NE(r.out.find("result: FAIL"), std::string::npos) << args;
        EXPECT_NE(r.out.find("OP10 race"), std::string::npos) << args << ": the timing report is complete";
    }
}
