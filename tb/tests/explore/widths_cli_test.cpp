// `normgen widths` as a user runs it: the CSV contract, rows that replay through the sweep, and
// bad input (exit 2, one line).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "tests/cli/run_binary.hpp"
#include <normgen/explore/adversarial_search.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/widths_csv.hpp>

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
struct Table {
    std::vector<std::string> comments, columns;
    std::vector<std::map<std::string, std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (const char c : line) {
        if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) fields.push_back(std::exchange(field, ""));
        else field += c;
    }
    fields.push_back(field);
    return fields;
}

Table parse(const std::string& text) {
    Table t;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("# ", 0) == 0) t.comments.push_back(line.substr(2));
        else if (t.columns.empty()) t.columns = split(line);
        else {
            const auto fields = split(line);
            std::map<std::string, std::string> row;
            for (std::size_t i = 0; i < t.columns.size() && i < fields.size(); ++i) row[t.columns[i]] = fields[i];
            t.rows.push_back(row);
        }
    }
    return t;
}

std::string with_commas(std::string xyz) {
    for (char& c : xyz)
        if (c == ';') c = ',';
    return xyz;
}

TEST(WidthsCli, CsvHasTheContractColumnsAndOneRowPerFormPixelsKind) {
    const std::string csv = temp_path("widths.csv");
    const auto r = run_normgen("widths --no-progress --pixels 16,40 --forms patent,lyon --psi-max-deg 60 --csv " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Table t = parse(read_file(csv));
    for (const char* column :
         {"form", "pixels", "kind", "width", "cos_width", "rounding", "carry_in", "target_shade8_lsb",
          "bound_shade8_lsb", "worst_found_shade8_lsb", "worst_psi_deg", "worst_na", "worst_nb", "cost_ge",
          "multipliers", "adders", "register_bits", "table_bits"})
        EXPECT_NE(std::find(t.columns.begin(), t.columns.end(), column), t.columns.end()) << column;
    EXPECT_EQ(t.columns, normgen::explore::widths_columns);
    ASSERT_EQ(t.rows.size(), 8u);
    EXPECT_EQ(t.comments.at(1), "csv_version=2");
    const char* kinds[] = {"certified", "unbroken"};
    for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_EQ(t.rows[i].at("kind"), kinds[i % 2]);
    for (const auto& row : t.rows) {
        if (row.at("form") != "patent") continue;
        EXPECT_FALSE(row.at("width").empty());
        EXPECT_LE(std::stod(row.at("worst_found_shade8_lsb")), 0.5);
        if (row.at("kind") == "certified") {
            EXPECT_LE(std::stod(row.at("bound_shade8_lsb")), 0.5);
            EXPECT_LE(std::stod(row.at("worst_found_shade8_lsb")), std::stod(row.at("bound_shade8_lsb")));
        }
        EXPECT_EQ(std::count(row.at("worst_na").begin(), row.at("worst_na").end(), ';'), 2);
    }
    EXPECT_EQ(t.rows[4].at("note"), "no proven bound for this form");
}

// A row's worst line, measured again by the sweep with the row's configuration at the length
// the row names (worst_pixels), gives the row's worst error.
TEST(WidthsCli, WorstLineReplaysThroughTheSweep) {
    const auto r = run_normgen("widths --no-progress --pixels 64 --forms patent,restart:8 --psi-max-deg 20 --csv -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Table t = parse(r.out);
    ASSERT_EQ(t.rows.size(), 4u);
    for (const auto& row : t.rows) {
        EXPECT_EQ(row.at("min_pixels"), "3");
        const long long m = std::stoll(row.at("worst_pixels"));
        EXPECT_GE(m, 3);
        EXPECT_LE(m, 64);
        const std::string lines = temp_path("replay_lines.txt");
        {
            std::ofstream out(lines);
            out << with_commas(row.at("worst_na")) << ' ' << with_commas(row.at("worst_nb")) << '\n';
        }
        const auto replay =
            run_normgen("sweep --no-progress --forms " + row.at("form") + " --widths " + row.at("width") +
                        " --cos-widths " + row.at("cos_width") + " --rounding " + row.at("rounding") + " --carry-in " +
                        row.at("carry_in") + " --pixels " + std::to_string(m) + " --lines " + lines);
        ASSERT_EQ(replay.exit_code, 0) << replay.err;
        const Table s = parse(replay.out);
        ASSERT_EQ(s.rows.size(), 1u);
        EXPECT_NEAR(std::stod(s.rows[0].at("max_err_shade8_lsb")), std::stod(row.at("worst_found_shade8_lsb")), 1e-6);
    }
}

// Standard output is a table a person reads, with or without --csv FILE; --csv - keeps it pure CSV.
TEST(WidthsCli, StandardOutputIsATableUnlessTheCsvGoesThere) {
    const std::string args =
        "widths --no-progress --threads 1 --pixels 16 --forms patent,lyon --psi-max-deg 30 --target-shade8 0.5,2";
    const auto table = run_normgen(args);
    ASSERT_EQ(table.exit_code, 0) << table.err;
    EXPECT_EQ(table.out.rfind("Lines of 3..n pixels, psi 0.0..30.0 deg", 0), 0u) << table.out;
    EXPECT_EQ(table.out.find("# normgen widths csv"), std::string::npos);
    // One line per (form, n, target, kind) below the three heading lines.
    EXPECT_EQ(std::count(table.out.begin(), table.out.end(), '\n'), 3 + 2 * 2 * 2) << table.out;
    EXPECT_NE(table.out.find("none: no proven bound for this form"), std::string::npos);

    const std::string csv = temp_path("widths_table.csv");
    const auto both = run_normgen(args + " --csv " + csv);
    ASSERT_EQ(both.exit_code, 0) << both.err;
    EXPECT_EQ(both.out, table.out);
    const auto pure = run_normgen(args + " --csv -");
    ASSERT_EQ(pure.exit_code, 0) << pure.err;
    auto without_command = [](const std::string& text) { return text.substr(text.find("# target_shade8_lsb")); };
    EXPECT_EQ(without_command(pure.out), without_command(read_file(csv)));
    const Table t = parse(pure.out);
    ASSERT_EQ(t.rows.size(), 8u);
    EXPECT_NE(std::find(t.comments.begin(), t.comments.end(), "pixels_range=3..16"), t.comments.end());
    EXPECT_NE(std::find(t.comments.begin(), t.comments.end(), "target_shade8_lsb=0.5,2"), t.comments.end());
    // One certified/unbroken pair per target, in the order given; a looser target costs no more.
    EXPECT_EQ(t.rows[0].at("target_shade8_lsb"), "0.5");
    EXPECT_EQ(t.rows[2].at("target_shade8_lsb"), "2");
    EXPECT_LE(std::stod(t.rows[2].at("total_cost_ge")), std::stod(t.rows[0].at("total_cost_ge")));
    EXPECT_DOUBLE_EQ(std::stod(t.rows[0].at("patent_share")), 1.0);
}

// --min-pixels narrows the domain: a coarse restart coefficient that breaks on short spans is
// certified again when the device never draws them.
TEST(WidthsCli, MinPixelsSetsTheDomain) {
    const auto all = run_normgen("widths --no-progress --pixels 1024 --forms restart:16 --csv -");
    const auto long_only =
        run_normgen("widths --no-progress --pixels 1024 --min-pixels 1024 --forms restart:16 --csv -");
    ASSERT_EQ(all.exit_code, 0) << all.err;
    ASSERT_EQ(long_only.exit_code, 0) << long_only.err;
    const Table a = parse(all.out), b = parse(long_only.out);
    EXPECT_EQ(b.rows[0].at("min_pixels"), "1024");
    EXPECT_EQ(b.rows[0].at("worst_pixels"), "1024");
    EXPECT_LT(std::stoi(b.rows[0].at("cos_width")), std::stoi(a.rows[0].at("cos_width")));
}

// Every certified row of a widths CSV, run by the sweep on lines the search never saw (fresh random
// pairs and small-psi lines in random planes, seeds far from the search's) at random lengths
// 3..n and at n: no line above the row's bound. Returns the certified rows checked.
int replay_certified_rows(const Table& t, int pairs, std::uint64_t seed) {
    int checked = 0;
    for (const auto& row : t.rows) {
        if (row.at("kind") != "certified") continue;
        EXPECT_FALSE(row.at("bound_shade8_lsb").empty()) << row.at("form");
        if (row.at("bound_shade8_lsb").empty()) continue;
        const long long n = std::stoll(row.at("pixels"));
        const std::string lines = temp_path("fresh_lines.txt");
        {
            std::ofstream out(lines);
            out.precision(17);
            auto write = [&](const normgen::ref::Vec3& v) { out << v.x << ',' << v.y << ',' << v.z; };
            for (int k = 0; k < pairs; ++k) {
                const auto [a, b] = normgen::explore::random_pair(seed + static_cast<std::uint64_t>(k));
                write(a), out << ' ', write(b), out << '\n';
            }
            for (const auto& l : normgen::explore::random_small_psi_lines(pairs, seed, {0, 179.9}, 0))
                write(l.na), out << ' ', write(l.nb), out << '\n';
        }
        std::mt19937_64 rng(seed + static_cast<std::uint64_t>(n));
        std::uniform_real_distribution<double> log_length(std::log(3.0), std::log(static_cast<double>(n) + 1));
        std::string lengths = std::to_string(n);
        for (int i = 0; i < 4; ++i)
            lengths += "," + std::to_string(std::clamp(static_cast<long long>(std::exp(log_length(rng))), 3LL, n - 1));
        const auto replay =
            run_normgen("sweep --no-progress --forms " + row.at("form") + " --widths " + row.at("width") +
                        " --cos-widths " + row.at("cos_width") + " --rounding " + row.at("rounding") + " --carry-in " +
                        row.at("carry_in") + " --pixels " + lengths + " --lines " + lines);
        EXPECT_EQ(replay.exit_code, 0) << replay.err;
        const Table s = parse(replay.out);
        EXPECT_EQ(s.rows.size(), static_cast<std::size_t>(2 * pairs * 5));
        const double bound = std::stod(row.at("bound_shade8_lsb"));
        for (const auto& line : s.rows)
            EXPECT_LE(std::stod(line.at("max_err_shade8_lsb")), bound)
                << row.at("form") << " n " << n << " m " << line.at("pixels") << " psi " << line.at("psi_deg");
        ++checked;
    }
    return checked;
}

// --objective rate: every row with its depth, clock and rate; the answer is the fastest certified
// configuration, the look-ahead faster than the patent's loop, and the rows hold on fresh lines.
TEST(WidthsCli, RateObjectiveRowsCarryTheirRateAndHoldOnFreshLines) {
    const auto r =
        run_normgen("widths --no-progress --pixels 48 --forms patent,lookahead:2,lookahead:4 --objective rate --csv -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Table t = parse(r.out);
    ASSERT_EQ(t.rows.size(), 6u);
    EXPECT_NE(std::find(t.comments.begin(), t.comments.end(), "objective=rate"), t.comments.end());
    std::map<std::string, double> rate;
    for (const auto& row : t.rows) {
        EXPECT_GT(std::stod(row.at("depth_levels")), 0) << row.at("form");
        EXPECT_GT(std::stod(row.at("clock_mhz")), 0) << row.at("form");
        EXPECT_DOUBLE_EQ(std::stod(row.at("normals_per_s")), std::stod(row.at("clock_mhz")) * 1e6) << row.at("form");
        if (row.at("kind") == "certified") rate[row.at("form")] = std::stod(row.at("normals_per_s"));
    }
    EXPECT_GT(rate.at("lookahead:2"), rate.at("patent"));
    EXPECT_GT(rate.at("lookahead:4"), rate.at("lookahead:2"));
    EXPECT_EQ(replay_certified_rows(t, 40, 9100000), 3);
}

// The default objective is area, as before: no objective key and no rate columns in the table.
TEST(WidthsCli, AreaIsTheDefaultObjective) {
    const std::string args = "widths --no-progress --threads 1 --pixels 16 --forms patent,lookahead:2 --psi-max-deg 30";
    const auto by_default = run_normgen(args), area = run_normgen(args + " --objective area"),
               rate = run_normgen(args + " --objective rate");
    ASSERT_EQ(by_default.exit_code, 0) << by_default.err;
    EXPECT_EQ(by_default.out, area.out);
    EXPECT_EQ(by_default.out.find("normals/s"), std::string::npos);
    EXPECT_NE(rate.out.find("normals/s"), std::string::npos) << rate.out;
    const auto csv = run_normgen(args + " --csv -");
    for (const std::string& comment : parse(csv.out).comments) EXPECT_NE(comment.rfind("objective=", 0), 0u) << comment;
}

TEST(WidthsCli, BadInputExitsTwoWithOneLine) {
    const std::pair<const char*, const char*> cases[] = {
        {"", "--pixels is required"},
        {"--pixels 2", "--pixels must list integers in [3, 16384], got 2"},
        {"--pixels 64 --target-shade8 -1", "--target-shade8"},
        {"--pixels 64 --target-shade8 0.5,,1", "--target-shade8"},
        {"--pixels 64 --target-shade8 0.5,x", "--target-shade8 must list numbers in [1e-09, 255], got 'x'"},
        {"--pixels 64 --target-shade8 1,1", "--target-shade8"},
        {"--pixels 64 --target-deg 0.1,nan", "--target-deg must list numbers in [1e-12, 180], got 'nan'"},
        {"--pixels 64,16 --min-pixels 20", "--min-pixels 20 exceeds --pixels 16"},
        {"--pixels 64 --min-pixels 2", "--min-pixels"},
        {"--pixels 64 --setup-error-lsb 0.4", "--setup-error-lsb"},
        {"--pixels 64 --forms bogus", "unknown form 'bogus'"},
        {"--pixels 64 --psi-max-deg 200", "--psi-max-deg"},
        {"--pixels 64 --psi-min-deg 30 --psi-max-deg 20", "--psi-min-deg must not exceed --psi-max-deg"},
        {"--pixels 64 --threads 0", "--threads"},
        {"--pixels 64 --bogus", "--bogus"},
        {"--pixels 64 --objective speed", "--objective: 'speed' is not one of area, rate, area-per-rate"},
        {"--pixels 64 --csv /nonexistent-dir/x.csv", "--csv"},
    };
    for (const auto& [args, message] : cases) {
        const auto r = run_normgen(std::string("widths --no-progress ") + args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << args;
    }
}

TEST(WidthsCli, HelpListsTheOptions) {
    const auto r = run_normgen("widths --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* option : {"--pixels", "--target-shade8", "--target-deg", "--forms", "--psi-max-deg", "--csv",
                               "--threads", "--no-progress", "--min-pixels", "--setup-error-lsb", "--objective"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
}
}  // namespace

namespace {
// The look-ahead forms' acceptance: certified rows at n = 256 and 1024 by rate, each with depth,
// clock and rate, holding on lines the search never saw (about 3 minutes on 2 cores).
TEST(RegressionWidthsCli, LookaheadRateRowsHoldOnLinesTheyNeverSaw) {
    const auto r = run_normgen(
        "widths --no-progress --pixels 256,1024 --forms patent,lookahead:2,lookahead:4,lookahead:8 "
        "--objective rate --csv -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Table t = parse(r.out);
    ASSERT_EQ(t.rows.size(), 16u);
    for (const auto& row : t.rows) {
        ASSERT_FALSE(row.at("width").empty()) << row.at("form") << " " << row.at("kind") << ": " << row.at("note");
        EXPECT_GT(std::stod(row.at("normals_per_s")), 0);
        if (row.at("kind") == "certified") EXPECT_LE(std::stod(row.at("bound_shade8_lsb")), 0.5);
    }
    EXPECT_EQ(replay_certified_rows(t, 150, 9900000), 8);
}
}  // namespace
