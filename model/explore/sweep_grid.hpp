#pragma once
// The grid of a sweep: lines (pixel count x angle, or seeded random pairs of unit normals) times
// per-form arithmetic configurations (W x C x rounding x carry-in, over the axes the form uses).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <normgen/explore/form.hpp>
#include <normgen/explore/line_file.hpp>

namespace normgen::explore {

constexpr long long max_sweep_pixels = 1LL << 20;
constexpr double max_psi_deg = 179.9;          // antiparallel ends have no plane of interpolation
constexpr long long max_random_pairs = 1000000;
constexpr long long max_grid_points = 10000000;

struct SweepGrid {
    std::vector<int> widths{16};
    std::vector<int> cos_widths{16};
    std::vector<ref::Rounding> roundings{ref::Rounding::truncate};
    std::vector<int> carry_ins{0, 1};
    std::vector<long long> pixels{256};
    std::vector<double> psi_deg{45};   // used when random_pairs == 0
    long long random_pairs = 0;
    std::vector<LineEnds> file_lines;  // --lines FILE: replaces psi_deg and random pairs
    std::uint64_t seed = 1;
    std::vector<std::unique_ptr<Form>> forms;
    double threshold_shade8 = 0.5;     // for first_pixel_over_threshold
};

struct LinePoint {
    long long pixels = 0;
    double psi_deg = 0;                      // as requested, or measured for a random pair
    std::optional<std::uint64_t> pair_seed;  // set for random pairs
    ref::Vec3 na, nb;
};

struct FormPoint {
    const Form* form = nullptr;
    ref::ArithConfig arith;  // axes the form does not use hold a fixed placeholder
};

// The axes of arithmetic configurations: W x C x rounding x carry-in.
struct ConfigAxes {
    std::vector<int> widths, cos_widths;
    std::vector<ref::Rounding> roundings;
    std::vector<int> carry_ins;
};

// The configurations of `form` over `axes`, validated, in CSV order W, C, rounding, carry-in. An
// axis the form does not use holds one placeholder (C = 16, nearest, carry-in 1), which the CSVs
// leave empty: the sweep's grid and the chooser's candidates alike.
std::vector<ref::ArithConfig> form_configurations(const Form& form, const ConfigAxes& axes);

// Lines in CSV order: pixel counts, then angles or pairs. Pair k uses seed + k.
std::vector<LinePoint> make_lines(const SweepGrid& grid);
// Configurations in CSV order: form, W, C, rounding, carry-in.
std::vector<FormPoint> make_form_points(const SweepGrid& grid);

// The plane every --psi-deg line lies in: fixed, generic (no zero components) normals facing +z.
ref::Vec3 psi_line_start();
ref::Vec3 psi_line_end(double psi_deg);
// A seeded pair of unit normals at most max_psi_deg apart.
std::pair<ref::Vec3, ref::Vec3> random_pair(std::uint64_t pair_seed);

// The lines make_lines would build, counted without building them.
long long count_lines(const SweepGrid& grid);
// Throws InputError if the grid has more than max_grid_points points; call before make_lines.
long long count_grid_points(const SweepGrid& grid, const std::vector<FormPoint>& points);

}  // namespace normgen::explore
