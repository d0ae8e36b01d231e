#include <normgen/explore/list_parse.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include <normgen/ref/input_error.hpp>

namespace normgen::explore {

namespace {
// Items past this are surely a typo (a range with a missing step), not a grid anyone wants.
constexpr std::size_t max_items = 100000;

long long parse_integer(const std::string& item, const std::string& option, const std::string& range) {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || errno == ERANGE)
        throw InputError(option + " must list integers in " + range + ", got '" + item + "'");
    return value;
}

std::string format_real(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

template <typename T>
void reject_duplicates(const std::vector<T>& values, const std::string& option) {
    std::vector<T> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    if (dup != sorted.end()) {
        std::ostringstream out;
        out << option << " lists " << *dup << " twice";
        throw InputError(out.str());
    }
}
}  // namespace

std::vector<std::string> split_list(const std::string& text, const std::string& option) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (items.back().empty()) throw InputError(option + " has an empty item in '" + text + "'");
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    reject_duplicates(items, option);
    return items;
}

std::vector<long long> parse_int_list(const std::string& text, const std::string& option, long long min,
                                      long long max) {
    const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
    std::vector<long long> values;
    for (const std::string& item : split_list(text, option)) {
        const std::size_t dots = item.find("..");
        if (dots == std::string::npos) {
            values.push_back(parse_integer(item, option, range));
        } else {
            const std::size_t colon = item.find(':', dots);
            const long long first = parse_integer(item.substr(0, dots), option, range);
            const long long last =
                parse_integer(item.substr(dots + 2, colon == std::string::npos ? std::string::npos : colon - dots - 2),
                              option, range);
            const long long step =
                colon == std::string::npos ? 1 : parse_integer(item.substr(colon + 1), option, range);
            if (step < 1) throw InputError(option + ": the step of '" + item + "' must be at least 1");
            if (first > last) throw InputError(option + ": the range '" + item + "' is empty (start after end)");
            if (first < min || last > max)
                throw InputError(option + " must list integers in " + range + ", got '" + item + "'");
            if (static_cast<unsigned long long>(last - first) / static_cast<unsigned long long>(step) >= max_items)
                throw InputError(option + ": the range '" + item + "' has more than " + std::to_string(max_items) +
                                 " items");
            for (long long v = first; v <= last; v += step) values.push_back(v);
        }
        if (values.back() < min || values.back() > max)
            throw InputError(option + " must list integers in " + range + ", got " + std::to_string(values.back()));
    }
    reject_duplicates(values, option);
    return values;
}

std::vector<double> parse_real_list(const std::string& text, const std::string& option, double min, double max) {
    const std::string range = "[" + format_real(min) + ", " + format_real(max) + "]";
    std::vector<double> values;
    for (const std::string& item : split_list(text, option)) {
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(item.c_str(), &end);
        if (*end != '\0' || errno == ERANGE || !std::isfinite(value) || value < min || value > max)
            throw InputError(option + " must list numbers in " + range + ", got '" + item + "'");
        values.push_back(value);
    }
    reject_duplicates(values, option);
    return values;
}

}  // namespace normgen::explore
