#pragma once
// Bus and wire types of the pin-level model. A bus carries a register code sign-extended to
// 64 bits; its width (W, C, ...) is a run-time parameter and is what the VCD shows.
#include <systemc>

#include <cstdint>
#include <string>
#include <type_traits>
#include <typeinfo>

namespace normgen::pin {

// A net: an sc_signal that keeps SC_ONE_WRITER's elaboration-time rule (one output port drives
// it) but drops its check on every write, which compares process handles and cost about 8 % of
// a pin-level run (docs/performance.md). Every writer in the model and the testbench writes
// through a port, so the port rule catches the wiring slips the write check would.
template <typename T>
class Net : public sc_core::sc_signal<T, sc_core::SC_UNCHECKED_WRITERS> {
    using Base = sc_core::sc_signal<T, sc_core::SC_UNCHECKED_WRITERS>;

public:
    using Base::Base;

    void register_port(sc_core::sc_port_base& port, const char* if_type) override {
        if (std::string(if_type) != typeid(sc_core::sc_signal_inout_if<T>).name()) return;
        if (driver_)
            SC_REPORT_ERROR(
                "normgen/net",
                (std::string(this->name()) + " has two drivers: " + driver_->name() + " and " + port.name()).c_str());
        driver_ = &port;
    }

    // sc_signal's read and (unchecked) write, compiled here: the library's explicit instances
    // for bool are out of line.
    const T& read() const override { return this->m_cur_val; }
    void write(const T& value) override {
        const bool changed = !(this->m_cur_val == value);
        this->m_new_val = value;
        if (changed) this->request_update();
    }

    // The update phase of sc_signal (and sc_signal<bool>) in one inline body: the same value
    // change, change stamp and event notifications in the same order, without the library's
    // out-of-line update() and do_update() calls (about 7 % of a pin-level run).
    void update() override {
        if constexpr (std::is_same_v<T, bool>) {
            if (this->m_reset_p) return Base::update();  // reset signals: the library's own path
        }
        if (this->m_new_val == this->m_cur_val) return;
        this->m_cur_val = this->m_new_val;
        this->m_change_stamp = this->simcontext()->change_stamp();
        this->notify_next_delta(this->m_change_event_p);
        if constexpr (std::is_same_v<T, bool>)
            this->notify_next_delta(this->m_cur_val ? this->m_posedge_event_p : this->m_negedge_event_p);
    }

private:
    const sc_core::sc_port_base* driver_ = nullptr;
};

using bus_t = std::int64_t;
using BusIn = sc_core::sc_in<bus_t>;
using BusOut = sc_core::sc_out<bus_t>;
using Bus = Net<bus_t>;
using WireIn = sc_core::sc_in<bool>;
using WireOut = sc_core::sc_out<bool>;
using Wire = Net<bool>;

}  // namespace normgen::pin
