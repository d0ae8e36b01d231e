#include "bench/bench_json.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace normgen::bench {

using Json = nlohmann::ordered_json;  // keys stay in the order written

// Bytes that are not UTF-8 (a file name) become U+FFFD rather than an exception.
std::string json_string(const std::string& text) {
    return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string json_number(double value) {
    if (!std::isfinite(value)) return "null";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

std::string to_json(const Fields& fields) {
    std::string out = "{";
    for (const auto& [key, value] : fields) out += (out.size() > 1 ? ", " : "") + json_string(key) + ": " + value;
    return out + "}";
}

Fields parse_flat_json(const std::string& line) {
    const std::size_t begin = line.find('{');
    if (begin == std::string::npos) throw std::runtime_error("benchmark JSON: no object in '" + line + "'");
    Json object;
    try {
        object = Json::parse(line.substr(begin));
    } catch (const Json::exception& e) {
        throw std::runtime_error("benchmark JSON: " + std::string(e.what()) + " in '" + line + "'");
    }
    if (!object.is_object()) throw std::runtime_error("benchmark JSON: not an object: '" + line + "'");
    Fields fields;
    // Numbers keep the text they were written with (json_number's), everything else is re-encoded.
    for (const auto& [key, value] : object.items())
        fields.emplace_back(key, value.is_number_float() ? json_number(value.get<double>()) : value.dump());
    return fields;
}

std::optional<double> number(const Fields& fields, const std::string& key) {
    for (const auto& [k, v] : fields)
        if (k == key && !v.empty() && v.front() != '"' && v != "null") return std::stod(v);
    return std::nullopt;
}

std::string text(const Fields& fields, const std::string& key) {
    for (const auto& [k, v] : fields)
        if (k == key) return v.empty() || v.front() != '"' ? v : Json::parse(v).get<std::string>();
    return "";
}

}  // namespace normgen::bench
