#pragma once
// A module's static processes without SC_HAS_PROCESS (deprecated in IEEE 1666-2023; SC_METHOD
// and SC_THREAD need it in every module whose constructor takes more than its name). Called in
// the module's constructor, spawn_method / spawn_thread make what SC_METHOD / SC_THREAD make: a
// process named `name` under the module, created at the same point of elaboration (so in the
// same place of the kernel's process order), its static sensitivity and dont_initialize given as
// IEEE 1666 sc_spawn_options (port and event-finder sensitivity is resolved when the ports are
// bound, at the end of elaboration, as for `sensitive <<`).
//
// The process is created through the kernel call SC_METHOD / SC_THREAD expand to, the member
// function itself as the entry, rather than through sc_spawn: sc_spawn runs a functor behind a
// virtual call on every activation (its measured cost: docs/performance.md, "Processes without
// SC_HAS_PROCESS"). This header is the one place to change should a kernel no longer offer that call.
#include <systemc>

#include <initializer_list>

namespace normgen::pin {

// One entry of a static sensitivity list: a port (its default event), an event finder
// (`clk.pos()`) or an event.
class Trigger {
public:
    Trigger(sc_core::sc_port_base& port) : port_(&port) {}           // NOLINT(google-explicit-constructor)
    Trigger(sc_core::sc_event_finder& finder) : finder_(&finder) {}  // NOLINT(google-explicit-constructor)
    Trigger(const sc_core::sc_event& event) : event_(&event) {}      // NOLINT(google-explicit-constructor)

    void add_to(sc_core::sc_spawn_options& options) const {
        if (port_) options.set_sensitivity(port_);
        else if (finder_) options.set_sensitivity(finder_);
        else options.set_sensitivity(event_);
    }

private:
    sc_core::sc_port_base* port_ = nullptr;
    sc_core::sc_event_finder* finder_ = nullptr;
    const sc_core::sc_event* event_ = nullptr;
};

// Whether the kernel runs the process once at the start of simulation (SystemC's default) or
// first on a trigger (dont_initialize()).
enum class FirstRun { at_start, on_trigger };

namespace detail {
inline void set(sc_core::sc_spawn_options& options, std::initializer_list<Trigger> sensitivity, FirstRun first) {
    for (const Trigger& t : sensitivity) t.add_to(options);
    if (first == FirstRun::on_trigger) options.dont_initialize();
}
}  // namespace detail

// `module.*body` as a method process `name`; call in Module's constructor.
template <typename Module>
sc_core::sc_process_handle spawn_method(Module& module, void (Module::*body)(), const char* name,
                                        std::initializer_list<Trigger> sensitivity,
                                        FirstRun first = FirstRun::at_start) {
    sc_core::sc_spawn_options options;
    options.spawn_method();
    detail::set(options, sensitivity, first);
    return sc_core::sc_get_curr_simcontext()->create_method_process(
        name, false, static_cast<sc_core::SC_ENTRY_FUNC>(body), &module, &options);
}

// `module.*body` as a thread process `name`; call in Module's constructor.
template <typename Module>
sc_core::sc_process_handle spawn_thread(Module& module, void (Module::*body)(), const char* name,
                                        std::initializer_list<Trigger> sensitivity = {},
                                        FirstRun first = FirstRun::at_start) {
    sc_core::sc_spawn_options options;
    detail::set(options, sensitivity, first);
    return sc_core::sc_get_curr_simcontext()->create_thread_process(
        name, false, static_cast<sc_core::SC_ENTRY_FUNC>(body), &module, &options);
}

}  // namespace normgen::pin
