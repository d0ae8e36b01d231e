#include "app/compare/session.hpp"

#include <algorithm>

#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "tlm/outcome_compare.hpp"
#include <normgen/tlm/supported_config.hpp>
#include "app/common/clock_request.hpp"

namespace normgen::tb {

namespace {
// Both models' outcomes are kept, so the normals of a compare are bounded (docs/performance.md).
constexpr long long max_compared_normals = 1LL << 24;
}  // namespace

CompareRequest compare_request(const OptionValues& o) {
    const DeviceConfig config = parse_device_config(o);
    if (const std::string why = tlm_model::unsupported_reason(config); !why.empty())
        throw InputError(
            "the TLM model does not imitate a device that cannot work (" + why +
            "); compare a working configuration, e.g. --variant corrected --carry-in 0 --counter-load n-2");
    CompareRequest request;
    RandomLineOptions& random = request.lines;
    const long long most = std::min(config.max_pixels(), max_compared_normals);
    const std::string up_to =
        most == config.max_pixels() ? "the largest line counter 14 holds" : "the normals compare keeps";
    random.min_pixels = o.integer("--min-pixels", 3, 3, most, "up to " + up_to);
    random.max_pixels = o.integer("--max-pixels", std::clamp(1024LL, random.min_pixels, most), random.min_pixels, most,
                                  "from --min-pixels up to " + up_to);
    // Both initiators keep every normal: bound the worst case, every line of --max-pixels.
    random.count =
        o.integer("--lines", 1000, 1, std::max(1LL, std::min(10000000LL, max_compared_normals / random.max_pixels)),
                  "at most " + std::to_string(max_compared_normals) + " normals of --max-pixels lines");
    random.seed = static_cast<unsigned long long>(o.integer("--seed", 1, 0, 1LL << 62));
    random.reset_fraction = o.real("--reset-fraction", 0.05, 0.0, 1.0, OptionValues::Lower::closed);
    request.shown = static_cast<std::size_t>(o.integer("--show", 10, 0, 1000000));
    TlmBenchOptions& options = request.bench;
    options.config = config;
    options.clock_period = sc_core::sc_time(parse_clock_ns(o), sc_core::SC_NS);
    if (o.has("--quantum-ns")) options.quantum = parse_quantum(o);
    return request;
}

int compare_session(const CompareRequest& request, std::ostream& out) {
    const TlmBenchOptions& options = request.bench;
    TlmBench bench("compare", options, {TlmTarget::tlm_model, TlmTarget::pin_transactor});
    for (const auto& line : random_tlm_lines(options.config, request.lines, options.clock_period, options.timing))
        bench.add_line(line);
    const bool finished = bench.run();
    const OutcomeComparison c =
        compare_outcomes(bench.initiator(0).outcomes(), bench.initiator(1).outcomes(), request.shown);
    for (const auto& s : c.shown) out << "difference: " << s << '\n';
    const long long bus_errors = bench.initiator(0).bus_errors() + bench.initiator(1).bus_errors();
    out << "compare: " << c.lines << " line(s), " << c.normals << " normals, " << c.differences << " difference(s), "
        << bus_errors << " bus error(s); simulated " << sc_core::sc_time_stamp().to_string() << " at a clock period of "
        << options.clock_period.to_string() << '\n';
    const bool same = finished && c.differences == 0 && bus_errors == 0;
    if (!finished) out << "the simulation time budget ran out before both initiators finished\n";
    out << "result: " << (same ? "IDENTICAL" : "DIFFERENT") << '\n';
    return same ? 0 : 1;
}

}  // namespace normgen::tb
