#pragma once
// Flat JSON objects of the benchmark: a child prints one per case, the orchestrator reads it
// back, adds what it measured from outside (peak memory, wall time) and writes JSON and CSV.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace normgen::bench {

// Keys in order; values already JSON-encoded (numbers, or strings with their quotes).
using Fields = std::vector<std::pair<std::string, std::string>>;

std::string json_string(const std::string& text);  // quoted, every control character escaped
std::string json_number(double value);
std::string to_json(const Fields& fields);
Fields parse_flat_json(const std::string& line);   // inverse of to_json for what it writes
std::optional<double> number(const Fields& fields, const std::string& key);
std::string text(const Fields& fields, const std::string& key);  // unquoted string value, "" if absent

}  // namespace normgen::bench
