// The set-up unit's cost formula (model/explore/setup_unit_cost) against Yosys on its generated
// Verilog (tools/synth_setup.py, tools/synth.py's gate table): each block and the whole unit within
// 15 %, at four configurations (three fitted, F = 28 / L = 12 held out). Prints docs/setup-unit.md's table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <normgen/explore/setup_unit_cost.hpp>
#include <normgen/rtl/setup_unit_verilog.hpp>

using namespace normgen;

TEST(SetupUnitSynthesisRegression, FormulaWithinFifteenPercentOfYosys) {
    struct Config {
        int frac_bits, counter_bits;
    };
    const std::vector<Config> configs{{18, 16}, {28, 12}, {36, 16}, {49, 16}};
    char pattern[] = "/tmp/normgen-setup-synth-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    const std::filesystem::path dir(pattern);
    std::string command = std::string(NORMGEN_PYTHON) + " " + NORMGEN_SYNTH_SETUP + " --work " +
                          (dir / "work").string() + " --csv " + (dir / "synth.csv").string();
    for (const Config& c : configs) {
        const std::string tag = "F" + std::to_string(c.frac_bits) + "L" + std::to_string(c.counter_bits);
        std::ofstream(dir / (tag + ".v"))
            << rtl::setup_unit_verilog(ref::setup_unit_widths(c.frac_bits, 0, c.counter_bits));
        command += " --verilog " + tag + "=" + (dir / (tag + ".v")).string();
    }
    ASSERT_EQ(std::system((command + " 2>/dev/null").c_str()), 0) << command;
    std::ifstream csv(dir / "synth.csv");
    std::string row;
    std::getline(csv, row);  // config,setup_cordic_ge,setup_divider_ge,setup_multiplier_ge,setup_unit_ge,depth
    std::printf("| F | L | block | Yosys GE | formula GE | formula / Yosys |\n|---|---|---|---|---|---|\n");
    for (const Config& c : configs) {
        ASSERT_TRUE(std::getline(csv, row));
        std::istringstream fields(row);
        std::string tag, cell;
        std::getline(fields, tag, ',');
        const int n = c.frac_bits + 1;
        const double formula[] = {explore::cordic_core_items(c.frac_bits, n).ge(),
                                  explore::divider_items(c.frac_bits, c.counter_bits).ge(),
                                  explore::multiplier_items(c.frac_bits, c.counter_bits).ge(),
                                  explore::setup_unit_rtl_items(c.frac_bits, n, c.counter_bits).ge()};
        const char* names[] = {"CORDIC core", "divider", "multiplier", "whole unit"};
        for (int b = 0; b < 4; ++b) {
            ASSERT_TRUE(std::getline(fields, cell, ','));
            const double yosys = std::stod(cell);
            std::printf("| %d | %d | %s | %.0f | %.0f | %.3f |\n", c.frac_bits, c.counter_bits, names[b], yosys,
                        formula[b], formula[b] / yosys);
            EXPECT_NEAR(formula[b] / yosys, 1.0, 0.15) << tag << " " << names[b];
        }
    }
    std::filesystem::remove_all(dir);
}
