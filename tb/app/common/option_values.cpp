#include "app/common/option_values.hpp"

#include "app/common/field_text.hpp"
#include <normgen/ref/input_error.hpp>

namespace normgen::tb {

std::string OptionValues::text(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

long long OptionValues::integer(const std::string& name, long long fallback, long long min, long long max,
                                const std::string& why) const {
    const auto& v = value(name);
    if (!v) return fallback;
    try {
        return parse_integer(name, *v, min, max, why);
    } catch (const FieldError& e) {
        throw InputError(e.what());  // named by its option already
    }
}

double OptionValues::real(const std::string& name, double fallback, double min, double max, Lower lower) const {
    const auto& v = value(name);
    return v ? parse_number(name, *v, min, max, lower) : fallback;
}

}  // namespace normgen::tb
