// The scoreboard against the faults it exists for, fed strobes directly: a wrong code in each
// component at the first, a middle and the last pixel, a lost strobe, a strobe outside a line,
// and the overflow flags of lines built to wrap at a known pixel in a known block. Each finding
// is asserted by kind, count and what its message names (pixel, pins, blocks, component).
#include <gtest/gtest.h>

#include <sstream>

#include "tests/judges/pin_script.hpp"

using namespace normgen;
using sc_core::SC_NS;
using sc_core::sc_time;

namespace {

const DeviceConfig corrected = DeviceConfig::preset("corrected");
constexpr long long pixels = 12;  // 10 strobes, N(2) .. N(11)

tb::LineJob line() { return {ref::setup_line({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, pixels, corrected), pixels - 2}; }

using Codes = std::array<ref::code_t, 3>;

std::vector<Codes> reference(const tb::LineJob& job, const DeviceConfig& c = corrected) {
    std::vector<Codes> codes;
    for (const auto& n : ref::reference_line(job.setup, c.arith, job.expected_strobes)) codes.push_back(n.code);
    return codes;
}

// The W-bit patterns as the report writes them, formatted here independently of the scoreboard.
std::string hex(const Codes& c, int width) {
    const std::uint64_t mask = (std::uint64_t{1} << width) - 1;
    std::ostringstream s;
    s << std::hex << "0x" << (static_cast<std::uint64_t>(c[0]) & mask) << ",0x"
      << (static_cast<std::uint64_t>(c[1]) & mask) << ",0x" << (static_cast<std::uint64_t>(c[2]) & mask);
    return s.str();
}

void feed(tb::Scoreboard& sb, const tb::LineJob& job, const std::vector<Codes>& codes) {
    sb.begin_line(job);
    for (std::size_t k = 0; k < codes.size(); ++k) {
        tb::Strobe s{sc_time(100.0 * static_cast<double>(k + 1), SC_NS), {}};
        for (int i = 0; i < 3; ++i) s.code[i] = codes[k][i];
        sb.on_strobe(s);
    }
    sb.end_line(tb::LineEnd::finished);
}

class ScoreboardFault : public ::testing::Test {
protected:
    void SetUp() override {
        findings_ = &test::capture_findings();
        findings_->clear();
    }
    std::vector<test::Finding> mismatches() const { return test::findings_of("normgen/scoreboard", "mismatch"); }
    std::vector<test::Finding>* findings_ = nullptr;
};

}  // namespace

TEST_F(ScoreboardFault, CleanLineHasNoFinding) {
    tb::Scoreboard sb(corrected, false);
    feed(sb, line(), reference(line()));
    EXPECT_EQ(sb.summary().normals, 10);
    EXPECT_EQ(sb.summary().lines, 1);
    EXPECT_EQ(sb.summary().mismatches, 0);
    EXPECT_EQ(sb.errors().count(), 0);
    EXPECT_TRUE(findings_->empty());
}

// Component x, y, z at index 0, 5 and 9, two kinds of wrong bit: the LSB and the sign bit.
TEST_F(ScoreboardFault, EachComponentAtEachPixelIsReportedWithItsPixelAndCodes) {
    const int w = corrected.arith.width;
    const tb::LineJob job = line();
    const std::vector<Codes> right = reference(job);
    for (int axis = 0; axis < 3; ++axis)
        for (std::size_t k : {std::size_t{0}, std::size_t{5}, right.size() - 1})
            for (ref::code_t bit : {ref::code_t{1}, ref::code_t{1} << (w - 1)}) {
                findings_->clear();
                std::vector<Codes> codes = right;
                codes[k][axis] ^= bit;
                tb::Scoreboard sb(corrected, false);
                feed(sb, job, codes);
                const std::string where = "axis " + std::to_string(axis) + " index " + std::to_string(k);
                EXPECT_EQ(sb.summary().mismatches, 1) << where;
                EXPECT_EQ(sb.errors().count("mismatch"), 1) << where;
                EXPECT_EQ(sb.errors().count(), 1) << where;
                const auto found = mismatches();
                ASSERT_EQ(found.size(), 1u) << where;
                const std::string t = "pixel t=" + std::to_string(k + 2) + " ";
                EXPECT_NE(found[0].message.find(t), std::string::npos) << where << ": " << found[0].message;
                const std::string pins = "pins 24-26 = " + hex(codes[k], w) + ", reference = " + hex(right[k], w);
                EXPECT_NE(found[0].message.find(pins), std::string::npos) << where << ": " << found[0].message;
                EXPECT_EQ(found[0].severity, sc_core::SC_ERROR);
            }
}

TEST_F(ScoreboardFault, FaultsInEveryComponentOfOneLineAreEachCounted) {
    const tb::LineJob job = line();
    std::vector<Codes> codes = reference(job);
    codes[0][0] += 1;
    codes[4][1] -= 1;
    codes[9][2] += 3;
    codes[6] = {codes[6][0] + 1, codes[6][1] + 1, codes[6][2] + 1};  // one normal, three components: one mismatch
    tb::Scoreboard sb(corrected, false);
    feed(sb, job, codes);
    EXPECT_EQ(sb.summary().mismatches, 4);
    const auto found = mismatches();
    ASSERT_EQ(found.size(), 4u);
    const char* pixels_named[] = {"pixel t=2 ", "pixel t=6 ", "pixel t=8 ", "pixel t=11 "};
    for (int i = 0; i < 4; ++i)
        EXPECT_EQ(found[i].message.rfind(std::string("mismatch: ") + pixels_named[i], 0), 0u) << found[i].message;
}

// The pins carry W bits: bits above W are not part of the code and are no mismatch.
TEST_F(ScoreboardFault, BitsAboveTheWidthAreNotAMismatch) {
    const tb::LineJob job = line();
    std::vector<Codes> codes = reference(job);
    for (auto& c : codes) c[1] += ref::code_t{1} << corrected.arith.width;
    tb::Scoreboard sb(corrected, false);
    feed(sb, job, codes);
    EXPECT_EQ(sb.summary().mismatches, 0);
    EXPECT_TRUE(findings_->empty());
}

// A strobe lost mid-line shifts the rest of the line: every later normal is one pixel early.
TEST_F(ScoreboardFault, MissingStrobeMidLineMismatchesTheRestOfTheLine) {
    const tb::LineJob job = line();
    std::vector<Codes> codes = reference(job);
    codes.erase(codes.begin() + 4);
    tb::Scoreboard sb(corrected, false);
    feed(sb, job, codes);
    EXPECT_EQ(sb.summary().normals, 9);
    EXPECT_EQ(sb.summary().mismatches, 5);
    const auto found = mismatches();
    ASSERT_EQ(found.size(), 5u);
    EXPECT_NE(found[0].message.find("pixel t=6 "), std::string::npos) << found[0].message;
}

TEST_F(ScoreboardFault, StrobeOutsideALineIsReported) {
    const tb::LineJob job = line();
    tb::Scoreboard sb(corrected, false);
    feed(sb, job, reference(job));
    sb.on_strobe({sc_time(5, sc_core::SC_US), {}});
    EXPECT_EQ(sb.errors().count("strobe-outside-line"), 1);
    EXPECT_EQ(sb.errors().count(), 1);
    EXPECT_EQ(sb.summary().normals, 10);
    ASSERT_EQ(test::findings_of("normgen/scoreboard", "strobe-outside-line").size(), 1u);
}

namespace {
// A line set up by hand (codes, not angles), cos phi = 1.0 exactly, so every value is known.
tb::LineJob hand_line(int axis, double n0, double n1, long long pixels_in_line) {
    tb::LineJob job;
    job.setup.pixels = pixels_in_line;
    job.setup.counter = pixels_in_line - 3;
    job.setup.cos_code = ref::code_t{1} << corrected.arith.cos_frac_bits();
    job.setup.n0[axis] = static_cast<ref::code_t>(std::ldexp(n0, corrected.arith.frac_bits()));
    job.setup.n1[axis] = static_cast<ref::code_t>(std::ldexp(n1, corrected.arith.frac_bits()));
    job.setup.na = {0, 0, 1};
    job.setup.nb = {0, 0, 1};
    job.setup.parallel = true;
    job.expected_strobes = pixels_in_line - 2;
    return job;
}
}  // namespace

// N = 1.0 and cos phi = 1.0: 2 cos phi N = 2.0 wraps the multiplier's W-bit cut to -2.0 and the
// adder wraps back: N(t) = 1.0 is right, both blocks wrapped, on every pixel ("wrap").
TEST_F(ScoreboardFault, ProductWrapUndoneByTheAdderIsAWrapOnEveryPixelOfItsSlice) {
    for (int axis = 0; axis < 3; ++axis) {
        findings_->clear();
        const tb::LineJob job = hand_line(axis, 1.0, 1.0, 6);
        tb::Scoreboard sb(corrected, false);
        Codes one{};
        one[axis] = job.setup.n0[axis];
        feed(sb, job, std::vector<Codes>(4, one));
        const char* multiplier[] = {"multiplier_2", "multiplier_6", "multiplier_10"};
        const char* adder[] = {"adder_1", "adder_5", "adder_9"};
        const std::string blocks = std::string(multiplier[axis]) + "," + adder[axis];
        EXPECT_EQ(sb.summary().mismatches, 0);
        EXPECT_EQ(sb.summary().product_overflows, 4);
        EXPECT_EQ(sb.summary().adder_overflows, 4);
        EXPECT_EQ(sb.summary().result_overflows, 0);
        ASSERT_TRUE(sb.summary().first_overflow_t.has_value());
        EXPECT_EQ(*sb.summary().first_overflow_t, 2);
        EXPECT_EQ(sb.summary().first_overflow_blocks, blocks);
        EXPECT_EQ(sb.errors().warnings("wrap"), 4);
        EXPECT_EQ(sb.errors().warnings("overflow"), 0);
        EXPECT_EQ(sb.errors().count(), 0);  // a property of the widths, not a model error
        const auto wraps = test::findings_of("normgen/scoreboard", "wrap");
        ASSERT_EQ(wraps.size(), 4u);
        EXPECT_NE(wraps[0].message.find("pixel t=2: " + blocks + " wrapped at W=24"), std::string::npos)
            << wraps[0].message;
        EXPECT_EQ(wraps[0].severity, sc_core::SC_WARNING);
    }
}

// N(0) = 1.5, N(1) = 1.75, cos phi = 1.0: N(2) = 2 * 1.75 - 1.5 = 2.0 does not fit [-2, 2): the
// multiplier's cut wraps (3.5), the adder does not (-0.5 - 1.5 = -2.0), and the normal on the
// pins is the wrapped -2.0 ("overflow", the component named).
TEST_F(ScoreboardFault, ResultOverflowNamesItsPixelBlockAndComponent) {
    const char* names[] = {"x", "y", "z"};
    const char* multiplier[] = {"multiplier_2", "multiplier_6", "multiplier_10"};
    for (int axis = 0; axis < 3; ++axis) {
        findings_->clear();
        const tb::LineJob job = hand_line(axis, 1.5, 1.75, 3);  // one strobe
        tb::Scoreboard sb(corrected, false);
        Codes wrapped{};
        wrapped[axis] = -(ref::code_t{2} << corrected.arith.frac_bits());  // -2.0
        feed(sb, job, {wrapped});
        EXPECT_EQ(sb.summary().mismatches, 0) << names[axis];
        EXPECT_EQ(sb.summary().product_overflows, 1);
        EXPECT_EQ(sb.summary().adder_overflows, 0);
        EXPECT_EQ(sb.summary().result_overflows, 1);
        EXPECT_EQ(sb.summary().first_overflow_blocks, multiplier[axis]);
        EXPECT_EQ(sb.errors().warnings("overflow"), 1);
        EXPECT_EQ(sb.errors().warnings("wrap"), 0);
        const auto found = test::findings_of("normgen/scoreboard", "overflow");
        ASSERT_EQ(found.size(), 1u);
        EXPECT_NE(found[0].message.find(std::string("pixel t=2: ") + multiplier[axis] + " wrapped"), std::string::npos)
            << found[0].message;
        EXPECT_NE(found[0].message.find(std::string("N(t).") + names[axis] + " differs"), std::string::npos)
            << found[0].message;
    }
}
