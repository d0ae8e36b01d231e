// The lane engine against the patent form run one point at a time into LineMetrics: every
// summary value equal, as a double, on random and edge configurations and lines.
#include <gtest/gtest.h>

#include <random>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/lane_engine.hpp>
#include <normgen/explore/sweep.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
void expect_same(const LineSummary& got, const LineSummary& want, const ref::ArithConfig& a) {
    const std::string where = "W=" + std::to_string(a.width) + " C=" + std::to_string(a.cos_width) + " " +
                              ref::to_string(a.rounding) + " cin=" + std::to_string(a.carry_in);
    EXPECT_EQ(got.max_angle_deg, want.max_angle_deg) << where;
    EXPECT_EQ(got.rms_angle_deg, want.rms_angle_deg) << where;
    EXPECT_EQ(got.max_err_lsb, want.max_err_lsb) << where;
    EXPECT_EQ(got.max_err_shade8_lsb, want.max_err_shade8_lsb) << where;
    EXPECT_EQ(got.max_norm_err, want.max_norm_err) << where;
    EXPECT_EQ(got.first_pixel_over_threshold, want.first_pixel_over_threshold) << where;
    EXPECT_EQ(got.overflow_count, want.overflow_count) << where;
    EXPECT_EQ(got.pixels, want.pixels) << where;
}

// `points` (at most lane_count) on one line, through the lanes and one by one.
int check_lanes(const LinePoint& line_point, const std::vector<FormPoint>& points, double threshold) {
    const ref::LineSetup setup = line_setup(line_point);
    const IdealLine ideal(setup);
    const LineInput line{setup, ideal};
    std::vector<const FormPoint*> ptrs;
    for (const auto& p : points) ptrs.push_back(&p);
    for (const LaneIsa isa : {LaneIsa::baseline, LaneIsa::avx2, LaneIsa::avx512}) {
        LineSummary got[lane_count];
        run_patent_lanes(line, ptrs.data(), static_cast<int>(points.size()), threshold, got, isa);
        for (std::size_t k = 0; k < points.size(); ++k)
            expect_same(got[k], run_point(line, points[k], threshold, false).summary, points[k].arith);
    }
    return static_cast<int>(points.size());
}

LinePoint psi_line(long long pixels, double psi_deg) {
    LinePoint l;
    l.pixels = pixels;
    l.psi_deg = psi_deg;
    l.na = psi_line_start();
    l.nb = psi_line_end(psi_deg);
    return l;
}

FormPoint patent_point(const Form* patent, int w, int c, ref::Rounding r, int cin) {
    FormPoint p;
    p.form = patent;
    p.arith.width = w;
    p.arith.cos_width = c;
    p.arith.rounding = r;
    p.arith.carry_in = cin;
    p.arith.validate();
    return p;
}
}  // namespace

TEST(LaneEngine, EligibleOnlyForThePatentFormWithA64BitStep) {
    const auto forms = parse_forms("patent,restart:16,reinsch");
    EXPECT_TRUE(lane_eligible(patent_point(forms[0].get(), 48, 13, ref::Rounding::nearest, 1)));   // W + C = 61
    EXPECT_FALSE(lane_eligible(patent_point(forms[0].get(), 48, 14, ref::Rounding::nearest, 1)));  // 62: 128-bit
    EXPECT_FALSE(lane_eligible(patent_point(forms[1].get(), 16, 16, ref::Rounding::nearest, 1)));
    EXPECT_FALSE(lane_eligible(patent_point(forms[2].get(), 16, 16, ref::Rounding::nearest, 1)));
}

TEST(LaneEngine, EqualsThePatentFormOnRandomConfigurationsAndLines) {
    const auto forms = parse_forms("patent");
    std::mt19937_64 rng(14);
    int checked = 0;
    for (int round = 0; round < 120; ++round) {
        LinePoint line;
        line.pixels = 3 + static_cast<long long>(rng() % 400);
        if (round % 3 == 0) {
            line = psi_line(line.pixels, static_cast<double>(rng() % 1800) / 10);
        } else {
            std::tie(line.na, line.nb) = random_pair(rng());
        }
        const int count = 1 + static_cast<int>(rng() % lane_count);  // partial batches too
        std::vector<FormPoint> points;
        while (static_cast<int>(points.size()) < count) {
            const int w = 6 + static_cast<int>(rng() % 43), c = 6 + static_cast<int>(rng() % 43);
            if (w + c > 61) continue;
            points.push_back(patent_point(forms[0].get(), w, c,
                                          rng() % 2 ? ref::Rounding::nearest : ref::Rounding::truncate,
                                          static_cast<int>(rng() % 2)));
        }
        checked += check_lanes(line, points, 0.01 + static_cast<double>(rng() % 100) / 10);
    }
    EXPECT_GT(checked, 400);
}

TEST(LaneEngine, EqualsThePatentFormAtTheEdges) {
    const auto forms = parse_forms("patent");
    // Widest and narrowest steps, registers that wrap (W small, C large), both roundings and carries.
    const std::vector<std::pair<int, int>> widths{{48, 13}, {13, 48}, {6, 6}, {6, 48}, {30, 31}, {24, 24}, {40, 21}};
    const std::vector<double> psis{0, 1e-4, 0.01, 1, 45, 90, 179.9};
    const std::vector<long long> pixels{3, 4, 256, 2000};
    for (const auto& [w, c] : widths) {
        std::vector<FormPoint> points;
        for (const auto r : {ref::Rounding::truncate, ref::Rounding::nearest})
            for (const int cin : {0, 1}) points.push_back(patent_point(forms[0].get(), w, c, r, cin));
        for (const double psi : psis)
            for (const long long n : pixels) check_lanes(psi_line(n, psi), points, 0.5);
    }
}

TEST(LaneEngine, SweepWithLanesEqualsSweepOneByOne) {
    SweepGrid grid;
    grid.forms = parse_forms("patent,restart:5");
    grid.widths = {8, 14, 23, 30, 47};
    grid.cos_widths = {7, 14, 24, 31};  // W + C = 78 at most: some points take the 128-bit step
    grid.roundings = {ref::Rounding::truncate, ref::Rounding::nearest};
    grid.carry_ins = {0, 1};
    grid.pixels = {3, 100};
    grid.psi_deg = {0, 7, 150};
    const auto lines = make_lines(grid);
    const auto points = make_form_points(grid);
    SweepOptions lanes, one_by_one;
    lanes.threads = 2;
    one_by_one.lane_engine = false;
    const auto a = run_sweep(lines, points, lanes), b = run_sweep(lines, points, one_by_one);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        expect_same(a[k].summary, b[k].summary, points[k / lines.size()].arith);
        EXPECT_EQ(a[k].cost.register_bits, b[k].cost.register_bits);
        EXPECT_EQ(a[k].cost.multiplier_cells, b[k].cost.multiplier_cells);
    }
}
