#include "app/compare/session.hpp"

#include <algorithm>

#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>
#include "tlm/outcome_compare.hpp"
#include <normgen/tlm/supported_config.hpp>
#include "app/common/clock_request.hpp"

namespace normgen::tb {

CompareRequest compare_request(const CompareOptions& o) {
    const DeviceConfig config = device_config(o.device);
    if (const std::string why = tlm_model::unsupported_reason(config); !why.empty())
        throw FieldError(
            tlm_model::unsupported_fields(config),
            "the TLM model does not imitate a device that cannot work (" + why +
                "); compare a working configuration, e.g. --variant corrected --carry-in 0 --counter-load n-2");
    CompareRequest request;
    RandomLineOptions& random = request.lines;
    const long long most = std::min(config.max_pixels(), max_compared_normals);
    const std::string up_to =
        most == config.max_pixels() ? "the largest line counter 14 holds" : "the normals compare keeps";
    const cli::IntegerOption& min_pixels = cli::min_pixels_option;
    const cli::IntegerOption& max_pixels = cli::max_pixels_option;
    const cli::IntegerOption& lines = cli::compare_lines_option;
    random.min_pixels = min_pixels.read(o.min_pixels, most, "up to " + up_to);
    random.max_pixels =
        max_pixels.read(o.max_pixels, random.min_pixels, most,
                        std::clamp(*max_pixels.fallback, random.min_pixels, most), "from --min-pixels up to " + up_to);
    // Both initiators keep every normal: bound the worst case, every line of --max-pixels.
    random.count = lines.read(o.lines, std::max(1LL, std::min(lines.max, max_compared_normals / random.max_pixels)),
                              "at most " + std::to_string(max_compared_normals) + " normals of --max-pixels lines");
    random.seed = static_cast<unsigned long long>(cli::compare_seed_option.read(o.seed));
    random.reset_fraction = cli::compare_reset_fraction_option.read(o.reset_fraction);
    request.shown = static_cast<std::size_t>(cli::show_option.read(o.show));
    TlmBenchOptions& options = request.bench;
    options.config = config;
    options.clock_period = sc_core::sc_time(clock_ns(o.clock_ns), sc_core::SC_NS);
    if (o.quantum_ns) options.quantum = quantum(*o.quantum_ns);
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
