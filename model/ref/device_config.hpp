#pragma once
// Everything that fixes what the device computes: widths and arithmetic, the open-point
// switches, and the width of counter 14. Set at run time; no recompilation.
#include <string>
#include <utility>
#include <vector>

#include <normgen/ref/fixed_point.hpp>
#include <normgen/ref/variant.hpp>

namespace normgen {

struct DeviceConfig {
    ref::ArithConfig arith;
    Variant variant;
    int counter_width = 16;  // counter 14: four 74193s

    // The `patent` or `corrected` preset: the variant's switches, the adder carry-in and the
    // product rounding.
    static DeviceConfig preset(const std::string& name);

    long long max_pixels() const;  // the largest line whose counter value fits counter 14
    void validate() const;         // throws FieldError naming the field and the allowed range
    // The `# key=value` header of CSVs and reports.
    std::vector<std::pair<std::string, std::string>> describe() const;
};

}  // namespace normgen
