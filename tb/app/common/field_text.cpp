#include "app/common/field_text.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <normgen/ref/input_error.hpp>

namespace normgen::tb {

long long parse_integer(const std::string& field, const std::string& text, long long min, long long max,
                        const std::string& why) {
    const std::string range = " must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    const std::string because = why.empty() ? "" : " (" + why + ")";
    char* end = nullptr;
    errno = 0;
    const long long parsed = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE)
        throw FieldError({field}, field + range + ", got '" + text + "'" + because);
    if (parsed < min || parsed > max) throw FieldError({field}, field + range + ", got " + text + because);
    return parsed;
}

long long integer_in_range(const std::string& field, long long value, long long min, long long max,
                           const std::string& why) {
    return parse_integer(field, std::to_string(value), min, max, why);
}

double parse_number(const std::string& name, const std::string& text, double min, double max, Lower lower) {
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod(text.c_str(), &end);
    const bool below = lower == Lower::open ? !(parsed > min) : !(parsed >= min);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(parsed) || below || !(parsed <= max))
        throw InputError(name + " must be a number in " + (lower == Lower::open ? "(" : "[") + real_text(min) + ", " +
                         real_text(max) + "], got '" + text + "'");
    return parsed;
}

std::string exact_text(double value) {
    char digits[32];
    return std::string(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
}

std::string real_text(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

}  // namespace normgen::tb
