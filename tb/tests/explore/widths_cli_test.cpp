// `normgen widths` as a user runs it: the CSV contract, rows that replay through the sweep, and
// bad input (exit 2, one line).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "run_binary.hpp"
#include "widths_csv.hpp"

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
    for (const char* column : {"form", "pixels", "kind", "width", "cos_width", "rounding", "carry_in", "target_shade8_lsb",
                               "bound_shade8_lsb", "worst_found_shade8_lsb", "worst_psi_deg", "worst_na", "worst_nb",
                               "cost_ge", "multipliers", "adders", "register_bits", "table_bits"})
        EXPECT_NE(std::find(t.columns.begin(), t.columns.end(), column), t.columns.end()) << column;
    EXPECT_EQ(t.columns, normgen::explore::widths_columns);
    ASSERT_EQ(t.rows.size(), 8u);
    EXPECT_EQ(t.comments.at(1), "csv_version=1");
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

// A row's worst line, measured again by the sweep with the row's configuration, gives the
// row's worst error.
TEST(WidthsCli, WorstLineReplaysThroughTheSweep) {
    const auto r = run_normgen("widths --no-progress --pixels 64 --forms patent --psi-max-deg 20");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Table t = parse(r.out);
    ASSERT_EQ(t.rows.size(), 2u);
    for (const auto& row : t.rows) {
        const std::string lines = temp_path("replay_lines.txt");
        {
            std::ofstream out(lines);
            out << with_commas(row.at("worst_na")) << ' ' << with_commas(row.at("worst_nb")) << '\n';
        }
        const auto replay = run_normgen("sweep --no-progress --forms patent --widths " + row.at("width") + " --cos-widths " +
                                        row.at("cos_width") + " --rounding " + row.at("rounding") + " --carry-in " +
                                        row.at("carry_in") + " --pixels 64 --lines " + lines);
        ASSERT_EQ(replay.exit_code, 0) << replay.err;
        const Table s = parse(replay.out);
        ASSERT_EQ(s.rows.size(), 1u);
        EXPECT_NEAR(std::stod(s.rows[0].at("max_err_shade8_lsb")), std::stod(row.at("worst_found_shade8_lsb")), 1e-6);
    }
}

TEST(WidthsCli, BadInputExitsTwoWithOneLine) {
    const std::pair<const char*, const char*> cases[] = {
        {"", "--pixels is required"},
        {"--pixels 2", "--pixels must list integers in [3, 16384], got 2"},
        {"--pixels 64 --target-shade8 -1", "--target-shade8"},
        {"--pixels 64 --forms bogus", "unknown form 'bogus'"},
        {"--pixels 64 --psi-max-deg 200", "--psi-max-deg"},
        {"--pixels 64 --psi-min-deg 30 --psi-max-deg 20", "--psi-min-deg must not exceed --psi-max-deg"},
        {"--pixels 64 --threads 0", "--threads"},
        {"--pixels 64 --bogus", "--bogus"},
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
    for (const char* option : {"--pixels", "--target-shade8", "--target-deg", "--forms", "--psi-max-deg", "--csv", "--threads",
                               "--no-progress"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
}
}  // namespace
