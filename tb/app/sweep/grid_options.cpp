#include "app/sweep/grid_options.hpp"

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/line_file.hpp>
#include <normgen/explore/list_parse.hpp>
#include <normgen/ref/device_config.hpp>
#include <normgen/ref/input_error.hpp>

namespace normgen::tb {

namespace {
template <typename T>
std::vector<T> int_list(const OptionValues& o, const std::string& name, const std::string& fallback, long long min,
                        long long max) {
    std::vector<T> values;
    for (const long long v : explore::parse_int_list(o.text(name, fallback), name, min, max))
        values.push_back(static_cast<T>(v));
    return values;
}
}  // namespace

explore::SweepGrid sweep_grid_of(const OptionValues& o) {
    explore::SweepGrid g;
    g.forms = explore::parse_forms(o.text("--forms", explore::default_sweep_forms));
    // The same defaults as run: the variant's preset (DeviceConfig::preset).
    const std::string variant = o.text("--variant", "corrected");
    if (variant != "corrected" && variant != "patent")
        throw InputError("--variant must be corrected or patent, got '" + variant + "'");
    const ref::ArithConfig preset = DeviceConfig::preset(variant).arith;
    g.widths = int_list<int>(o, "--widths", std::to_string(preset.width), ref::min_width, ref::max_width);
    g.cos_widths = int_list<int>(o, "--cos-widths", std::to_string(preset.cos_width), ref::min_width, ref::max_width);
    g.roundings.clear();
    for (const std::string& name :
         explore::split_list(o.text("--rounding", ref::to_string(preset.rounding)), "--rounding"))
        g.roundings.push_back(ref::parse_rounding(name));
    g.carry_ins = int_list<int>(o, "--carry-in", std::to_string(preset.carry_in), 0, 1);
    g.pixels = int_list<long long>(o, "--pixels", "256", 3, explore::max_sweep_pixels);
    if (o.has("--psi-deg") + o.has("--random-pairs") + o.has("--lines") > 1)
        throw InputError("--psi-deg, --random-pairs and --lines exclude each other: give one");
    if (auto path = o.value("--lines")) g.file_lines = explore::read_line_file(*path, "--lines");
    if (o.has("--seed") && !o.has("--random-pairs")) throw InputError("--seed needs --random-pairs");
    g.psi_deg = explore::parse_real_list(o.text("--psi-deg", "45"), "--psi-deg", 0, explore::max_psi_deg);
    g.random_pairs = o.integer("--random-pairs", 0, 1, explore::max_random_pairs);
    g.seed = static_cast<std::uint64_t>(o.integer("--seed", 1, 0, 1LL << 62));
    g.threshold_shade8 = o.real("--threshold-shade8", 0.5, 0, 1e9);
    return g;
}

}  // namespace normgen::tb
