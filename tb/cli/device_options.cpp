#include "device_options.hpp"

#include <algorithm>

#include "error_line.hpp"
#include "input_error.hpp"
#include "line_file.hpp"

namespace normgen::cli {

void add_device_options(CommandLine& c) {
    const char* const group = "Device";
    c.value("--variant", "patent|corrected", "preset of every open-point switch (default corrected)", group);
    c.value("--width", "W", "normal registers and adders, bits, 6..48 (default 24)", group);
    c.value("--cos-width", "C", "register 13 (cos phi), bits, 6..48 (default 24)", group);
    c.value("--rounding", "truncate|nearest", "product bits into the adder (preset: patent truncate, corrected nearest)", group);
    c.value("--carry-in", "0|1", "adder carry-in, OP1 (preset: patent 0, corrected 1)", group);
    c.value("--counter-width", "K", "counter 14, bits, 2..32 (default 16)", group);
    c.value("--ff-set", "grounded|inactive", "S inputs of flip-flops 39/41, OP3", group);
    c.value("--ff41-d", "q|qn", "D of flip-flop 41 from Q or inverted Q of 39, OP4", group);
    c.value("--mux-select", "text|working", "what 35 = 0 selects in multiplexers 44/47, OP5", group);
    c.value("--start-edge", "falling|rising", "edge of pin 31 that sets flip-flop 39, OP6", group);
    c.value("--pin27-wiring", "description|claim", "registers written by pin 27, OP8", group);
    c.value("--counter-load", "n-2|n-3", "value loaded into counter 14, OP9", group);
}

void add_line_options(CommandLine& c) {
    const char* const group = "Line";
    c.value("--na", "X,Y,Z", "normal at the first pixel (default 0,0,1)", group);
    c.value("--nb", "X,Y,Z", "normal at the last pixel (default 1,0,0)", group);
    c.value("--pixels", "N", "pixels in the line, >= 3 (default 16)", group);
}

DeviceConfig parse_device_config(const CommandLine& o) {
    DeviceConfig config = DeviceConfig::preset(o.text("--variant", "corrected"));
    config.arith.width = static_cast<int>(o.integer("--width", config.arith.width, ref::min_width, ref::max_width));
    config.arith.cos_width =
        static_cast<int>(o.integer("--cos-width", config.arith.cos_width, ref::min_width, ref::max_width));
    if (auto r = o.value("--rounding")) config.arith.rounding = ref::parse_rounding(*r);
    config.arith.carry_in = static_cast<int>(o.integer("--carry-in", config.arith.carry_in, 0, 1));
    config.counter_width = static_cast<int>(
        o.integer("--counter-width", config.counter_width, ref::min_counter_width, ref::max_counter_width));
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

LineRequest parse_line(const CommandLine& o, const DeviceConfig& config) {
    LineRequest line;
    line.na = ref::parse_vec3(o.text("--na", "0,0,1"), "--na");
    line.nb = ref::parse_vec3(o.text("--nb", "1,0,0"), "--nb");
    const long long by_counter = config.max_pixels();
    const long long max = std::min(by_counter, max_recorded_normals);
    const std::string why = max == by_counter ? "the largest line a " + std::to_string(config.counter_width) +
                                                    "-bit counter 14 holds with load " +
                                                    (config.variant.counter_load == CounterLoad::n_minus_2 ? "n-2" : "n-3")
                                              : "the per-run record limit of normgen";
    line.pixels = o.integer("--pixels", 16, 3, max, why);
    return line;
}

bool lines_from_file(const CommandLine& o) {
    const auto value = o.value("--lines");
    return value && value->find_first_not_of("0123456789") != std::string::npos;
}

std::vector<ref::LineSetup> parse_line_setups(const CommandLine& o, const DeviceConfig& config) {
    const LineRequest line = parse_line(o, config);
    if (!lines_from_file(o)) return {ref::setup_line(line.na, line.nb, line.pixels, config)};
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
            setups.push_back(ref::setup_line(ends[k].first, ends[k].second, line.pixels, config));
        } catch (const InputError& e) {
            throw InputError("--lines line " + std::to_string(k + 1) + ": " + option_message(e));
        }
    }
    return setups;
}

}  // namespace normgen::cli
