#pragma once
// `normgen sweep`'s grid, its set-up and its work split, declared once (grid_options.cpp) and read
// into the engine's grid with their defaults (the variant's preset) and checks, in the order the
// command checks them: for the command (app/sweep) and the Python module's normgen.sweep alike.
// SystemC-free.
#include <optional>
#include <string>

#include "app/common/command_line.hpp"
#include "app/common/device_options.hpp"
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/explore/sweep_shard.hpp>

namespace normgen::tb {

struct SweepOptions {
    std::optional<std::string> forms, variant, widths, cos_widths, rounding, carry_in, pixels, psi_deg, lines;
    std::optional<long long> random_pairs, seed;
    std::optional<double> threshold_shade8;
    SetupOptions setup;
    std::optional<long long> threads;
    std::optional<std::string> shard;
};

explore::SweepGrid sweep_grid_of(const SweepOptions& options);
int sweep_threads(const SweepOptions& options);           // --threads, else every core
explore::Shard sweep_shard_of(const SweepOptions& options);  // --shard K/N, else the whole grid

}  // namespace normgen::tb

namespace normgen::cli {

void add_sweep_options(Command& c, tb::SweepOptions& o);

}  // namespace normgen::cli
