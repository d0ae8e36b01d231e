#include "options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "input_error.hpp"

namespace normgen::cli {

Options::Options(const std::vector<std::string>& args, const std::set<std::string>& value_options,
                 const std::set<std::string>& flag_options) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string name = args[i];
        std::optional<std::string> inline_value;
        if (const auto eq = name.find('='); name.rfind("--", 0) == 0 && eq != std::string::npos) {
            inline_value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (flag_options.count(name)) {
            if (inline_value) throw InputError(name + " takes no value");
            flags_.insert(name);
        } else if (value_options.count(name)) {
            if (values_.count(name)) throw InputError(name + " given twice");
            if (inline_value) {
                values_[name] = *inline_value;
            } else {
                if (i + 1 >= args.size()) throw InputError(name + " needs a value");
                // `--csv --pixels 8` forgot the file name; a value starting with "--" goes as --csv=--x.
                if (args[i + 1].rfind("--", 0) == 0)
                    throw InputError(name + " needs a value, got the option '" + args[i + 1] + "'");
                values_[name] = args[++i];
            }
        } else {
            throw InputError("unknown option '" + args[i] + "' (see --help)");
        }
    }
}

std::optional<std::string> Options::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string Options::text(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

long long Options::integer(const std::string& name, long long fallback, long long min, long long max,
                           const std::string& why) const {
    const auto v = value(name);
    if (!v) return fallback;
    const std::string range = " must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    const std::string because = why.empty() ? "" : " (" + why + ")";
    char* end = nullptr;
    errno = 0;
    const long long parsed = std::strtoll(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0' || errno == ERANGE) throw InputError(name + range + ", got '" + *v + "'" + because);
    if (parsed < min || parsed > max) throw InputError(name + range + ", got " + *v + because);
    return parsed;
}

double Options::real(const std::string& name, double fallback, double min, double max, Lower lower) const {
    const auto v = value(name);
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

}  // namespace normgen::cli
