#include <normgen/ref/variant.hpp>

#include <normgen/ref/input_error.hpp>

namespace normgen {

Variant Variant::patent() {
    Variant v;
    v.name = "patent";
    v.flip_flop_set = FlipFlopSet::grounded;
    v.ff41_data = Ff41Data::q_of_39;          // the netlist (claims and description) wires Q
    v.mux_select = MuxSelect::text;
    v.start_edge = StartEdge::leading_falling;
    v.pin27_wiring = Pin27Wiring::claim;
    v.counter_load = CounterLoad::n_minus_2;
    return v;
}

Variant Variant::corrected() { return Variant{}; }

Variant Variant::by_name(const std::string& name) {
    if (name == "patent") return patent();
    if (name == "corrected") return corrected();
    throw FieldError({"variant"}, "variant must be patent or corrected, got '" + name + "'");
}

// With the 74193 reading, the borrow pulse appears during the strobe after the count reaches
// zero, so a load of k gives k + 1 strobes (measured in tb/tests, docs/open-points.md OP9).
long long Variant::strobes_per_line(long long pixels) const { return counter_value(pixels) + 1; }

long long Variant::counter_value(long long pixels) const {
    return counter_load == CounterLoad::n_minus_2 ? pixels - 2 : pixels - 3;
}

namespace {
template <typename E>
struct Names;
#define NORMGEN_NAMES(E, A, a, B, b) \
    template <> \
    struct Names<E> { \
        static const char* name(E e) { return e == E::A ? (a) : (b); } \
    };
NORMGEN_NAMES(FlipFlopSet, grounded, "grounded", inactive, "inactive")
NORMGEN_NAMES(Ff41Data, q_of_39, "q", inverted_q_of_39, "qn")
NORMGEN_NAMES(MuxSelect, text, "text", working, "working")
NORMGEN_NAMES(StartEdge, leading_falling, "falling", rising, "rising")
NORMGEN_NAMES(Pin27Wiring, description, "description", claim, "claim")
NORMGEN_NAMES(CounterLoad, n_minus_2, "n-2", n_minus_3, "n-3")
#undef NORMGEN_NAMES

template <typename E>
E parse_two(const std::string& text, const char* field, E first, E second) {
    if (text == Names<E>::name(first)) return first;
    if (text == Names<E>::name(second)) return second;
    throw FieldError({field}, std::string(field) + " must be " + Names<E>::name(first) + " or " +
                                  Names<E>::name(second) + ", got '" + text + "'");
}
}  // namespace

FlipFlopSet parse_flip_flop_set(const std::string& t) {
    return parse_two(t, "flip_flop_set", FlipFlopSet::grounded, FlipFlopSet::inactive);
}
Ff41Data parse_ff41_data(const std::string& t) {
    return parse_two(t, "ff41_data", Ff41Data::q_of_39, Ff41Data::inverted_q_of_39);
}
MuxSelect parse_mux_select(const std::string& t) {
    return parse_two(t, "mux_select", MuxSelect::text, MuxSelect::working);
}
StartEdge parse_start_edge(const std::string& t) {
    return parse_two(t, "start_edge", StartEdge::leading_falling, StartEdge::rising);
}
Pin27Wiring parse_pin27_wiring(const std::string& t) {
    return parse_two(t, "pin27_wiring", Pin27Wiring::description, Pin27Wiring::claim);
}
CounterLoad parse_counter_load(const std::string& t) {
    return parse_two(t, "counter_load", CounterLoad::n_minus_2, CounterLoad::n_minus_3);
}

std::vector<std::pair<std::string, std::string>> Variant::describe() const {
    return {{"variant", name},
            {"ff_set", Names<FlipFlopSet>::name(flip_flop_set)},
            {"ff41_d", Names<Ff41Data>::name(ff41_data)},
            {"mux_select", Names<MuxSelect>::name(mux_select)},
            {"start_edge", Names<StartEdge>::name(start_edge)},
            {"pin27_wiring", Names<Pin27Wiring>::name(pin27_wiring)},
            {"counter_load", Names<CounterLoad>::name(counter_load)}};
}

}  // namespace normgen
