#include "option_values.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "field_text.hpp"
#include "input_error.hpp"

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
    if (!v) return fallback;
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod(v->c_str(), &end);
    const bool below = lower == Lower::open ? !(parsed > min) : !(parsed >= min);
    if (v->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(parsed) || below || parsed > max) {
        std::ostringstream range;
        range << (lower == Lower::open ? "(" : "[") << min << ", " << max << "]";
        throw InputError(name + " must be a number in " + range.str() + ", got '" + *v + "'");
    }
    return parsed;
}

}  // namespace normgen::tb
