#pragma once
// Open point 10: which input register 46 / 49 took on the write edge on which 35 fell, as the
// timing checker classifies it (docs/timing.md).
#include <systemc>

#include <optional>
#include <string>

namespace normgen::tb {

// What register 46 / 49 held after the write edge on which 35 fell (open point 10).
enum class Op10Outcome { feedback, pin_data, indistinguishable, neither };
const char* to_string(Op10Outcome outcome);

struct Op10Capture {
    std::string register_name;          // "slice_x.register_4.register_49"
    int figure_register = 0;            // 46 (Fig. 3) or 49 (Fig. 4)
    sc_core::sc_time edge_time;
    Op10Outcome outcome = Op10Outcome::neither;
    std::optional<sc_core::sc_time> mux_change;  // first change of the mux output after 35 fell
    bool by_reset = false;              // 35 fell because of a reset pulse on 33, not a clock edge
    // Mux change minus write edge in ns: > 0 the write came first (it kept the old selection).
    std::optional<double> mux_skew_ns() const;
};

}  // namespace normgen::tb
