#include "sim/timing_paths.hpp"

#include <iomanip>
#include <sstream>

namespace normgen::tb {

namespace {
double ns(const sc_core::sc_time& t) { return t.to_seconds() * 1e9; }
}  // namespace

std::string describe(const TimingPath& path) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << path.name << ": " << path.delay_ns << " ns against " << path.budget_ns
      << " ns, slack " << path.slack_ns() << " ns (" << path.blocks << "); minimum clock period " << path.min_period_ns
      << " ns";
    return s.str();
}

std::vector<TimingPath> clocked_paths(const pin::DelayProfile& d, sc_core::sc_time period, sc_core::sc_time setup) {
    const double p = ns(period), g = ns(d.gate), ff = ns(d.flip_flop), cnt = ns(d.counter), r = ns(d.reg),
                 mux = ns(d.mux), m = ns(d.multiplier), a = ns(d.adder), su = ns(setup);
    // Each path starts at an edge of 32: the write edge of 36 is a falling edge of 32 through
    // AND 42, inverter 43 and AND 45/48 (3 gates); the strobe on 34 is the next rising edge
    // through AND 42; flip-flop 41 is clocked by the falling edge through inverter 40.
    std::vector<TimingPath> paths;
    auto add = [&paths](std::string name, std::string blocks, double delay, double budget, double delay_per_p,
                        double fixed) {
        // budget = delay_per_p * P + fixed, so slack 0 at P = (delay - fixed) / delay_per_p
        paths.push_back({std::move(name), std::move(blocks), delay, budget, (delay - fixed) / delay_per_p});
    };
    add("write edge of 36 -> pins 24-26 settled at the strobe on 34",
        "32 fall, AND 42, inverter 43, AND 48, register 49, x2 wiring, multiplier, adder; set-up",
        3 * g + r + m + a + su, p / 2 + g, 0.5, g);
    add("write edge of 36 -> register 49 data (mux 47) at the next write edge",
        "register 49, x2 wiring, multiplier, adder, mux 47; set-up", r + m + a + mux + su, p, 1, 0);
    add("write edge of 36 -> register 46 data (mux 44) at the next write edge", "register 49, mux 44; set-up",
        r + mux + su, p, 1, 0);
    add("36 falls (count 0) -> borrow 37 resets 39 before flip-flop 41 is clocked",
        "32 rise, AND 42, inverter 43, counter 14 borrow, AND 38, flip-flop 39 R->Q; set-up of 41",
        3 * g + cnt + ff + su, p / 2 + g, 0.5, g);
    return paths;
}

}  // namespace normgen::tb
