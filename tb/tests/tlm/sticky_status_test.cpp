// The sticky status bits (FIFO_OVERFLOW, FIFO_UNDERFLOW, START_REFUSED) against docs/tlm.md, on
// both targets: each set by the event the register map names, then kept through every operation
// that must not clear it (POPs, RESULT and RESULT_BLOCK reads, reads of every other register,
// input writes, debug accesses, refused and accepted STARTs, lines ending, error responses), and
// cleared by RESET alone. The expectation is a shadow kept here from the documented rules (which
// bits are set, the FIFO level), not from RegisterTarget's code; STATUS is compared with it after
// every operation.
#include <gtest/gtest.h>

#include "tests/tlm/probe.hpp"
#include <normgen/ref/reference_line.hpp>

using namespace normgen;
using test::Probe;
namespace reg = tlm_model::reg;
namespace bits = tlm_model::status_bits;
namespace control = tlm_model::control_bits;

namespace {

constexpr std::uint32_t sticky = bits::fifo_overflow | bits::fifo_underflow | bits::start_refused;
constexpr std::uint32_t depth = 4;

// What STATUS must show, from docs/tlm.md.
struct Shadow {
    std::uint32_t bits = 0;
    std::uint32_t level = 0;
};

class Sequence {
public:
    Sequence(Probe& p, const DeviceConfig& c) : p_(p), c_(c) {}

    void check(const std::string& after) {
        const std::uint32_t status = p_.read(reg::status);
        EXPECT_EQ(status & sticky, s_.bits) << p_.target_name << ", after " << after;
        EXPECT_EQ(status >> bits::fifo_level_shift, s_.level) << p_.target_name << ", after " << after;
    }

    // A line of `pixels` (n - 2 normals) started and run to DONE: the normals past the FIFO's
    // room are lost, FIFO_OVERFLOW.
    void run_line(long long pixels, const std::string& what) {
        p_.write_line(ref::setup_line({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, pixels, c_));
        EXPECT_EQ(p_.write(reg::control, control::start), tlm::TLM_OK_RESPONSE);
        const auto normals = static_cast<std::uint32_t>(pixels - 2);
        EXPECT_EQ(p_.read(reg::done), normals) << p_.target_name;
        add_normals(normals);
        check(what);
    }

    void add_normals(std::uint32_t normals) {
        const std::uint32_t room = depth - s_.level;
        if (normals > room) s_.bits |= bits::fifo_overflow;
        s_.level += std::min(normals, room);
    }

    // START while the line it started runs: refused.
    void refused_start() {
        p_.write_line(ref::setup_line({0.2, -0.3, 0.9}, {0.8, 0.5, -0.1}, 5, c_));
        p_.write(reg::control, control::start);
        p_.write(reg::control, control::start);
        s_.bits |= bits::start_refused;
        check("a START while the line runs");
        EXPECT_EQ(p_.read(reg::done), 3u) << p_.target_name;
        add_normals(3);
        check("the line ending (DONE)");
    }

    void pop(const std::string& what) {
        p_.write(reg::control, control::pop);
        if (s_.level == 0) s_.bits |= bits::fifo_underflow;
        else --s_.level;
        check(what);
    }

    void read_results(const std::string& what) {
        for (int i = 0; i < 3; ++i) {
            p_.read(reg::lo(reg::result_base, i));
            p_.read(reg::lo(reg::result_base, i) + 4);
        }
        p_.read(reg::result_index);
        if (s_.level == 0) s_.bits |= bits::fifo_underflow;
        check(what);
    }

    void burst(std::uint32_t records, const std::string& what) {
        std::vector<unsigned char> data(32 * records);
        const auto response = p_.burst(tlm::TLM_READ_COMMAND, reg::result_block, data);
        if (records > s_.level) {
            EXPECT_EQ(response, tlm::TLM_GENERIC_ERROR_RESPONSE) << p_.target_name;
            s_.bits |= bits::fifo_underflow;
        } else {
            EXPECT_EQ(response, tlm::TLM_OK_RESPONSE) << p_.target_name;
            s_.level -= records;
        }
        check(what);
    }

    // Everything that must leave every sticky bit as it is (and sets FIFO_UNDERFLOW only where
    // docs/tlm.md says so), each followed by a look at STATUS.
    void exercise() {
        for (std::uint32_t a :
             {reg::id, reg::config_widths, reg::config_variant, reg::fifo_depth, reg::status, reg::strobes})
            p_.read(a);
        check("reads of ID, CONFIG_*, FIFO_DEPTH, STATUS, STROBES");
        for (std::uint32_t a = reg::n0_base; a < reg::wait_result; a += 4) p_.read(a);
        check("reads of the input registers");
        p_.read(reg::done);
        p_.read(reg::wait_result);
        check("DONE and WAIT_RESULT with no line running");
        read_results("RESULT reads");
        p_.write_line(ref::setup_line({0, 0, 1}, {1, 0, 0}, 9, c_));
        check("writes of the input registers");
        p_.write(reg::control, 0);
        check("a CONTROL write of no bit");
        EXPECT_EQ(p_.read(reg::status), p_.debug_read(reg::status)) << p_.target_name;
        for (std::uint32_t a : {reg::result_index, reg::result_block}) {
            unsigned char d[4];
            p_.debug(tlm::TLM_READ_COMMAND, a, d, 4);
        }
        check("debug reads of STATUS, RESULT_INDEX and RESULT_BLOCK");
        {
            test::Access bad_read(tlm::TLM_READ_COMMAND, reg::control);
            test::Access bad_write(tlm::TLM_WRITE_COMMAND, reg::status, 0xFFFFFFFF);
            test::Access unmapped(tlm::TLM_READ_COMMAND, reg::registers_end);
            test::Access ignore(tlm::TLM_IGNORE_COMMAND, reg::result_block, 0, 32, 32);
            for (test::Access* a : {&bad_read, &bad_write, &unmapped, &ignore}) p_.transact(*a);
        }
        check("error responses and an ignore command");
        if (s_.level > 0) burst(1, "a RESULT_BLOCK burst of one normal");
        while (s_.level > 0) pop("a POP of a normal");
        pop("a POP of the empty FIFO");
        read_results("RESULT reads of the empty FIFO");
        burst(1, "a RESULT_BLOCK burst of the empty FIFO");
        run_line(5, "an accepted START and its line");
        sc_core::wait(10 * sc_core::sc_time(100, sc_core::SC_NS));
        check("ten idle clock periods");
        pop("a POP after the line");
    }

    void reset() {
        p_.write(reg::control, control::reset);
        s_ = {};
        EXPECT_EQ(p_.read(reg::status), 0u) << p_.target_name << ": RESET clears the sticky bits";
    }

private:
    Probe& p_;
    DeviceConfig c_;
    Shadow s_;
};

const DeviceConfig corrected = DeviceConfig::preset("corrected");

}  // namespace

TEST(StickyStatus, FifoOverflowSurvivesEverythingButReset) {
    test::run_on_both(
        corrected,
        [](Probe& p) {
            Sequence s(p, corrected);
            s.check("power-up");
            s.run_line(12, "a line of 10 normals into a FIFO of 4");
            s.exercise();
            s.reset();
        },
        depth);
}

TEST(StickyStatus, FifoUnderflowSurvivesEverythingButReset) {
    test::run_on_both(
        corrected,
        [](Probe& p) {
            Sequence s(p, corrected);
            s.pop("a POP of the empty FIFO at power-up");
            s.exercise();
            s.reset();
        },
        depth);
}

TEST(StickyStatus, StartRefusedSurvivesEverythingButReset) {
    test::run_on_both(
        corrected,
        [](Probe& p) {
            Sequence s(p, corrected);
            s.refused_start();
            s.exercise();
            s.reset();
        },
        depth);
}

TEST(StickyStatus, AllThreeTogetherAndAgainAfterReset) {
    test::run_on_both(
        corrected,
        [](Probe& p) {
            Sequence s(p, corrected);
            s.refused_start();
            s.run_line(12, "a line overflowing the FIFO");
            s.exercise();
            s.reset();
            s.run_line(12, "an overflow after the reset");
            s.pop("a POP after the reset");
            s.exercise();
            s.reset();
        },
        depth);
}
