#include "app/common/device_request.hpp"

#include <algorithm>

#include <normgen/ref/input_error.hpp>
#include <normgen/explore/line_file.hpp>
#include <normgen/ref/setup_unit.hpp>

namespace normgen::tb {

namespace {
const DeviceConfig defaults;
}  // namespace

const IntegerOption width_option{
    "--width", "W", "normal registers and adders, bits", ref::min_width, ref::max_width, defaults.arith.width};
const IntegerOption cos_width_option{
    "--cos-width", "C", "register 13 (cos phi), bits", ref::min_width, ref::max_width, defaults.arith.cos_width};
const IntegerOption counter_width_option{
    "--counter-width", "K", "counter 14, bits", ref::min_counter_width, ref::max_counter_width, defaults.counter_width};

DeviceConfig parse_device_config(const OptionValues& o) {
    DeviceConfig config = DeviceConfig::preset(o.text("--variant", "corrected"));
    config.arith.width = static_cast<int>(width_option.read(o));
    config.arith.cos_width = static_cast<int>(cos_width_option.read(o));
    if (auto r = o.value("--rounding")) config.arith.rounding = ref::parse_rounding(*r);
    config.arith.carry_in = static_cast<int>(o.integer("--carry-in", config.arith.carry_in, 0, 1));
    config.counter_width = static_cast<int>(counter_width_option.read(o));
    Variant& v = config.variant;
    if (auto s = o.value("--ff-set")) v.flip_flop_set = parse_flip_flop_set(*s);
    if (auto s = o.value("--ff41-d")) v.ff41_data = parse_ff41_data(*s);
    if (auto s = o.value("--mux-select")) v.mux_select = parse_mux_select(*s);
    if (auto s = o.value("--start-edge")) v.start_edge = parse_start_edge(*s);
    if (auto s = o.value("--pin27-wiring")) v.pin27_wiring = parse_pin27_wiring(*s);
    if (auto s = o.value("--counter-load")) v.counter_load = parse_counter_load(*s);
    config.validate();
    return config;
}

LineRequest parse_line(const OptionValues& o, const DeviceConfig& config) {
    LineRequest line;
    line.na = ref::parse_vec3(o.text("--na", "0,0,1"), "--na");
    line.nb = ref::parse_vec3(o.text("--nb", "1,0,0"), "--nb");
    const long long by_counter = config.max_pixels();
    const long long max = std::min(by_counter, max_recorded_normals);
    const std::string why = max == by_counter
                                ? "the largest line a " + std::to_string(config.counter_width) +
                                      "-bit counter 14 holds with load " +
                                      (config.variant.counter_load == CounterLoad::n_minus_2 ? "n-2" : "n-3")
                                : "the per-run record limit of normgen";
    line.pixels = o.integer("--pixels", 16, 3, max, why);
    return line;
}

bool lines_from_file(const OptionValues& o) {
    const auto value = o.value("--lines");
    return value && value->find_first_not_of("0123456789") != std::string::npos;
}

int parse_setup_guard_bits(const OptionValues& o) {
    const std::string mode = o.text("--setup", "exact");
    if (mode != "exact" && mode != "device") throw InputError("--setup must be exact or device, got '" + mode + "'");
    if (mode == "exact") {
        if (o.has("--setup-guard-bits")) throw InputError("--setup-guard-bits applies to --setup device only");
        return ref::setup_exact;
    }
    return static_cast<int>(o.integer("--setup-guard-bits", ref::setup_auto_guard_bits, 0, 58));
}

namespace {
ref::LineSetup loaded_setup(const LineRequest& line, const DeviceConfig& config, int guard_bits) {
    ref::LineSetup s = ref::setup_line(line.na, line.nb, line.pixels, config);
    if (guard_bits != ref::setup_exact) ref::load_from_setup_unit(s, config, guard_bits);
    return s;
}
}  // namespace

std::vector<ref::LineSetup> parse_line_setups(const OptionValues& o, const DeviceConfig& config,
                                              const LineRequest& line) {
    const int guard_bits = parse_setup_guard_bits(o);
    if (!lines_from_file(o)) return {loaded_setup({line.na, line.nb, line.pixels}, config, guard_bits)};
    for (const char* option : {"--na", "--nb"})
        if (o.has(option)) throw InputError(std::string(option) + " and --lines FILE exclude each other: give one");
    const auto ends = explore::read_line_file(*o.value("--lines"), "--lines");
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
