// `normgen sweep --shard K/N` as a user runs it: bad values exit 2 with one line, and the shards'
// rows, concatenated, are the unsharded CSV but for the `# command=` line.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/cli/run_binary.hpp"

using normgen::test::run_normgen;

namespace {
const std::string grid = "sweep --no-progress --forms patent,slerp --widths 12,16 --pixels 10,30 --psi-deg 10,170";

// Header lines (`# ` comments and the column line) and rows of a CSV.
struct Parts {
    std::vector<std::string> header;
    std::string rows;
};

Parts split(const std::string& csv) {
    Parts p;
    std::istringstream in(csv);
    bool columns_seen = false;
    for (std::string line; std::getline(in, line);) {
        if (!columns_seen) {
            p.header.push_back(line);
            columns_seen = line.rfind("# ", 0) != 0;
        } else {
            p.rows += line + '\n';
        }
    }
    return p;
}
}  // namespace

TEST(SweepShardCli, BadValuesExitTwoWithOneLine) {
    for (const char* value : {"0/0", "2/1", "1/0", "one/two", "1", "1/2/3", "-1/3"}) {
        const auto r = run_normgen(grid + " --shard " + value);
        EXPECT_EQ(r.exit_code, 2) << value;
        EXPECT_EQ(r.err, "normgen sweep: error: --shard must be K/N with integers 1 <= K <= N <= 10000000, got '" +
                             std::string(value) + "'\n");
        EXPECT_EQ(r.out, "") << value;
    }
    const auto missing = run_normgen(grid + " --shard");
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("--shard needs a value"), std::string::npos) << missing.err;
}

TEST(SweepShardCli, ShardsConcatenateToTheUnshardedCsvButForTheCommandLine) {
    const auto whole = run_normgen(grid);
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    const Parts expected = split(whole.out);
    // 24 rows in 5 shards: some end inside a point's lines; 30 shards: some are empty.
    for (const int n : {5, 30}) {
        std::string rows;
        for (int k = 1; k <= n; ++k) {
            const std::string shard = std::to_string(k) + "/" + std::to_string(n);
            const auto part = run_normgen(grid + " --shard " + shard);
            ASSERT_EQ(part.exit_code, 0) << shard << part.err;
            const Parts got = split(part.out);
            ASSERT_EQ(got.header.size(), expected.header.size()) << shard;
            for (std::size_t i = 0; i < got.header.size(); ++i) {
                if (got.header[i].rfind("# command=", 0) == 0)
                    EXPECT_EQ(got.header[i], expected.header[i] + " --shard " + shard);
                else EXPECT_EQ(got.header[i], expected.header[i]) << shard;
            }
            rows += got.rows;
        }
        EXPECT_EQ(rows, expected.rows) << n << " shards";
    }
}
