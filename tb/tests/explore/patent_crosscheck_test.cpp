// The sweep's patent form against ref::reference_line, code for code, on a sample of the grid,
// and through the threaded engine as well as directly.
#include <gtest/gtest.h>

#include <random>

#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/reference_line.hpp>
#include <normgen/explore/sweep.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
struct Sample {
    ref::ArithConfig arith;
    LinePoint line;
};

// A deterministic sample across widths, roundings, carry-ins, lengths, angles and random pairs.
std::vector<Sample> grid_sample() {
    std::mt19937_64 rng(11);
    const std::vector<int> widths{6, 8, 12, 16, 20, 24, 32, 40, 48};
    const std::vector<long long> pixels{3, 4, 17, 64, 256, 1000};
    const std::vector<double> psis{0, 0.01, 1, 45, 90, 170, 179.9};
    std::vector<Sample> samples;
    for (int k = 0; k < 160; ++k) {
        Sample s;
        s.arith.width = widths[rng() % widths.size()];
        s.arith.cos_width = widths[rng() % widths.size()];
        s.arith.rounding = rng() % 2 ? ref::Rounding::nearest : ref::Rounding::truncate;
        s.arith.carry_in = static_cast<int>(rng() % 2);
        s.line.pixels = pixels[rng() % pixels.size()];
        if (k % 2) {
            s.line.psi_deg = psis[rng() % psis.size()];
            s.line.na = psi_line_start();
            s.line.nb = psi_line_end(s.line.psi_deg);
        } else {
            std::tie(s.line.na, s.line.nb) = random_pair(rng());
        }
        samples.push_back(s);
    }
    return samples;
}
}  // namespace

TEST(PatentCrossCheck, CodesAreBitExactWithReferenceLine) {
    const auto form = make_form("patent");
    long long compared = 0, with_overflow = 0;
    for (const Sample& s : grid_sample()) {
        const ref::LineSetup setup = line_setup(s.line);
        const IdealLine ideal(setup);
        const SweepResult r = run_point({setup, ideal}, {form.get(), s.arith}, 0.5, true);
        const ref::LineSetup loaded = patent_setup(setup, s.arith);
        const auto reference = ref::reference_line(loaded, s.arith, setup.pixels - 2);
        ASSERT_EQ(r.trace.size(), static_cast<std::size_t>(setup.pixels));
        EXPECT_EQ(r.trace[0].code, loaded.n0);
        EXPECT_EQ(r.trace[1].code, loaded.n1);
        long long overflows = 0;
        for (std::size_t k = 0; k < reference.size(); ++k) {
            const PixelTrace& px = r.trace[k + 2];
            ASSERT_EQ(px.t, reference[k].t);
            ASSERT_EQ(px.code, reference[k].code)
                << "W=" << s.arith.width << " C=" << s.arith.cos_width << " t=" << px.t;
            bool overflow = false;
            for (const auto& f : reference[k].overflow) overflow |= f.result;
            EXPECT_EQ(px.overflow, overflow);
            overflows += overflow;
            ++compared;
        }
        EXPECT_EQ(r.summary.overflow_count, overflows);
        with_overflow += overflows > 0;
    }
    EXPECT_GT(compared, 10000);
    EXPECT_GT(with_overflow, 0) << "the sample should reach the overflow path too";
}

TEST(PatentCrossCheck, RestartLongerThanTheLineIsThePatentForm) {
    const auto patent = make_form("patent"), restart = make_form("restart:1000");
    for (const Sample& s : grid_sample()) {
        const ref::LineSetup setup = line_setup(s.line);
        const IdealLine ideal(setup);
        const SweepResult a = run_point({setup, ideal}, {patent.get(), s.arith}, 0.5, true);
        const SweepResult b = run_point({setup, ideal}, {restart.get(), s.arith}, 0.5, true);
        ASSERT_EQ(a.trace.size(), b.trace.size());
        for (std::size_t k = 0; k < a.trace.size(); ++k) ASSERT_EQ(a.trace[k].code, b.trace[k].code);
    }
}

TEST(PatentCrossCheck, RestartReloadsExactValuesAtEachPeriod) {
    const auto restart = make_form("restart:10");
    ref::ArithConfig a;
    a.width = 14;
    a.cos_width = 10;
    LinePoint line{95, 60, std::nullopt, psi_line_start(), psi_line_end(60)};
    const ref::LineSetup setup = line_setup(line);
    const IdealLine ideal(setup);
    const SweepResult r = run_point({setup, ideal}, {restart.get(), a}, 0.5, true);
    for (long long t = 10; t < 95; t += 10) {
        EXPECT_EQ(r.trace[t].code, quantize_normal(setup.ideal(t), a)) << t;
        EXPECT_EQ(r.trace[t + 1].code, quantize_normal(setup.ideal(t + 1), a)) << t;
    }
    EXPECT_EQ(r.cost.setup_normals, 20);
}

TEST(PatentCrossCheck, ThreadedSweepEqualsDirectRuns) {
    SweepGrid grid;
    grid.forms = parse_forms("patent,reinsch,lyon,deering:64,linear-renorm,slerp,restart:7");
    grid.widths = {10, 17};
    grid.cos_widths = {9, 16};
    grid.roundings = {ref::Rounding::truncate, ref::Rounding::nearest};
    grid.pixels = {5, 70};
    grid.psi_deg = {3, 120};
    const auto lines = make_lines(grid);
    const auto points = make_form_points(grid);
    SweepOptions options;
    options.threads = 3;
    const auto results = run_sweep(lines, points, options);
    ASSERT_EQ(results.size(), lines.size() * points.size());
    for (std::size_t p = 0; p < points.size(); ++p)
        for (std::size_t l = 0; l < lines.size(); ++l) {
            const ref::LineSetup setup = line_setup(lines[l]);
            const IdealLine ideal(setup);
            const SweepResult direct = run_point({setup, ideal}, points[p], 0.5, false);
            const LineSummary& got = results[p * lines.size() + l].summary;
            EXPECT_EQ(got.max_err_lsb, direct.summary.max_err_lsb);
            EXPECT_EQ(got.rms_angle_deg, direct.summary.rms_angle_deg);
            EXPECT_EQ(got.pixels, lines[l].pixels);
        }
}
