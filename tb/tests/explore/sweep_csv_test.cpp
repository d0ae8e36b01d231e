// The sweep CSV: the documented columns (docs/exploration.md is the contract), one row per grid
// point in order, the axes a form does not use left empty, and output independent of threads.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/sweep_csv.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    return cells;
}

struct Csv {
    std::vector<std::string> comments, columns;
    std::vector<std::map<std::string, std::string>> rows;
};

Csv parse(const std::string& text) {
    Csv csv;
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("# ", 0) == 0) {
            csv.comments.push_back(line.substr(2));
        } else if (csv.columns.empty()) {
            csv.columns = split(line);
        } else {
            const auto cells = split(line);
            EXPECT_EQ(cells.size(), csv.columns.size()) << line;
            std::map<std::string, std::string> row;
            for (std::size_t i = 0; i < cells.size() && i < csv.columns.size(); ++i) row[csv.columns[i]] = cells[i];
            csv.rows.push_back(row);
        }
    }
    return csv;
}

// The column names of a `| name | ... |` table that follows `heading` in docs/exploration.md.
std::vector<std::string> documented_columns(const std::string& heading) {
    std::ifstream doc(std::string(NORMGEN_SOURCE_DIR) + "/docs/exploration.md");
    std::vector<std::string> names;
    bool in_section = false;
    for (std::string line; std::getline(doc, line);) {
        if (line.rfind("#", 0) == 0) in_section = line.find(heading) != std::string::npos;
        if (!in_section || line.rfind("| `", 0) != 0) continue;
        const std::size_t end = line.find('`', 3);
        names.push_back(line.substr(3, end - 3));
    }
    return names;
}

struct Sweep {
    SweepGrid grid;
    std::vector<LinePoint> lines;
    std::vector<FormPoint> points;
    std::vector<SweepResult> results;
};

Sweep tiny_sweep(int threads, bool trace) {
    Sweep s;
    s.grid.forms = parse_forms("patent,lyon,deering:32,slerp");
    s.grid.widths = {12, 20};
    s.grid.cos_widths = {10, 14, 18};
    s.grid.roundings = {ref::Rounding::truncate, ref::Rounding::nearest};
    s.grid.pixels = {16, 40};
    s.grid.random_pairs = 3;
    s.grid.seed = 42;
    s.lines = make_lines(s.grid);
    s.points = make_form_points(s.grid);
    SweepOptions options;
    options.threads = threads;
    options.trace_pixels = trace;
    s.results = run_sweep(s.lines, s.points, options);
    return s;
}

std::string summary_text(const Sweep& s) {
    std::ostringstream out;
    write_summary_csv(out, s.lines, s.points, s.results, {{"command", "test"}});
    return out.str();
}
}  // namespace

TEST(SweepCsv, ColumnsAreTheDocumentedContract) {
    EXPECT_EQ(documented_columns("Summary CSV columns"), summary_columns);
    EXPECT_EQ(documented_columns("Per-pixel CSV columns"), per_pixel_columns);
    const Csv csv = parse(summary_text(tiny_sweep(2, false)));
    EXPECT_EQ(csv.columns, summary_columns);
    EXPECT_EQ(csv.comments.at(0), "normgen sweep summary csv");
    EXPECT_EQ(csv.comments.at(1), "csv_version=3");
    EXPECT_EQ(csv.comments.at(2), "command=test");
}

TEST(SweepCsv, OneRowPerGridPointWithUnusedAxesEmpty) {
    const Sweep s = tiny_sweep(2, false);
    const Csv csv = parse(summary_text(s));
    // patent: 2 W x 3 C x 2 rounding x 2 carry-in; lyon: 2 W x 2 rounding; deering: 2 x 3 x 2; slerp: 2 W.
    const std::size_t configs = 24 + 4 + 12 + 2;
    ASSERT_EQ(csv.rows.size(), configs * 2 * 3);
    std::map<std::string, int> per_form;
    for (const auto& row : csv.rows) {
        const std::string& form = row.at("form");
        ++per_form[form];
        EXPECT_EQ(row.at("cos_width").empty(), form == "lyon" || form == "slerp") << form;
        EXPECT_EQ(row.at("carry_in").empty(), form != "patent") << form;
        EXPECT_EQ(row.at("rounding").empty(), form == "slerp") << form;
        EXPECT_FALSE(row.at("pair_seed").empty());
        const long long seed = std::stoll(row.at("pair_seed"));
        EXPECT_TRUE(seed >= 42 && seed < 45);
        const int w = std::stoi(row.at("width"));
        if (form == "patent") {
            EXPECT_EQ(std::stoll(row.at("register_bits")), 6 * w + std::stoi(row.at("cos_width")));
        }
        if (form == "deering:32") {
            EXPECT_EQ(std::stoll(row.at("table_bits")), 32 * std::stoll(row.at("cos_width")));
        }
        EXPECT_GE(std::stoll(row.at("overflow_count")), 0);
        for (const char* column :
             {"max_angle_deg", "rms_angle_deg", "max_err_lsb", "max_err_shade8_lsb", "max_norm_err"})
            EXPECT_GE(std::stod(row.at(column)), 0.0) << column;
        EXPECT_LE(std::stod(row.at("rms_angle_deg")), std::stod(row.at("max_angle_deg")) * (1 + 1e-9));
    }
    EXPECT_EQ(per_form["patent"], 24 * 6);
    EXPECT_EQ(per_form["slerp"], 2 * 6);
}

TEST(SweepCsv, OutputDoesNotDependOnThreadCount) {
    EXPECT_EQ(summary_text(tiny_sweep(1, false)), summary_text(tiny_sweep(3, false)));
}

TEST(SweepCsv, PerPixelRowsAgreeWithTheSummary) {
    const Sweep s = tiny_sweep(2, true);
    std::ostringstream out;
    write_per_pixel_csv(out, s.lines, s.points, s.results, {});
    const Csv pixels = parse(out.str());
    EXPECT_EQ(pixels.columns, per_pixel_columns);
    const Csv summary = parse(summary_text(s));
    std::size_t row = 0;
    for (const auto& point : summary.rows) {
        const long long n = std::stoll(point.at("pixels"));
        double max_lsb = 0;
        for (long long t = 0; t < n; ++t, ++row) {
            const auto& px = pixels.rows.at(row);
            EXPECT_EQ(px.at("form"), point.at("form"));
            EXPECT_EQ(px.at("pair_seed"), point.at("pair_seed"));
            EXPECT_EQ(std::stoll(px.at("t")), t);
            max_lsb = std::max(max_lsb, std::stod(px.at("err_lsb")));
        }
        EXPECT_NEAR(max_lsb, std::stod(point.at("max_err_lsb")), 1e-9 * max_lsb);
    }
    EXPECT_EQ(row, pixels.rows.size());
}
