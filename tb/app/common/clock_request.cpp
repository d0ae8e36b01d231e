#include "app/common/clock_request.hpp"

#include <cmath>

#include <normgen/ref/input_error.hpp>

namespace normgen::tb {

using sc_core::sc_time;

double parse_clock_ns(const OptionValues& o) {
    const double ns = o.real("--clock-ns", 100.0, 0.0, 1e9);
    const double half_ps = ns * 1000 / 2;
    if (half_ps < 1 || std::fabs(half_ps - std::round(half_ps)) > 1e-6)
        throw InputError(
            "--clock-ns must be a multiple of 0.002 (2 ps: each half period of clock 32 a whole 1 ps), "
            "in [0.002, 1e+09], got '" +
            o.text("--clock-ns", "") + "'");
    return ns;
}

sc_time parse_quantum(const OptionValues& o) {
    const sc_time quantum(o.real("--quantum-ns", 1000, 0.0, 1e9), sc_core::SC_NS);
    if (quantum == sc_core::SC_ZERO_TIME)
        throw InputError("--quantum-ns must be at least 0.001 (the 1 ps time resolution), got '" +
                         o.text("--quantum-ns", "") + "'");
    return quantum;
}

}  // namespace normgen::tb
