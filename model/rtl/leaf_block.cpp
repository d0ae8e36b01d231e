#include <normgen/rtl/leaf_block.hpp>

#include <normgen/pin/adder.hpp>
#include <normgen/pin/and_gate.hpp>
#include <normgen/pin/d_flip_flop.hpp>
#include <normgen/pin/data_register.hpp>
#include <normgen/pin/down_counter.hpp>
#include <normgen/pin/inverter.hpp>
#include <normgen/pin/multiplexer.hpp>
#include <normgen/pin/multiplier.hpp>
#include <normgen/pin/shift_wiring.hpp>

namespace normgen::rtl {

std::optional<LeafBlock> describe_leaf(const sc_core::sc_module& block) {
    using namespace normgen::pin;
    if (auto* a = dynamic_cast<const Adder*>(&block)) {
        const int w = a->width();
        return LeafBlock{"adder", {{"W", w}}, {{"in_a", w}, {"in_b", w}, {"out", w}}};
    }
    if (auto* m = dynamic_cast<const Multiplier*>(&block)) {
        const int w = m->arith().width, c = m->arith().cos_width;
        const bool nearest = m->arith().rounding == ref::Rounding::nearest;
        return LeafBlock{
            "multiplier", {{"W", w}, {"C", c}, {"NEAREST", nearest}}, {{"in_1", c}, {"in_2", w + 1}, {"out", w}}};
    }
    if (auto* mux = dynamic_cast<const Multiplexer*>(&block)) {
        // The bus width is the register's: the multiplexer itself does not know it.
        auto* parent = dynamic_cast<const sc_core::sc_module*>(mux->get_parent_object());
        int w = 0;
        for (auto* sibling : parent->get_child_objects())
            if (auto* r = dynamic_cast<const DataRegister*>(sibling)) w = r->width();
        return LeafBlock{"multiplexer",
                         {{"W", w}, {"ZERO_SELECTS_IN_1", mux->zero_selects_in_1()}},
                         {{"in_1", w}, {"in_2", w}, {"out", w}}};
    }
    if (auto* s = dynamic_cast<const ShiftWiring*>(&block)) {
        auto* parent = dynamic_cast<const sc_core::sc_module*>(s->get_parent_object());
        int w = 0;
        for (auto* sibling : parent->get_child_objects())
            if (auto* a = dynamic_cast<const Adder*>(sibling)) w = a->width();
        return LeafBlock{"shift_wiring", {{"W", w}}, {{"in", w}, {"out", w + 1}}};
    }
    if (auto* r = dynamic_cast<const DataRegister*>(&block)) {
        const int w = r->width();
        if (r->output() == RegisterOutput::inverted)
            return LeafBlock{"data_register_inverted", {{"W", w}}, {{"data", w}, {"out_n", w}}};
        return LeafBlock{"data_register", {{"W", w}}, {{"data", w}, {"out", w}}};
    }
    if (auto* c = dynamic_cast<const DownCounter*>(&block))
        return LeafBlock{"down_counter", {{"K", c->width()}}, {{"data", c->width()}}};
    if (auto* f = dynamic_cast<const DFlipFlop*>(&block))
        return LeafBlock{"d_flip_flop", {{"RISING", f->edge() == ClockEdge::rising}}, {}};
    if (dynamic_cast<const AndGate*>(&block)) return LeafBlock{"and_gate", {}, {}};
    if (dynamic_cast<const Inverter*>(&block)) return LeafBlock{"inverter", {}, {}};
    return std::nullopt;
}

}  // namespace normgen::rtl
