#include <normgen/ref/device_config.hpp>

#include <normgen/ref/input_error.hpp>

namespace normgen {

DeviceConfig DeviceConfig::preset(const std::string& name) {
    DeviceConfig config;
    config.variant = Variant::by_name(name);
    const bool literal = name == "patent";
    config.arith.carry_in = literal ? 0 : 1;
    // Plain wiring truncates the product; the corrected device rounds (open point 2).
    config.arith.rounding = literal ? ref::Rounding::truncate : ref::Rounding::nearest;
    return config;
}

long long DeviceConfig::max_pixels() const {
    const long long max_count = (1LL << counter_width) - 1;
    return max_count + (variant.counter_load == CounterLoad::n_minus_2 ? 2 : 3);
}

void DeviceConfig::validate() const {
    arith.validate();
    if (counter_width < ref::min_counter_width || counter_width > ref::max_counter_width)
        throw FieldError({"counter_width"}, "counter_width must be in [" + std::to_string(ref::min_counter_width) +
                                                ", " + std::to_string(ref::max_counter_width) + "], got " +
                                                std::to_string(counter_width));
}

std::vector<std::pair<std::string, std::string>> DeviceConfig::describe() const {
    std::vector<std::pair<std::string, std::string>> keys = {
        {"width", std::to_string(arith.width)},           {"frac_bits", std::to_string(arith.frac_bits())},
        {"cos_width", std::to_string(arith.cos_width)},   {"cos_frac_bits", std::to_string(arith.cos_frac_bits())},
        {"rounding", ref::to_string(arith.rounding)},     {"carry_in", std::to_string(arith.carry_in)},
        {"counter_width", std::to_string(counter_width)},
    };
    for (auto& kv : variant.describe()) keys.push_back(kv);
    return keys;
}

}  // namespace normgen
