// Fixed-point wraps reported with the pixel and the block (docs/robustness.md): W = 8 with the
// patent's carry-in 0 and truncation drifts until the multipliers and adders wrap; the model
// keeps the wrap and the scoreboard, the report and the CSV's overflow_blocks column say where.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
const std::string drifting_line = "--width 8 --carry-in 0 --rounding truncate --pixels 40";

struct Row {
    long long t;
    bool overflow;
    std::string blocks;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

// The rows of a line CSV, checking the column contract on the way.
std::vector<Row> read_rows(const std::string& path) {
    std::istringstream in(read_file(path));
    std::vector<Row> rows;
    bool header = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        if (!header) {
            EXPECT_EQ(line,
                      "t,x_code,y_code,z_code,x,y,z,ideal_x,ideal_y,ideal_z,angle_err_deg,max_err_lsb,norm_err,"
                      "overflow,in_line,overflow_blocks,err_shade8_lsb");
            header = true;
            continue;
        }
        const auto cells = split(line);
        EXPECT_EQ(cells.size(), 17u) << line;
        if (cells.size() != 17) continue;
        rows.push_back({std::stoll(cells[0]), cells[13] == "1", cells[15]});
    }
    return rows;
}

std::string with_commas(std::string blocks) {
    for (char& c : blocks)
        if (c == ';') c = ',';
    return blocks;
}
}  // namespace

TEST(OverflowReport, NamesThePixelAndTheBlockInTheReportAndTheCsv) {
    const std::string csv = temp_path("overflow.csv");
    const auto r = run_normgen("run " + drifting_line + " --rows 100 --csv " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;  // pin model and reference wrap alike: no mismatch
    const auto rows = read_rows(csv);
    ASSERT_EQ(rows.size(), 2u + 38u);

    const Row* first_wrap = nullptr;
    const Row* first_wrong = nullptr;
    bool harmless_wrap = false;
    for (const auto& row : rows) {
        EXPECT_TRUE(!row.overflow || !row.blocks.empty()) << "t=" << row.t << ": a wrong normal names its blocks";
        if (!row.blocks.empty() && !first_wrap) first_wrap = &row;
        if (row.overflow && !first_wrong) first_wrong = &row;
        harmless_wrap |= !row.overflow && !row.blocks.empty();
        for (const auto& block : split(with_commas(row.blocks)))
            EXPECT_TRUE(block == "adder_1" || block == "adder_5" || block == "adder_9" || block == "multiplier_2" ||
                        block == "multiplier_6" || block == "multiplier_10")
                << "t=" << row.t << ": " << block;
    }
    ASSERT_NE(first_wrong, nullptr) << "this configuration must really overflow";
    EXPECT_TRUE(harmless_wrap) << "a product wrap the adder undoes is reported too";
    EXPECT_TRUE(rows[0].blocks.empty() && rows[1].blocks.empty()) << "the loaded N(0), N(1) never wrap";

    const std::string first =
        "first at pixel t=" + std::to_string(first_wrap->t) + " (" + with_commas(first_wrap->blocks) + ")";
    EXPECT_NE(r.out.find(first), std::string::npos) << first << "\n" << r.out;
    const std::string warning = "overflow: pixel t=" + std::to_string(first_wrong->t) + ": " +
                                with_commas(first_wrong->blocks) + " wrapped at W=8";
    EXPECT_NE(r.err.find(warning), std::string::npos) << warning;  // findings are on stderr
    EXPECT_NE(r.out.find("OVERFLOW " + with_commas(first_wrong->blocks)), std::string::npos)
        << "the printed rows mark the wrong normal with its blocks";
}

TEST(OverflowReport, PinModelAndReferenceNameTheSameBlocks) {
    const std::string pin = temp_path("pin.csv"), ref = temp_path("ref.csv");
    ASSERT_EQ(run_normgen("run " + drifting_line + " --rows 0 --csv " + pin).exit_code, 0);
    ASSERT_EQ(run_normgen("ref " + drifting_line + " --rows 0 --csv " + ref).exit_code, 0);
    const auto a = read_rows(pin), b = read_rows(ref);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].t, b[i].t);
        EXPECT_EQ(a[i].overflow, b[i].overflow) << "t=" << a[i].t;
        EXPECT_EQ(a[i].blocks, b[i].blocks) << "t=" << a[i].t;
    }
}

TEST(OverflowReport, ACleanLineHasNoWrapAnywhere) {
    const std::string csv = temp_path("clean.csv");
    const auto r = run_normgen("run --pixels 40 --rows 0 --csv " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("wraps: 0 wrong components, 0 products, 0 sums\n"), std::string::npos) << r.out;
    for (const auto& row : read_rows(csv)) {
        EXPECT_FALSE(row.overflow) << row.t;
        EXPECT_EQ(row.blocks, "") << row.t;
    }
}
