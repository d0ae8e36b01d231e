#pragma once
// One switch per open point (docs/open-points.md) where the literal text and a working device differ
// (docs/open-points.md). `patent` and `corrected` are presets over these switches; the adder
// carry-in (OP1) lives in ArithConfig and is set by the same presets (DeviceConfig).
#include <string>
#include <vector>

namespace normgen {

enum class FlipFlopSet { grounded, inactive };          // OP3: S of flip-flops 39/41
enum class Ff41Data { q_of_39, inverted_q_of_39 };       // OP4: D of flip-flop 41
enum class MuxSelect { text, working };                 // OP5: 35 = 0 selects input 2 (text) / input 1
enum class StartEdge { leading_falling, rising };       // OP6: edge of pin 31 that sets flip-flop 39
enum class Pin27Wiring { description, claim };          // OP8: 27 -> 3,7,11 / claim's 3,4,11
enum class CounterLoad { n_minus_2, n_minus_3 };        // OP9: value the set-up loads into counter 14

struct Variant {
    std::string name = "corrected";
    FlipFlopSet flip_flop_set = FlipFlopSet::inactive;
    Ff41Data ff41_data = Ff41Data::q_of_39;
    MuxSelect mux_select = MuxSelect::working;
    StartEdge start_edge = StartEdge::rising;
    Pin27Wiring pin27_wiring = Pin27Wiring::description;
    CounterLoad counter_load = CounterLoad::n_minus_3;

    static Variant patent();
    static Variant corrected();
    static Variant by_name(const std::string& name);     // throws FieldError (variant)

    // Normals the device strobes on pin 34 for a line of `pixels`, if its control unit runs.
    long long strobes_per_line(long long pixels) const;
    long long counter_value(long long pixels) const;

    // "key=value" lines, one per switch, for reports and CSV headers.
    std::vector<std::pair<std::string, std::string>> describe() const;
};

// Parsers of the switches by their names; each throws FieldError naming the Variant field.
FlipFlopSet parse_flip_flop_set(const std::string& text);
Ff41Data parse_ff41_data(const std::string& text);
MuxSelect parse_mux_select(const std::string& text);
StartEdge parse_start_edge(const std::string& text);
Pin27Wiring parse_pin27_wiring(const std::string& text);
CounterLoad parse_counter_load(const std::string& text);

}  // namespace normgen
