// The benchmark JSON stays valid JSON whatever text goes into it (a CPU model name, a path).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bench/bench_json.hpp"

using namespace normgen::bench;

namespace {
TEST(BenchJson, ControlCharactersAreEscaped) {
    const std::string given = std::string("tab\there, newline\nthere, bell\a, nul") + '\0' + " end \"quoted\" \\";
    const std::string line = to_json({{"case", json_string(given)}, {"normals", json_number(42)}});
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;  // one object a line, as the children print
    EXPECT_EQ(line.find('\t'), std::string::npos) << line;
    const auto parsed = nlohmann::json::parse(line);  // throws on invalid JSON
    EXPECT_EQ(parsed.at("case").get<std::string>(), given);
    EXPECT_EQ(text(parse_flat_json(line), "case"), given);
}

TEST(BenchJson, FieldsRoundTripInOrder) {
    const Fields written = {{"case", json_string("pin")},
                            {"run_s", json_number(0.123456789)},
                            {"lines", "1000"},
                            {"digest", "null"},
                            {"ratio", json_number(1e-12)}};
    const Fields read = parse_flat_json("child says: " + to_json(written));
    EXPECT_EQ(read, written);
    EXPECT_DOUBLE_EQ(*number(read, "run_s"), 0.123456789);
    EXPECT_FALSE(number(read, "digest").has_value());
    EXPECT_EQ(text(read, "case"), "pin");
}

TEST(BenchJson, NotUtf8BecomesAReplacementCharacter) {
    const std::string line = to_json({{"path", json_string("out/\xff.json")}});
    EXPECT_NO_THROW(nlohmann::json::parse(line)) << line;
}

TEST(BenchJson, MalformedLinesAreErrors) {
    EXPECT_THROW(parse_flat_json("no object here"), std::runtime_error);
    EXPECT_THROW(parse_flat_json("{\"case\": \"unterminated}"), std::runtime_error);
}
}  // namespace
