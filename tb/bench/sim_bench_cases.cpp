#include "bench/sim_bench_cases.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "bench/bench_lines.hpp"
#include <normgen/ref/reference_line.hpp>
#include "bench/scalar_limit.hpp"
#include "sim/testbench.hpp"
#include "tlm/tlm_bench.hpp"

namespace normgen::bench {

namespace {
using Clock = std::chrono::steady_clock;
using sc_core::SC_NS;
using sc_core::sc_time;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Wall and CPU time of one timed stretch.
class Stopwatch {
public:
    void stop(CaseResult& out, double passes = 1) const {
        out.run_s = seconds_since(wall_) / passes;
        out.run_cpu_s = static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC / passes;
    }
    double wall_s() const { return seconds_since(wall_); }

private:
    Clock::time_point wall_ = Clock::now();
    std::clock_t cpu_ = std::clock();
};

// The normals of `lines` computed by the reference datapath, as the TLM model and the scoreboard
// step it: codes(), then clock().
std::pair<long long, unsigned long long> reference_pass(const DeviceConfig& config,
                                                        const std::vector<ref::LineSetup>& lines) {
    NormalDigest digest;
    long long normals = 0;
    for (const auto& line : lines) {
        ref::ReferenceDatapath datapath(line, config.arith);
        for (long long k = config.variant.strobes_per_line(line.pixels); k > 0; --k, ++normals) {
            digest.add(datapath.codes());
            datapath.clock();
        }
    }
    return {normals, digest.value()};
}

// The native reference's timed loop: the datapath's codes folded into a checksum (one add a
// normal, the same consumer as the limit case), the digest taken afterwards, untimed.
std::uint64_t reference_checksum(const DeviceConfig& config, const std::vector<ref::LineSetup>& lines) {
    std::uint64_t sum = 0;
    for (const auto& line : lines) {
        ref::ReferenceDatapath datapath(line, config.arith);
        for (long long k = config.variant.strobes_per_line(line.pixels); k > 0; --k) {
            const auto& c = datapath.codes();
            sum = fold_codes(sum, c[0], c[1], c[2]);
            datapath.clock();
        }
    }
    return sum;
}

void run_native(const CaseRequest& r, const DeviceConfig& config, const std::vector<ref::LineSetup>& lines,
                CaseResult& out) {
    long long passes = 0;
    std::uint64_t checksum = 0;
    const Stopwatch watch;
    do {
        checksum = reference_checksum(config, lines);
        ++passes;
    } while (watch.wall_s() < r.min_seconds);
    watch.stop(out, static_cast<double>(passes));
    std::tie(out.normals, out.digest) = reference_pass(config, lines);
    out.checksum = checksum;
}

// The scalar limit: the plain loop of scalar_limit.cpp on the same lines, its checksum and digest
// against the reference datapath's (taken after the clock stops).
void run_limit(const CaseRequest& r, const DeviceConfig& config, const std::vector<ref::LineSetup>& lines,
               CaseResult& out) {
    const ref::ArithConfig& a = config.arith;
    if (!ref::narrow_step_exact(a)) throw std::runtime_error("the limit case needs W + C <= 61");
    const PlainFormat format{a.width, a.cos_width, a.rounding == ref::Rounding::nearest, a.carry_in};
    std::vector<PlainLine> plain;
    for (const auto& line : lines)
        plain.push_back({line.n0, line.n1, line.cos_code, config.variant.strobes_per_line(line.pixels)});
    long long passes = 0;
    PlainPass pass;
    const Stopwatch watch;
    do {
        pass = plain_pass(plain, format, false);
        ++passes;
    } while (watch.wall_s() < r.min_seconds);
    watch.stop(out, static_cast<double>(passes));
    out.normals = pass.normals;
    out.checksum = pass.checksum;
    out.digest = plain_pass(plain, format, true).digest;
    const auto [normals, digest] = reference_pass(config, lines);
    out.errors += (digest == out.digest ? 0 : 1) + (reference_checksum(config, lines) == pass.checksum ? 0 : 1) +
                  (normals == out.normals ? 0 : 1);
}

void run_tlm(const CaseRequest& r, const DeviceConfig& config, const std::vector<ref::LineSetup>& lines,
             CaseResult& out) {
    const auto start = Clock::now();
    tb::TlmBenchOptions options;
    options.config = config;
    if (r.name == "tlm_qk") options.quantum = sc_time(r.quantum_ns, SC_NS);
    out.clock_ns = options.clock_period.to_seconds() * 1e9;
    // The block path: DONE, then the line's normals in RESULT_BLOCK bursts (docs/tlm.md).
    tb::TlmBench bench("tb", options, {{tb::TlmTarget::tlm_model, tb::ReadPath::block}});
    for (const auto& line : lines) bench.add_line({line, {}, {}, {}, {}});
    // Streaming, as the pin case runs without records: each normal read is digested, none stored.
    NormalDigest digest;
    tb::LineInitiator& initiator = bench.initiator(0);
    initiator.stream_normals([&digest, &out](const tb::TlmNormal* normals, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) digest.add(normals[i].entry.code);
        out.normals += static_cast<long long>(count);
    });
    out.elaborate_s = seconds_since(start);
    const Stopwatch watch;
    const bool finished = bench.run();
    watch.stop(out);
    out.simulated_ns = sc_core::sc_time_stamp().to_seconds() * 1e9;
    out.digest = digest.value();
    // Bit-exact: the TLM model's normals, in order, against the reference's.
    out.errors =
        initiator.bus_errors() + (finished ? 0 : 1) + (digest.value() == reference_pass(config, lines).second ? 0 : 1);
}

void run_pin(const CaseRequest& r, const DeviceConfig& config, const std::vector<ref::LineSetup>& lines,
             CaseResult& out) {
    const auto start = Clock::now();
    tb::TestbenchOptions options;
    options.config = config;
    options.keep_records = false;  // streaming: no per-pixel storage
    if (r.name == "pin_vcd") {
        options.vcd_path = r.vcd_base;
        const std::filesystem::path dir = std::filesystem::path(r.vcd_base).parent_path();
        if (!dir.empty()) std::filesystem::create_directories(dir);
    }
    if (r.name == "pin_delays") {
        // docs/timing.md: typical 74LS delays need a period of at least 498 ns at W = 24, and the
        // driver timing `normgen run --delays typical` uses.
        options.delays = pin::DelayProfile::typical(config.arith.width);
        options.clock_period = sc_time(500, SC_NS);
        options.timing = tb::driver_timing_for_74ls();
    }
    if (r.name == "rtl") options.model = tb::DeviceModel::rtl;  // the Verilated device on the same testbench
    out.clock_ns = options.clock_period.to_seconds() * 1e9;
    auto bench = std::make_unique<tb::Testbench>("tb", options);
    for (const auto& line : lines) {
        tb::LineJob job;
        job.setup = line;
        job.expected_strobes = config.variant.strobes_per_line(line.pixels);
        bench->add_line(job);
    }
    // The rtl device is generated, found in (or built into) its cache and loaded at the end of
    // elaboration: done here, untimed, by the first delta cycle.
    if (r.name == "rtl") sc_core::sc_start(sc_core::SC_ZERO_TIME);
    out.elaborate_s = seconds_since(start);
    const Stopwatch watch;
    const tb::RunResult result = bench->run();
    watch.stop(out);
    out.simulated_ns = result.end_time.to_seconds() * 1e9;
    out.normals = bench->scoreboard().summary().normals;
    out.cycles = bench->clock().rising_edges();
    // Bit-exact and clean: the scoreboard's mismatches and every checker's findings.
    out.errors = result.errors;
    bench.reset();  // closes the VCD
    if (!options.vcd_path.empty()) {
        const std::filesystem::path vcd = r.vcd_base + ".vcd";
        out.vcd_bytes = static_cast<long long>(std::filesystem::file_size(vcd));
        std::filesystem::remove(vcd);
    }
}
}  // namespace

const std::vector<std::string>& case_names() {
    static const std::vector<std::string> names{"limit", "native",  "tlm",        "tlm_qk",
                                                "pin",   "pin_vcd", "pin_delays", "rtl"};
    return names;
}

CaseResult run_case(const CaseRequest& r) {
    const DeviceConfig config = DeviceConfig::preset("corrected");
    const std::vector<ref::LineSetup> lines = seeded_lines(config, r.lines, r.pixels, r.seed);
    CaseResult out;
    out.expected_normals = expected_normals(config, lines);
    if (r.name == "limit") run_limit(r, config, lines, out);
    else if (r.name == "native") run_native(r, config, lines, out);
    else if (r.name == "tlm" || r.name == "tlm_qk") run_tlm(r, config, lines, out);
    else run_pin(r, config, lines, out);
    if (out.normals != out.expected_normals) ++out.errors;
    out.normals_per_s = out.run_s > 0 ? static_cast<double>(out.normals) / out.run_s : 0;
    return out;
}

}  // namespace normgen::bench
