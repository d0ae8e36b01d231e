// The monitors and checkers sample the coverage model as they see the events: a pin-level run
// fills line, configuration and handshake; a faulty device that strobes 34 with 35 low hits the
// illegal bin (each test its own process: SystemC elaborates once).
#include <gtest/gtest.h>

#include <cstdlib>

#include "coverage/model.hpp"
#include "coverage/ucis_xml.hpp"
#include "sim/handshake_checker.hpp"
#include "sim/testbench.hpp"
#include "tlm/pin_transactor.hpp"
#include "tlm/tlm_bench.hpp"
#include <normgen/pin/process.hpp>
#include <normgen/ref/line_setup.hpp>
#include <normgen/tlm/register_map.hpp>

#include <tlm_utils/simple_initiator_socket.h>

using namespace normgen;
using namespace normgen::coverage;

namespace {
long long count_of(const Covergroup& g, const std::string& coverpoint, const std::string& bin) {
    for (const Coverpoint& cp : g.coverpoints())
        if (cp.name() == coverpoint)
            for (const Bin& b : cp.bins())
                if (b.name == bin) return b.count;
    ADD_FAILURE() << "no bin " << coverpoint << "." << bin;
    return -1;
}

long long cross_count(const Covergroup& g, const std::string& bin) {
    for (const auto& [name, count] : g.crosses()[0].bins)
        if (name == bin) return count;
    ADD_FAILURE() << "no cross bin " << bin;
    return -1;
}

// Strobes 34 once while 35 stays low: what the handshake forbids.
struct FaultyDevice : sc_core::sc_module, pin::DevicePorts {
    explicit FaultyDevice(sc_core::sc_module_name name) : sc_module(name) {
        pin::spawn_thread(*this, &FaultyDevice::run, "run");
    }
    void run() {
        wait(100, sc_core::SC_NS);
        pin_34_valid.write(true);
        wait(50, sc_core::SC_NS);
        pin_34_valid.write(false);
    }
};
}  // namespace

TEST(CoverageSampling, APinLevelRunFillsLineConfigurationAndHandshakeFromTheCheckers) {
    activate();
    tb::TestbenchOptions o;
    o.config = DeviceConfig::preset("corrected");
    o.config.arith.width = o.config.arith.cos_width = 16;
    tb::Testbench bench("bench", o);
    const auto add = [&](ref::Vec3 na, ref::Vec3 nb, long long n) {
        const ref::LineSetup s = ref::setup_line(na, nb, n, o.config);
        bench.add_line({s, o.config.variant.strobes_per_line(n)});
    };
    add({0, 0, 1}, {0, 0, 1}, 3);      // psi 0
    add({0, 0, 1}, {0.6, 0.8, 0}, 40);  // psi 90 degrees
    ASSERT_EQ(bench.run().errors, 0);
    const Model& m = model();
    EXPECT_EQ(count_of(m.line, "psi", "zero"), 1);
    EXPECT_EQ(count_of(m.line, "psi", "45_to_135deg"), 1);
    EXPECT_EQ(count_of(m.line, "span", "9_to_64"), 1);
    EXPECT_EQ(cross_count(m.line, "<zero,3>"), 1);
    EXPECT_EQ(cross_count(m.line, "<45_to_135deg,9_to_64>"), 1);
    EXPECT_EQ(count_of(m.configuration, "width", "16_to_32"), 1);
    EXPECT_EQ(count_of(m.configuration, "variant", "corrected"), 1);
    EXPECT_EQ(count_of(m.configuration, "model", "pin"), 1);
    EXPECT_EQ(count_of(m.handshake, "transition_34_35", "idle_to_busy"), 2);
    const long long strobes = o.config.variant.strobes_per_line(3) + o.config.variant.strobes_per_line(40);
    EXPECT_EQ(count_of(m.handshake, "transition_34_35", "busy_to_strobe"), strobes);
    EXPECT_EQ(count_of(m.handshake, "line_start", "first"), 1);
    EXPECT_EQ(count_of(m.handshake, "line_start", "back_to_back"), 1);
    EXPECT_EQ(count_of(m.handshake, "busy_fall", "after_last_strobe"), 2);
    EXPECT_EQ(count_of(m.timing, "delay_profile", "zero"), 1);
    for (const Covergroup* g : m.all()) EXPECT_TRUE(g->illegal_hits().empty()) << g->name();
}

namespace {
// An initiator of the test's own, as a platform's driver or a register test is: the coverage
// monitor sits at the target, so its traffic is sampled though it samples nothing itself.
struct RawInitiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<RawInitiator> socket{"socket"};
    std::function<void(RawInitiator&)> body;
    RawInitiator(sc_core::sc_module_name name, std::function<void(RawInitiator&)> b)
        : sc_module(name), body(std::move(b)) {
        pin::spawn_thread(*this, &RawInitiator::run, "run");
    }
    void run() {
        body(*this);
        sc_core::sc_stop();
    }
    std::uint32_t access(tlm::tlm_command command, std::uint32_t address, std::uint32_t value = 0) {
        unsigned char d[4] = {static_cast<unsigned char>(value), static_cast<unsigned char>(value >> 8),
                              static_cast<unsigned char>(value >> 16), static_cast<unsigned char>(value >> 24)};
        tlm::tlm_generic_payload tx;
        tx.set_command(command);
        tx.set_address(address);
        tx.set_data_ptr(d);
        tx.set_data_length(4);
        tx.set_streaming_width(4);
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(tx, delay);
        wait(delay);
        EXPECT_TRUE(tx.is_response_ok()) << address;
        return std::uint32_t{d[0]} | std::uint32_t{d[1]} << 8 | std::uint32_t{d[2]} << 16 | std::uint32_t{d[3]} << 24;
    }
    std::uint32_t read(std::uint32_t address) { return access(tlm::TLM_READ_COMMAND, address); }
    void write(std::uint32_t address, std::uint32_t value) { access(tlm::TLM_WRITE_COMMAND, address, value); }
};
}  // namespace

// The transactor's monitor samples covergroup tlm from whatever initiator drives it: here ID and
// CONFIG_VARIANT read, an input register read back, a START refused while the line runs, and the
// 2-deep FIFO filled and overflowed by a line of 5 normals.
TEST(CoverageSampling, TheTransactorsMonitorSamplesAnyInitiatorsTraffic) {
    activate();
    namespace reg = tlm_model::reg;
    namespace control = tlm_model::control_bits;
    DeviceConfig c = DeviceConfig::preset("corrected");
    tb::PinTransactor target("target", c, sc_core::sc_time(100, sc_core::SC_NS), {}, 2);
    std::uint32_t status = 0;
    RawInitiator driver("driver", [&](RawInitiator& d) {
        EXPECT_EQ(d.read(reg::id), tlm_model::id_value);
        d.read(reg::config_variant);
        d.write(reg::count, 4);  // 5 normals
        EXPECT_EQ(d.read(reg::count), 4u);
        d.write(reg::control, control::start);
        d.write(reg::control, control::start);  // while the line runs
        d.read(reg::done);
        status = d.read(reg::status);
    });
    driver.socket.bind(target.socket);
    sc_core::sc_start();
    EXPECT_TRUE(status & tlm_model::status_bits::start_refused);
    EXPECT_TRUE(status & tlm_model::status_bits::fifo_overflow);
    const Covergroup& g = model().tlm;
    EXPECT_EQ(count_of(g, "read", "id"), 1);
    EXPECT_EQ(count_of(g, "read", "config_variant"), 1);
    EXPECT_EQ(count_of(g, "read", "count"), 1);
    EXPECT_EQ(count_of(g, "written", "count"), 1);
    EXPECT_EQ(count_of(g, "written", "control_start"), 2);
    EXPECT_EQ(count_of(g, "start", "accepted"), 1);
    EXPECT_EQ(count_of(g, "start", "refused"), 1);
    EXPECT_EQ(count_of(g, "fifo", "overflowed"), 1);  // once: the sticky bit rose once
    EXPECT_EQ(count_of(g, "fifo", "full"), 2);        // after DONE and after the STATUS read
    EXPECT_EQ(count_of(g, "fifo", "empty"), 6);       // after each access before DONE
    EXPECT_EQ(count_of(g, "fifo", "partial"), 0);
}

// NORMGEN_FAULTY_COVERAGE=FILE: the database of this run goes to FILE (test_coverage_tool.py feeds
// it to tools/coverage.py), never into a suite's NORMGEN_COVERAGE_DIR, whose report it would fail.
TEST(CoverageSampling, AStrobeWhileIdleHitsTheIllegalBinAsTheCheckerReportsIt) {
    unsetenv("NORMGEN_COVERAGE_DIR");
    activate();
    sc_core::sc_report_handler::set_actions(sc_core::SC_ERROR, sc_core::SC_DISPLAY | sc_core::SC_LOG);
    pin::PinBundle pins;
    FaultyDevice device("device");
    tb::HandshakeChecker checker("checker");
    pins.bind(device);
    pins.bind(checker);
    sc_core::sc_start(1, sc_core::SC_US);
    EXPECT_EQ(checker.errors().count(), 2);  // strobe-while-idle, strobe-without-start
    EXPECT_EQ(count_of(model().handshake, "transition_34_35", "strobe_while_idle"), 1);
    EXPECT_EQ(count_of(model().handshake, "transition_34_35", "strobe_fall_after_busy"), 1);
    ASSERT_EQ(model().handshake.illegal_hits().size(), 1u);
    EXPECT_EQ(model().handshake.illegal_hits()[0], "handshake.transition_34_35.strobe_while_idle");
    if (const char* file = std::getenv("NORMGEN_FAULTY_COVERAGE")) {
        EXPECT_TRUE(write_ucis_file(model(), file, "faulty device"));
    }
}

// Directed closure of tlm.fifo.full (regression): on the block path a line of exactly FIFO_DEPTH
// normals is in the FIFO, full, when DONE returns; the TLM model's monitor samples it there.
TEST(RegressionCoverageClosure, ALineOfFifoDepthNormalsFillsTheFifoOnTheBlockPath) {
    activate();
    tb::TlmBenchOptions o;
    o.config = DeviceConfig::preset("corrected");
    o.fifo_depth = 8;
    tb::TlmBench bench("bench", o, {tb::TlmRun(tb::TlmTarget::tlm_model, tb::ReadPath::block)});
    ASSERT_EQ(o.config.variant.strobes_per_line(10), 8);
    bench.add_line({ref::setup_line({0, 0, 1}, {0.6, 0.8, 0}, 10, o.config), {}, {}, {}, {}});
    bench.add_line({ref::setup_line({0, 0, 1}, {0.6, 0.8, 0}, 3, o.config), {}, {}, {}, {}});  // one normal
    ASSERT_TRUE(bench.run());
    EXPECT_EQ(bench.initiator(0).outcomes().at(0).normals.size(), 8u);
    EXPECT_EQ(count_of(model().tlm, "fifo", "full"), 1);
    EXPECT_EQ(count_of(model().tlm, "fifo", "partial"), 1);
    EXPECT_EQ(count_of(model().tlm, "result_block_records", "2_to_127"), 1);
    EXPECT_EQ(count_of(model().tlm, "result_block_records", "1"), 1);
    EXPECT_EQ(count_of(model().tlm, "read", "fifo_depth"), 1);
}

// And a line longer than one burst, read in bursts of 128 records and the rest.
TEST(RegressionCoverageClosure, ALongLineIsReadInFullBurstsOnTheBlockPath) {
    activate();
    tb::TlmBenchOptions o;
    o.config = DeviceConfig::preset("corrected");
    tb::TlmBench bench("bench", o, {tb::TlmRun(tb::TlmTarget::tlm_model, tb::ReadPath::block)});
    bench.add_line({ref::setup_line({0, 0, 1}, {0.6, 0.8, 0}, 300, o.config), {}, {}, {}, {}});  // 298 normals
    ASSERT_TRUE(bench.run());
    EXPECT_EQ(bench.initiator(0).outcomes().at(0).normals.size(), 298u);
    EXPECT_EQ(count_of(model().tlm, "result_block_records", "128"), 2);
    EXPECT_EQ(count_of(model().tlm, "result_block_records", "2_to_127"), 1);
}
