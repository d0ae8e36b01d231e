#include "app/common/clock_request.hpp"

#include <cmath>

#include "app/common/device_options.hpp"
#include "app/common/field_text.hpp"
#include <normgen/ref/input_error.hpp>

namespace normgen::tb {

using sc_core::sc_time;

cli::NumberOption clock_ns_declaration(const std::string& help) {
    return {"--clock-ns", "P", help, 0, max_clock_ns, Lower::open, default_clock_ns};
}

cli::NumberOption quantum_ns_declaration(const std::string& help) {
    return {"--quantum-ns", "Q", help, 0, max_quantum_ns, Lower::open, std::nullopt};
}

double clock_ns(const std::optional<double>& given) {
    const double ns = given.value_or(default_clock_ns);
    const double half_ps = ns * 1000 / 2;
    if (half_ps < 1 || std::fabs(half_ps - std::round(half_ps)) > 1e-6)
        throw InputError(
            "--clock-ns must be a multiple of 0.002 (2 ps: each half period of clock 32 a whole 1 ps), "
            "in [0.002, 1e+09], got '" +
            exact_text(ns) + "'");
    return ns;
}

sc_time quantum(double ns) {
    const sc_time quantum(ns, sc_core::SC_NS);
    if (quantum == sc_core::SC_ZERO_TIME)
        throw InputError("--quantum-ns must be at least 0.001 (the 1 ps time resolution), got '" + exact_text(ns) +
                         "'");
    return quantum;
}

}  // namespace normgen::tb
