// Records kept only for chosen lines (normgen run keeps the rows of the line it prints): the
// others are summarised, and their summary is the one their rows would give, value for value.
#include <gtest/gtest.h>

#include "tests/support/pin_harness.hpp"

using namespace normgen;

TEST(SummarisedRecords, OnlyChosenLinesKeepRowsAndTheSummariesAreExact) {
    DeviceConfig config = test::config_with("corrected", 12, 10, ref::Rounding::truncate);
    auto jobs = test::random_lines(config, 14, 5, 3, 300);
    jobs.push_back(test::line_job(config, {1, 0, 0}, {0, 0.6, 0.8}, 200));
    tb::TestbenchOptions options;
    options.config = config;
    options.keep_rows = [](long long line) { return line == 1; };
    const test::PinRun run = test::run_pin(options, jobs);
    ASSERT_EQ(run.result.errors, 0);
    const auto& records = run.scoreboard().records();
    ASSERT_EQ(records.size(), jobs.size());
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        const ref::LineRecord& got = records[k];
        // What every row would be: the reference's normals, which the scoreboard checked the pins against.
        const ref::LineRecord full = ref::make_record(
            "pin", config, jobs[k].setup, ref::reference_line(jobs[k].setup, config.arith, jobs[k].expected_strobes));
        EXPECT_EQ(got.summarised, k != 1) << "line " << k;
        EXPECT_EQ(got.rows.size(), k == 1 ? full.rows.size() : 0u) << "line " << k;
        EXPECT_EQ(got.setup.pixels, jobs[k].setup.pixels);
        EXPECT_EQ(got.max_angle_deg(), full.max_angle_deg()) << "line " << k;
        EXPECT_EQ(got.rms_angle_deg(), full.rms_angle_deg()) << "line " << k;
        EXPECT_EQ(got.max_lsb(), full.max_lsb()) << "line " << k;
        EXPECT_EQ(got.max_norm_error(), full.max_norm_error()) << "line " << k;
        EXPECT_EQ(got.overflow_count(), full.overflow_count()) << "line " << k;
        EXPECT_GT(got.max_angle_deg(), 0) << "line " << k;
        if (k != 1) continue;
        for (std::size_t i = 0; i < full.rows.size(); ++i) {  // the kept line: every row as make_record makes it
            EXPECT_EQ(got.rows[i].t, full.rows[i].t);
            EXPECT_EQ(got.rows[i].code, full.rows[i].code);
            EXPECT_EQ(got.rows[i].error.angle_deg, full.rows[i].error.angle_deg);
            EXPECT_EQ(got.rows[i].error.max_lsb, full.rows[i].error.max_lsb);
            EXPECT_EQ(got.rows[i].in_line, full.rows[i].in_line);
        }
    }
}
