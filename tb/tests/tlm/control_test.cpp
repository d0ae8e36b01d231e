// The control register and the FIFO on both targets: back-to-back lines, reset mid-line then a
// clean line, START refused while a line runs, FIFO overflow and underflow; with the normals
// checked against the reference arithmetic and START -> 35 falls against the timing model.
#include <gtest/gtest.h>

#include <normgen/tlm/line_timing.hpp>
#include "tests/tlm/probe.hpp"
#include <normgen/ref/reference_line.hpp>

using namespace normgen;
using sc_core::sc_time;
using test::Probe;
namespace reg = tlm_model::reg;
namespace bits = tlm_model::status_bits;
namespace control = tlm_model::control_bits;

namespace {
const sc_time period(100, sc_core::SC_NS);

std::vector<tlm_model::ResultEntry> read_line(Probe& p) {
    std::vector<tlm_model::ResultEntry> normals;
    while (p.read(reg::wait_result) != 0) {
        tlm_model::ResultEntry e;
        e.t = p.read(reg::result_index);
        for (int i = 0; i < 3; ++i)
            e.code[i] = static_cast<ref::code_t>(std::uint64_t{p.read(reg::lo(reg::result_base, i))} |
                                                 std::uint64_t{p.read(reg::lo(reg::result_base, i) + 4)} << 32);
        p.write(reg::control, control::pop);
        normals.push_back(e);
    }
    return normals;
}

void expect_reference(const DeviceConfig& c, const ref::LineSetup& line, const std::vector<tlm_model::ResultEntry>& got,
                      const std::string& who) {
    const auto expected = ref::reference_line(line, c.arith, line.counter + 1);
    ASSERT_EQ(got.size(), expected.size()) << who;
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].t, expected[k].t) << who;
        EXPECT_EQ(got[k].code, expected[k].code) << who << " normal " << k;
    }
}

ref::LineSetup line_of(const DeviceConfig& c, long long pixels) {
    return ref::setup_line({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, pixels, c);
}
}  // namespace

TEST(Control, BackToBackLinesEachEndWhenTheTimingModelSays) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    test::run_on_both(c, [&](Probe& p) {
        for (long long n : {3, 4, 17, 100, 5}) {
            const ref::LineSetup line = line_of(c, n);
            p.write_line(line);
            const sc_time start = sc_core::sc_time_stamp();
            ASSERT_EQ(p.write(reg::control, control::start), tlm::TLM_OK_RESPONSE);
            const auto normals = read_line(p);
            EXPECT_EQ(p.read(reg::done), static_cast<std::uint32_t>(n - 2)) << p.target_name;
            const tlm_model::LineTimes expected =
                tlm_model::line_times(start, {}, c.variant.start_edge, tlm_model::ClockTimeline(period), n - 2);
            EXPECT_EQ(sc_core::sc_time_stamp(), expected.busy_fall) << p.target_name << " n=" << n;
            expect_reference(c, line, normals, p.target_name);
            EXPECT_EQ(p.read(reg::status) & (bits::busy | bits::line_active | bits::fifo_not_empty), 0u);
        }
    });
}

TEST(Control, ResetMidLineThenACleanLine) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    test::run_on_both(c, [&](Probe& p) {
        p.write_line(line_of(c, 200));
        p.write(reg::control, control::start);
        sc_core::wait(20 * period);
        const std::uint32_t before = p.read(reg::status);
        EXPECT_NE(before & bits::busy, 0u) << p.target_name;
        const std::uint32_t strobed = p.read(reg::strobes);
        EXPECT_GT(strobed, 10u) << p.target_name;
        EXPECT_LT(strobed, 198u) << p.target_name;
        EXPECT_EQ(before >> bits::fifo_level_shift, strobed) << p.target_name;
        const sc_time reset_at = sc_core::sc_time_stamp();
        p.write(reg::control, control::reset);
        EXPECT_EQ(sc_core::sc_time_stamp() - reset_at, tlm_model::reset_command_duration({})) << p.target_name;
        EXPECT_EQ(p.read(reg::status), 0u) << p.target_name;  // idle, FIFO empty, sticky bits clear
        EXPECT_EQ(p.read(reg::strobes), 0u) << p.target_name;
        sc_core::wait(3 * period);
        EXPECT_EQ(p.read(reg::strobes), 0u) << p.target_name;  // nothing strobed after the reset
        const ref::LineSetup clean = line_of(c, 50);
        p.write_line(clean);
        p.write(reg::control, control::start);
        expect_reference(c, clean, read_line(p), p.target_name);
    });
}

TEST(Control, StartWhileALineRunsIsRefusedAndTheLineCompletes) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    test::run_on_both(c, [&](Probe& p) {
        const ref::LineSetup line = line_of(c, 30);
        p.write_line(line);
        p.write(reg::control, control::start);
        p.write_line(line_of(c, 9));  // preloading the next line is allowed: the registers are shadows
        EXPECT_EQ(p.write(reg::control, control::start), tlm::TLM_OK_RESPONSE);
        EXPECT_NE(p.read(reg::status) & bits::start_refused, 0u) << p.target_name;
        expect_reference(c, line, read_line(p), p.target_name);
        EXPECT_NE(p.read(reg::status) & bits::start_refused, 0u) << p.target_name;  // sticky
        p.write(reg::control, control::reset);
        EXPECT_EQ(p.read(reg::status) & bits::start_refused, 0u) << p.target_name;
    });
}

TEST(Control, FifoOverflowAndUnderflowAreStickyStatusBits) {
    const DeviceConfig c = DeviceConfig::preset("corrected");
    test::run_on_both(
        c,
        [&](Probe& p) {
            const ref::LineSetup line = line_of(c, 12);  // 10 normals into a FIFO of 4
            p.write_line(line);
            p.write(reg::control, control::start);
            EXPECT_EQ(p.read(reg::done), 10u) << p.target_name;
            const std::uint32_t status = p.read(reg::status);
            EXPECT_NE(status & bits::fifo_overflow, 0u) << p.target_name;
            EXPECT_EQ(status >> bits::fifo_level_shift, 4u) << p.target_name;
            EXPECT_EQ(p.read(reg::result_index), 2u) << p.target_name;  // the first four are kept
            for (int k = 0; k < 4; ++k) p.write(reg::control, control::pop);
            EXPECT_EQ(p.read(reg::status) & bits::fifo_underflow, 0u) << p.target_name;
            p.write(reg::control, control::pop);
            EXPECT_NE(p.read(reg::status) & bits::fifo_underflow, 0u) << p.target_name;
            EXPECT_EQ(p.read(reg::wait_result), 0u) << p.target_name;  // no line: returns at once
            p.write(reg::control, control::reset);
            EXPECT_EQ(p.read(reg::status), 0u) << p.target_name;
        },
        4);
}
