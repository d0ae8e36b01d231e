#pragma once
// `normgen sweep` end to end: the grid's limits checked before a line is built, the outputs
// opened before the work, the sweep on `threads` threads, the summary CSV (on `out` without a
// file) and the per-pixel CSV, progress and the closing figures on standard error.
#include <optional>
#include <ostream>
#include <string>

#include "app/sweep/grid_options.hpp"
#include "app/common/named_file.hpp"
#include "app/common/threads.hpp"
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/sweep_shard.hpp>

namespace normgen::tb {

struct SweepRequest {
    explore::SweepGrid grid;
    int threads = 1;
    bool progress = true;
    explore::Shard shard;
    std::string command_line;  // for the CSV header
    std::optional<NamedFile> csv, per_pixel_csv;
    int setup_guard_bits = -1;  // --setup: ref::setup_exact (-1), ref::setup_auto_guard_bits or G
};

// What CLI11 fills from sweep's options: the grid's (app/sweep/grid_options) and the outputs' (its command.cpp).
struct SweepCommandOptions {
    SweepOptions sweep;
    std::optional<std::string> csv, per_pixel_csv;
    bool no_progress = false;
};

// The request of sweep's options; `command_line` heads the CSV.
SweepRequest sweep_request(const SweepCommandOptions& options, const std::string& command_line);

void sweep_session(const SweepRequest& request, std::ostream& out);

}  // namespace normgen::tb
