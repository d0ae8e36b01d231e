// --shard K/N: the split partitions the grid in CSV order, its shards' CSV bodies concatenate to
// the unsharded CSV, and its limits hold per shard.
#include <gtest/gtest.h>

#include <sstream>

#include <normgen/explore/form_registry.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/explore/sweep_csv.hpp>
#include <normgen/explore/sweep_shard.hpp>

using namespace normgen;
using namespace normgen::explore;

namespace {
std::string error_of(const std::string& text) {
    try {
        parse_shard(text);
    } catch (const FieldError& e) {  // naming the field shard, which the command line tells as --shard
        return e.fields() == std::vector<std::string>{"shard"} ? e.what() : "";
    }
    return "";
}

// A grid whose lines differ in length, so a misplaced row changes the CSV.
SweepGrid small_grid() {
    SweepGrid g;
    g.forms = parse_forms("patent,reinsch,slerp");
    g.widths = {12, 16};
    g.cos_widths = {14};
    g.roundings = {ref::Rounding::nearest};
    g.pixels = {9, 23};
    g.psi_deg = {5, 60, 120};
    return g;
}

// The CSV without its header: comment lines and the column line.
std::string body(const std::string& csv) {
    std::istringstream in(csv);
    std::string out, line;
    bool columns_seen = false;
    while (std::getline(in, line)) {
        if (line.rfind("# ", 0) == 0) continue;
        if (!columns_seen) {
            columns_seen = true;
            continue;
        }
        out += line + '\n';
    }
    return out;
}

template <typename Writer>
void expect_shards_concatenate(Writer write, bool trace) {
    const SweepGrid grid = small_grid();
    const auto lines = make_lines(grid);
    const auto points = make_form_points(grid);
    SweepOptions options;
    options.threads = 2;
    options.trace_pixels = trace;
    std::ostringstream whole;
    write(whole, lines, points, run_sweep(lines, points, options), HeaderKeys{}, 0);
    const long long total = static_cast<long long>(lines.size() * points.size());
    ASSERT_EQ(total, 48);
    // 1 and 48 shards, counts that cut points in the middle of their lines (5, 7, 13), and more
    // shards than points (some empty).
    for (const long long n : {1LL, 2LL, 5LL, 7LL, 13LL, 48LL, 50LL}) {
        std::string joined;
        for (long long k = 1; k <= n; ++k) {
            const GridRange range = shard_range({k, n}, total);
            std::ostringstream part;
            write(part, lines, points, run_sweep_range(lines, points, range, options), HeaderKeys{}, range.begin);
            joined += body(part.str());
        }
        EXPECT_EQ(joined, body(whole.str())) << n << " shards";
        EXPECT_FALSE(joined.empty());
    }
}
}  // namespace

TEST(SweepShard, ParsesKOverN) {
    const Shard s = parse_shard("3/7");
    EXPECT_EQ(s.index, 3);
    EXPECT_EQ(s.count, 7);
    EXPECT_EQ(parse_shard("10000000/10000000").count, max_shards);
}

TEST(SweepShard, RejectsMalformedAndOutOfRangeWithOneMessage) {
    for (const char* text : {"0/0", "0/3", "3/2", "1/0", "1/10000001", "a/b", "1", "1/", "/2", "", "1/2/3", "-1/2",
                             "+1/2", " 1/2", "1/2 ", "1.0/2", "99999999999999999999/1"}) {
        const std::string message = error_of(text);
        EXPECT_EQ(message, "shard must be K/N with integers 1 <= K <= N <= 10000000, got '" + std::string(text) + "'")
            << text;
    }
}

TEST(SweepShard, RangesPartitionTheGridInOrderWithSizesWithinOne) {
    for (const long long total : {0LL, 1LL, 7LL, 48LL, 1000003LL}) {
        for (const long long n : {1LL, 2LL, 3LL, 7LL, 48LL, 64LL}) {
            long long next = 0, smallest = total, largest = 0;
            for (long long k = 1; k <= n; ++k) {
                const GridRange r = shard_range({k, n}, total);
                EXPECT_EQ(r.begin, next) << k << "/" << n << " of " << total;
                EXPECT_LE(r.begin, r.end);
                next = r.end;
                smallest = std::min(smallest, r.size());
                largest = std::max(largest, r.size());
            }
            EXPECT_EQ(next, total) << n << " shards of " << total;
            EXPECT_LE(largest - smallest, 1) << n << " shards of " << total;
        }
    }
}

TEST(SweepShard, RangesOfHugeGridsDoNotOverflow) {
    // lines x points up to 1e7 x 1e9: (K-1) T alone would overflow 64 bits.
    const long long total = 10000000LL * 1000000000LL, n = max_shards;
    for (const long long k : {1LL, 2LL, n / 3, n - 1, n}) {
        const GridRange r = shard_range({k, n}, total);
        __extension__ typedef __int128 wide;  // the exact floor(j T / N), for comparison
        const auto cut = [&](long long j) { return static_cast<long long>(static_cast<wide>(j) * total / n); };
        EXPECT_EQ(r.begin, cut(k - 1)) << k;
        EXPECT_EQ(r.end, cut(k)) << k;
    }
}

TEST(SweepShard, SummaryShardsConcatenateToTheUnshardedRows) {
    expect_shards_concatenate(
        [](std::ostream& out, const auto& lines, const auto& points, const auto& results, const HeaderKeys& keys,
           long long first) { write_summary_csv(out, lines, points, results, keys, first); },
        false);
}

TEST(SweepShard, PerPixelShardsConcatenateToTheUnshardedRows) {
    expect_shards_concatenate(
        [](std::ostream& out, const auto& lines, const auto& points, const auto& results, const HeaderKeys& keys,
           long long first) { write_per_pixel_csv(out, lines, points, results, keys, first); },
        true);
}

TEST(SweepShard, ProgressCountsTheShard) {
    SweepGrid grid = small_grid();
    grid.pixels = {200000};
    const auto lines = make_lines(grid);
    const auto points = make_form_points(grid);
    const GridRange range = shard_range({2, 3}, static_cast<long long>(lines.size() * points.size()));
    std::vector<SweepProgress> reports;
    SweepOptions options;
    options.progress_interval_s = 0.001;
    options.progress = [&](const SweepProgress& p) { reports.push_back(p); };
    run_sweep_range(lines, points, range, options);
    ASSERT_FALSE(reports.empty());
    long long previous = 0;
    for (const SweepProgress& p : reports) {
        EXPECT_EQ(p.points_total, range.size());
        EXPECT_GE(p.points_done, previous);
        EXPECT_LE(p.points_done, range.size());
        EXPECT_LE(p.normals_done, count_normals(lines, range));
        previous = p.points_done;
    }
}

TEST(SweepShard, UnshardedLimitIsTheGridsShardedLimitEachShards) {
    const auto plan_error = [](const SweepGrid& grid, const Shard& shard) {
        try {
            plan_shard(grid, make_form_points(grid), shard);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    SweepGrid grid = small_grid();
    grid.random_pairs = 1000000;  // counted, never built
    grid.pixels = {9, 23, 40};
    const long long total = count_lines(grid) * static_cast<long long>(make_form_points(grid).size());
    ASSERT_GT(total, 2 * max_grid_points);
    ASSERT_LE(total, 3 * max_grid_points);
    EXPECT_NE(plan_error(grid, {1, 1}).find("the grid has " + std::to_string(total) + " points, more than 10000000"),
              std::string::npos);
    EXPECT_NE(plan_error(grid, {2, 2}).find("use at least 3 shards"), std::string::npos) << plan_error(grid, {2, 2});
    const ShardPlan plan = plan_shard(grid, make_form_points(grid), {3, 3});
    EXPECT_EQ(plan.grid_points, total);
    EXPECT_EQ(plan.range.end, total);
    EXPECT_LE(plan.range.size(), max_grid_points);

    grid.pixels = {3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};  // 1.1e7 lines: every shard would build them
    EXPECT_NE(plan_error(grid, {1, 1000}).find("the grid has 11000000 lines, more than 10000000"), std::string::npos)
        << plan_error(grid, {1, 1000});
}
