#include "app/common/option.hpp"

#include <normgen/ref/input_error.hpp>

namespace normgen::cli {

namespace {
std::string with_default(const std::string& text, const std::optional<std::string>& fallback) {
    return fallback ? text + " (default " + *fallback + ")" : text;
}

template <typename T>
T given_or_default(const std::optional<T>& given, const std::optional<T>& fallback, const std::string& name) {
    if (given) return *given;
    if (!fallback) throw std::logic_error(name + " has no default: its request tests whether it was given");
    return *fallback;
}
}  // namespace

std::string field_of(const std::string& name, const std::string& declared_field) {
    if (!declared_field.empty()) return declared_field;
    std::string field = name.substr(name.find_first_not_of('-'));
    for (char& c : field)
        if (c == '-') c = '_';
    return field;
}

std::string TextOption::help_text() const { return with_default(help, fallback); }

std::string TextOption::read(const std::optional<std::string>& given) const {
    return given_or_default(given, fallback, name);
}

namespace {
// Large powers of two as such: 2^62 reads better than 4611686018427387904.
std::string bound_text(long long value) {
    for (int k = 24; k < 63; ++k)
        if (value == 1LL << k) return "2^" + std::to_string(k);
    return std::to_string(value);
}
}  // namespace

std::string IntegerOption::range_text() const {
    if (value_name == std::to_string(min) + "|" + std::to_string(max)) return "";
    return bound_text(min) + ".." + bound_text(max);
}

std::string IntegerOption::help_text() const {
    const std::string range = range_text();
    const std::string text = range.empty() ? help : help + ", " + range;
    if (!fallback_text.empty()) return text + " (default: " + fallback_text + ")";
    return with_default(text, fallback ? std::optional(std::to_string(*fallback)) : std::nullopt);
}

long long IntegerOption::read(const std::optional<long long>& given) const {
    return given_or_default(given, fallback, name);
}

long long IntegerOption::read(const std::optional<long long>& given, long long max_here, const std::string& why) const {
    return read(given, min, max_here, fallback.value_or(min), why);
}

long long IntegerOption::read(const std::optional<long long>& given, long long min_here, long long max_here,
                              long long fallback_here, const std::string& why) const {
    if (!given) return fallback_here;
    try {
        return tb::integer_in_range(name, *given, min_here, max_here, why);
    } catch (const FieldError& e) {
        throw InputError(e.what());  // named by its option already
    }
}

std::string NumberOption::range_text() const {
    return std::string(lower == tb::Lower::open ? "(" : "[") + tb::real_text(min) + ", " + tb::real_text(max) + "]";
}

std::string NumberOption::help_text() const {
    return with_default(help + ", " + range_text(), fallback ? std::optional(tb::real_text(*fallback)) : std::nullopt);
}

double NumberOption::read(const std::optional<double>& given) const { return given_or_default(given, fallback, name); }

}  // namespace normgen::cli
