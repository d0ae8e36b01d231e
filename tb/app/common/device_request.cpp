#include "app/common/device_request.hpp"

#include <algorithm>

#include <normgen/ref/input_error.hpp>
#include <normgen/explore/line_file.hpp>
#include <normgen/ref/setup_unit.hpp>

namespace normgen::tb {

DeviceConfig device_config(const DeviceOptions& o) {
    DeviceConfig config = DeviceConfig::preset(cli::variant_option.read(o.variant));
    config.arith.width = static_cast<int>(cli::width_option.read(o.width));
    config.arith.cos_width = static_cast<int>(cli::cos_width_option.read(o.cos_width));
    if (o.rounding) config.arith.rounding = ref::parse_rounding(*o.rounding);
    if (o.carry_in) config.arith.carry_in = static_cast<int>(*o.carry_in);
    config.counter_width = static_cast<int>(cli::counter_width_option.read(o.counter_width));
    Variant& v = config.variant;
    if (o.ff_set) v.flip_flop_set = parse_flip_flop_set(*o.ff_set);
    if (o.ff41_d) v.ff41_data = parse_ff41_data(*o.ff41_d);
    if (o.mux_select) v.mux_select = parse_mux_select(*o.mux_select);
    if (o.start_edge) v.start_edge = parse_start_edge(*o.start_edge);
    if (o.pin27_wiring) v.pin27_wiring = parse_pin27_wiring(*o.pin27_wiring);
    if (o.counter_load) v.counter_load = parse_counter_load(*o.counter_load);
    config.validate();
    return config;
}

LineRequest line_request(const LineOptions& o, const DeviceConfig& config) {
    LineRequest line;
    line.na = ref::parse_vec3(cli::na_option.read(o.na), "--na");
    line.nb = ref::parse_vec3(cli::nb_option.read(o.nb), "--nb");
    const long long by_counter = config.max_pixels();
    const long long max = std::min(by_counter, max_recorded_normals);
    const std::string why = max == by_counter
                                ? "the largest line a " + std::to_string(config.counter_width) +
                                      "-bit counter 14 holds with load " +
                                      (config.variant.counter_load == CounterLoad::n_minus_2 ? "n-2" : "n-3")
                                : "the per-run record limit of normgen";
    line.pixels = cli::pixels_option.read(o.pixels, max, why);
    return line;
}

bool lines_from_file(const std::optional<std::string>& lines) {
    return lines && lines->find_first_not_of("0123456789") != std::string::npos;
}

int setup_guard_bits(const SetupOptions& o) {
    const std::string mode = cli::setup_option.read(o.setup);
    if (mode != "exact" && mode != "device") throw InputError("--setup must be exact or device, got '" + mode + "'");
    if (mode == "exact") {
        if (o.setup_guard_bits) throw InputError("--setup-guard-bits applies to --setup device only");
        return ref::setup_exact;
    }
    return o.setup_guard_bits ? static_cast<int>(*o.setup_guard_bits) : ref::setup_auto_guard_bits;
}

namespace {
ref::LineSetup loaded_setup(const LineRequest& line, const DeviceConfig& config, int guard_bits) {
    ref::LineSetup s = ref::setup_line(line.na, line.nb, line.pixels, config);
    if (guard_bits != ref::setup_exact) ref::load_from_setup_unit(s, config, guard_bits);
    return s;
}
}  // namespace

std::vector<ref::LineSetup> line_setups(const LineOptions& o, const SetupOptions& setup,
                                        const std::optional<std::string>& lines, const DeviceConfig& config,
                                        const LineRequest& line) {
    const int guard_bits = setup_guard_bits(setup);
    if (!lines_from_file(lines)) return {loaded_setup({line.na, line.nb, line.pixels}, config, guard_bits)};
    for (const auto& [given, option] : {std::pair{&o.na, "--na"}, std::pair{&o.nb, "--nb"}})
        if (*given) throw InputError(std::string(option) + " and --lines FILE exclude each other: give one");
    const auto ends = explore::read_line_file(*lines, "--lines");
    if (static_cast<long double>(ends.size()) * static_cast<long double>(line.pixels + 16) > max_recorded_normals)
        throw InputError("--lines: " + std::to_string(ends.size()) + " lines of " + std::to_string(line.pixels) +
                         " pixels are more than the per-run record limit of " + std::to_string(max_recorded_normals) +
                         " normals (a line counting 16 more)");
    std::vector<ref::LineSetup> setups;
    for (std::size_t k = 0; k < ends.size(); ++k) {
        try {
            setups.push_back(loaded_setup({ends[k].first, ends[k].second, line.pixels}, config, guard_bits));
        } catch (const FieldError& e) {
            throw FieldError(e.fields(), "--lines line " + std::to_string(k + 1) + ": " +
                                             e.what());  // the error line names the fields
        } catch (const InputError& e) {
            throw InputError("--lines line " + std::to_string(k + 1) + ": " + e.what());
        }
    }
    return setups;
}

}  // namespace normgen::tb
