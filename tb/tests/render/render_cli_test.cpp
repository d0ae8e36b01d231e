// `normgen render` as a user runs it: the CSV contract (docs/render.md) and bad input.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/run_binary.hpp"

using normgen::test::read_file;
using normgen::test::run_normgen;
using normgen::test::temp_path;

namespace {
struct RenderCsv {
    std::map<std::string, std::string> header;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;

    std::size_t column(const std::string& name) const {
        const auto found = std::find(columns.begin(), columns.end(), name);
        EXPECT_NE(found, columns.end()) << "no column " << name;
        return static_cast<std::size_t>(found - columns.begin());
    }
    double number(std::size_t row, const std::string& name) const { return std::stod(rows[row][column(name)]); }
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

RenderCsv render(const std::string& options) {
    const std::string path = temp_path("render.csv");
    const auto r = run_normgen("render " + options + " --csv " + path);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    RenderCsv csv;
    std::stringstream in(read_file(path));
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("# ", 0) == 0) {
            const auto equals = line.find('=');
            EXPECT_NE(equals, std::string::npos) << line;
            csv.header[line.substr(2, equals - 2)] = line.substr(equals + 1);
        } else if (csv.columns.empty()) {
            csv.columns = split(line);
        } else {
            csv.rows.push_back(split(line));
            EXPECT_EQ(csv.rows.back().size(), csv.columns.size()) << line;
        }
    }
    return csv;
}

bool exists(const std::string& path) {
    struct stat s {};
    return stat(path.c_str(), &s) == 0;
}
}  // namespace

TEST(RenderCli, CsvContract) {
    const RenderCsv csv = render(
        "--surface sphere --size 40 --width 20 --cos-width 22 --rounding truncate --carry-in 1 "
        "--specular-exp 8");
    for (const auto& [key, value] : std::map<std::string, std::string>{{"csv_version", "1"},
                                                                       {"surface", "sphere"},
                                                                       {"size", "40"},
                                                                       {"model", "ref"},
                                                                       {"form", "patent"},
                                                                       {"width", "20"},
                                                                       {"cos_width", "22"},
                                                                       {"rounding", "truncate"},
                                                                       {"carry_in", "1"},
                                                                       {"specular_exp", "8"}})
        EXPECT_EQ(csv.header.count(key) ? csv.header.at(key) : "(missing)", value) << key;
    const std::vector<std::string> leading = {"px", "py"};
    ASSERT_GE(csv.columns.size(), 2u);
    EXPECT_EQ(std::vector<std::string>(csv.columns.begin(), csv.columns.begin() + 2), leading);
    ASSERT_FALSE(csv.rows.empty());
    EXPECT_EQ(std::to_string(csv.rows.size()), csv.header.at("covered_pixels"));
    double worst = 0;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        for (const char* shade : {"shade_truth", "shade_exact", "shade_device"}) {
            EXPECT_GE(csv.number(i, shade), 0);
            EXPECT_LE(csv.number(i, shade), 255);
        }
        EXPECT_NEAR(csv.number(i, "err_shade8_lsb"),
                    std::fabs(csv.number(i, "shade_device") - csv.number(i, "shade_exact")), 2e-6);
        worst = std::max(worst, csv.number(i, "err_shade8_lsb"));
        EXPECT_GE(csv.number(i, "px"), 0);
        EXPECT_LT(csv.number(i, "px"), 40);
        EXPECT_GE(csv.number(i, "py"), 0);
        EXPECT_LT(csv.number(i, "py"), 40);
    }
    EXPECT_NEAR(std::stod(csv.header.at("max_err_shade8_lsb")), worst, 1e-5);
}

// A mesh has no analytic normal: shade_truth is empty, and an axis the form does not use is too.
TEST(RenderCli, MeshHasNoTruthAndUnusedAxesAreEmpty) {
    const RenderCsv csv = render("--surface icosphere --size 24 --form linear-renorm");
    ASSERT_FALSE(csv.rows.empty());
    for (const auto& row : csv.rows) EXPECT_EQ(row[csv.column("shade_truth")], "");
    EXPECT_EQ(csv.header.at("cos_width"), "");
    EXPECT_EQ(csv.header.at("carry_in"), "");
    EXPECT_EQ(csv.header.at("truth"), "none (a mesh)");
}

// docs/render.md: the reference arithmetic, the TLM model and the pin-level model give the same device
// shade at every pixel, at widths where the device's error is large (so a difference would show).
TEST(RenderCli, ModelsGiveIdenticalDeviceShades) {
    for (const char* surface : {"torus", "bulb"}) {
        const std::string options = std::string("--surface ") + surface + " --size 64 --width 14 --cos-width 15";
        const RenderCsv ref = render(options + " --model ref");
        ASSERT_GT(ref.rows.size(), 500u);
        EXPECT_GT(std::stod(ref.header.at("max_err_shade8_lsb")), 1.0) << "widths too generous to tell models apart";
        for (const char* model : {"tlm", "pin"}) {
            const RenderCsv simulated = render(options + " --model " + model);
            EXPECT_EQ(simulated.header.at("model"), model);
            ASSERT_EQ(simulated.rows.size(), ref.rows.size()) << model;
            for (std::size_t i = 0; i < ref.rows.size(); ++i) {
                for (const char* column : {"px", "py", "shade_device", "err_normal_shade8_lsb"})
                    ASSERT_EQ(simulated.rows[i][simulated.column(column)], ref.rows[i][ref.column(column)])
                        << surface << " " << model << " row " << i << " " << column;
            }
        }
    }
}

TEST(RenderCli, BadInputExits2WithOneLineAndNoFile) {
    const std::string path = temp_path("rejected.csv");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--surface sphere --size 7", "--size"},
        {"--surface sphere --size 4000", "--size"},
        {"--surface cube --size 32", "--surface must be one of"},
        {"--size 32", "--surface"},
        {"--surface sphere", "--size"},
        {"--surface sphere --size 32 --width 5", "--width must be an integer in [6, 48], got 5"},
        {"--surface sphere --size 32 --cos-width 49", "--cos-width"},
        {"--surface sphere --size 32 --width abc", "--width"},
        {"--surface sphere --size 32 --form nope", "--form: unknown form 'nope'"},
        {"--surface sphere --size 32 --form restart:1", "--form"},
        {"--surface sphere --size 32 --rounding up", "--rounding"},
        {"--surface sphere --size 32 --carry-in 2", "--carry-in"},
        {"--surface sphere --size 600 --model pin", "--size must be at most 512 with --model pin"},
        {"--surface sphere --size 32 --model tlm --form reinsch", "--model tlm simulates the patent's device"},
        {"--surface sphere --size 32 --model gate", "--model must be ref, pin or tlm"},
        {"--surface sphere --size 32 --specular-exp 0", "--specular-exp"},
        {"--surface sphere --size 32 --frobnicate 1", "--frobnicate"},
    };
    for (const auto& [options, fragment] : cases) {
        const auto r = run_normgen("render " + options + " --csv " + path);
        EXPECT_EQ(r.exit_code, 2) << options << "\n" << r.err;
        EXPECT_EQ(r.err.rfind("normgen render: error: ", 0), 0u) << options << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << options << ": " << r.err;
        EXPECT_NE(r.err.find(fragment), std::string::npos) << options << ": " << r.err;
        EXPECT_EQ(r.out, "") << options;
        EXPECT_FALSE(exists(path)) << options << ": a rejected run wrote its CSV";
    }
    const auto r = run_normgen("render --surface sphere --size 32 --csv /nonexistent-dir/x.csv");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--csv"), std::string::npos) << r.err;
}

TEST(RenderCli, HelpListsTheOptions) {
    const auto r = run_normgen("render --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* option : {"--surface", "--size", "--form", "--width", "--cos-width", "--rounding", "--carry-in",
                               "--model", "--specular-exp", "--csv"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
}
