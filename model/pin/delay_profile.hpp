#pragma once
// Propagation delay of each block type: zero by default (the cycle view), or the typical delays
// of the 74-series parts the text implies (the K155 family of its day; docs/device.md).
// Each block's output is delayed by its type's delay (transport: every change arrives); see
// docs/timing.md for the parts, the figures and what they do to Fig. 5.
#include <systemc>

#include <array>
#include <string>

namespace normgen::pin {

struct DelayProfile {
    sc_core::sc_time gate = sc_core::SC_ZERO_TIME;        // AND 38/42/45/48, inverters 40/43
    sc_core::sc_time flip_flop = sc_core::SC_ZERO_TIME;   // D flip-flops 39/41
    sc_core::sc_time counter = sc_core::SC_ZERO_TIME;     // counter 14 (count-down input -> borrow 37)
    sc_core::sc_time reg = sc_core::SC_ZERO_TIME;         // registers 13/46/49
    sc_core::sc_time mux = sc_core::SC_ZERO_TIME;         // multiplexers 44/47
    sc_core::sc_time multiplier = sc_core::SC_ZERO_TIME;  // multipliers 2/6/10
    sc_core::sc_time adder = sc_core::SC_ZERO_TIME;       // adders 1/5/9

    // The block-type names the command line uses (`--delay gate=10ns,...`), in field order.
    static constexpr std::array<const char*, 7> block_types{"gate", "flip-flop",  "counter", "register",
                                                            "mux",  "multiplier", "adder"};

    // The field of a block type, or nullptr for an unknown name.
    sc_core::sc_time* of(const std::string& type) {
        sc_core::sc_time* fields[] = {&gate, &flip_flop, &counter, &reg, &mux, &multiplier, &adder};
        for (std::size_t i = 0; i < block_types.size(); ++i)
            if (type == block_types[i]) return fields[i];
        return nullptr;
    }
    sc_core::sc_time of(const std::string& type) const { return *const_cast<DelayProfile*>(this)->of(type); }

    bool is_zero() const {
        for (const char* type : block_types)
            if (of(type) != sc_core::SC_ZERO_TIME) return false;
        return true;
    }

    // Typical (25 C, 5 V, 15 pF) delays of low-power Schottky TTL, the larger of tPLH / tPHL,
    // from the TI TTL data book; K155 (standard TTL) parts are within a few ns of these.
    static DelayProfile typical(int width) {
        using sc_core::SC_NS;
        DelayProfile p;
        p.gate = sc_core::sc_time(10, SC_NS);       // 74LS08 AND tPHL 10 ns, 74LS04 inverter tPHL 10 ns
        p.flip_flop = sc_core::sc_time(25, SC_NS);  // 74LS74A clock -> Q tPHL 25 ns (tPLH 13 ns)
        p.counter = sc_core::sc_time(16, SC_NS);    // 74LS193 count-down -> borrow 16 ns
        p.reg = sc_core::sc_time(21, SC_NS);        // 74LS174 clock -> Q tPHL 21 ns (74LS374: 19 ns)
        p.mux = sc_core::sc_time(15, SC_NS);        // 74LS157 select -> Y 15 ns (data -> Y 9 ns)
        // Not a single part: a 17 x 16 array of 74S274 4x4 multipliers (45 ns) reduced by a
        // 74S275 Wallace tree and a carry-lookahead final adder, TI's figure for a 16 x 16
        // product being about 100 ns typical. An estimate for W, C near 16; override it with
        // `--delay multiplier=...` for other widths.
        p.multiplier = sc_core::sc_time(100, SC_NS);
        // A ripple chain of ceil(W/4) 74LS283s: A/B -> C4 12 ns, C0 -> C4 15 ns per middle stage,
        // C0 -> sum 16 ns in the last (58 ns at W = 16).
        const int stages = (width + 3) / 4;
        p.adder = sc_core::sc_time(12 + 15 * (stages > 2 ? stages - 2 : 0) + 16, SC_NS);
        return p;
    }
};

}  // namespace normgen::pin
