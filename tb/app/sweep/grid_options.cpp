#include "app/sweep/grid_options.hpp"

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/line_file.hpp>
#include <normgen/explore/list_parse.hpp>
#include <normgen/ref/device_config.hpp>
#include <normgen/ref/input_error.hpp>
#include "app/common/threads.hpp"

namespace normgen::cli {

namespace {
// The declarations, built on first use: the form list's texts are the model library's.
struct SweepDeclarations {
    const DeviceConfig corrected = DeviceConfig::preset("corrected");
    const std::string widths_range = std::to_string(ref::min_width) + ".." + std::to_string(ref::max_width);

    TextOption forms{"--forms", "LIST", explore::listed_forms_help, explore::default_sweep_forms};
    TextOption variant{"--variant", "V",
                       "corrected or patent: the defaults of --rounding and --carry-in, as in run (corrected: nearest, "
                       "1; patent: truncate, 0)",
                       "corrected"};
    TextOption widths{"--widths", "LIST", "W, normal registers, bits, " + widths_range + " (as run)",
                      std::to_string(corrected.arith.width)};
    TextOption cos_widths{"--cos-widths", "LIST", "C, register 13 / k register / table entries, bits, " + widths_range,
                          std::to_string(corrected.arith.cos_width)};
    TextOption rounding{"--rounding", "LIST", "truncate, nearest (default: the variant's)"};
    TextOption carry_in{"--carry-in", "LIST", "0 (patent literal), 1 (corrected) (default: the variant's)"};
    TextOption pixels{"--pixels", "LIST", "n, pixels per line, 3.." + std::to_string(explore::max_sweep_pixels), "256"};
    TextOption psi_deg{"--psi-deg", "LIST",
                       "angle between N_A and N_B, degrees, 0.." + tb::real_text(explore::max_psi_deg), "45"};
    IntegerOption random_pairs{
        "--random-pairs",          "K",         "instead of --psi-deg: K seeded random unit pairs", 1,
        explore::max_random_pairs, std::nullopt};
    TextOption lines{"--lines", "FILE",
                     "instead of --psi-deg: one line per row, 'ax,ay,az bx,by,bz', # comments (psi_deg is then "
                     "measured)"};
    IntegerOption seed{"--seed", "S", "first pair's seed (pair k uses S + k)", 0, 1LL << 62, 1};
    NumberOption threshold_shade8{
        "--threshold-shade8", "X", "error for first_pixel_over_threshold, 8-bit shade LSB", 0, 1e9,
        tb::Lower::open,      0.5};
    TextOption shard{"--shard", "K/N",
                     "only the K-th of N slices of the rows, 1 <= K <= N: shards 1..N concatenated are the unsharded "
                     "rows (tools/cluster_sweep.py runs them)"};
};

const SweepDeclarations& declared() {
    static const SweepDeclarations d;
    return d;
}
}  // namespace

void add_sweep_options(Command& c, tb::SweepOptions& o) {
    const SweepDeclarations& d = declared();
    c.add(d.forms, o.forms);
    c.add(d.variant, o.variant);
    c.add(d.widths, o.widths);
    c.add(d.cos_widths, o.cos_widths);
    c.add(d.rounding, o.rounding);
    c.add(d.carry_in, o.carry_in);
    c.add(d.pixels, o.pixels);
    c.add(d.psi_deg, o.psi_deg);
    c.add(d.random_pairs, o.random_pairs);
    c.add(d.lines, o.lines);
    c.add(d.seed, o.seed);
    c.add(d.threshold_shade8, o.threshold_shade8);
    c.add(threads_option, o.threads);
    c.add(d.shard, o.shard);
    add_setup_options(c, o.setup);
}

}  // namespace normgen::cli

namespace normgen::tb {

namespace {
template <typename T>
std::vector<T> int_list(const std::string& text, const std::string& name, long long min, long long max) {
    std::vector<T> values;
    for (const long long v : explore::parse_int_list(text, name, min, max)) values.push_back(static_cast<T>(v));
    return values;
}
}  // namespace

explore::SweepGrid sweep_grid_of(const SweepOptions& o) {
    const cli::SweepDeclarations& d = cli::declared();
    explore::SweepGrid g;
    g.forms = explore::parse_forms(d.forms.read(o.forms));
    // The same defaults as run: the variant's preset (DeviceConfig::preset).
    const std::string variant = d.variant.read(o.variant);
    if (variant != "corrected" && variant != "patent")
        throw InputError("--variant must be corrected or patent, got '" + variant + "'");
    const ref::ArithConfig preset = DeviceConfig::preset(variant).arith;
    g.widths =
        int_list<int>(o.widths.value_or(std::to_string(preset.width)), "--widths", ref::min_width, ref::max_width);
    g.cos_widths = int_list<int>(o.cos_widths.value_or(std::to_string(preset.cos_width)), "--cos-widths",
                                 ref::min_width, ref::max_width);
    g.roundings.clear();
    for (const std::string& name :
         explore::split_list(o.rounding.value_or(ref::to_string(preset.rounding)), "--rounding"))
        g.roundings.push_back(ref::parse_rounding(name));
    g.carry_ins = int_list<int>(o.carry_in.value_or(std::to_string(preset.carry_in)), "--carry-in", 0, 1);
    g.pixels = int_list<long long>(d.pixels.read(o.pixels), "--pixels", 3, explore::max_sweep_pixels);
    if (o.psi_deg.has_value() + o.random_pairs.has_value() + o.lines.has_value() > 1)
        throw InputError("--psi-deg, --random-pairs and --lines exclude each other: give one");
    if (o.lines) g.file_lines = explore::read_line_file(*o.lines, "--lines");
    if (o.seed && !o.random_pairs) throw InputError("--seed needs --random-pairs");
    g.psi_deg = explore::parse_real_list(d.psi_deg.read(o.psi_deg), "--psi-deg", 0, explore::max_psi_deg);
    g.random_pairs = o.random_pairs.value_or(0);
    g.seed = static_cast<std::uint64_t>(d.seed.read(o.seed));
    g.threshold_shade8 = d.threshold_shade8.read(o.threshold_shade8);
    return g;
}

int sweep_threads(const SweepOptions& o) { return static_cast<int>(o.threads.value_or(all_cores())); }

explore::Shard sweep_shard_of(const SweepOptions& o) {
    return o.shard ? explore::parse_shard(*o.shard) : explore::Shard{};
}

}  // namespace normgen::tb
