// pin::spawn_method / spawn_thread: the processes SC_METHOD / SC_THREAD would make, in a module
// whose constructor takes more than its name (each test its own process: SystemC elaborates once).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <normgen/pin/process.hpp>
#include <normgen/pin/types.hpp>

using namespace normgen::pin;
using sc_core::SC_NS;
using sc_core::sc_time;

namespace {
// Sensitive before its port is bound: to the port, to an event finder and to an event.
struct Counter : sc_core::sc_module {
    WireIn in{"in"};
    std::vector<std::string> order;
    int at_start = 0;

    Counter(sc_core::sc_module_name name, const sc_core::sc_event& kick) : sc_module(name) {
        spawn_method(*this, &Counter::changed, "changed", {in}, FirstRun::on_trigger);
        spawn_method(*this, &Counter::rose, "rose", {in.pos()}, FirstRun::on_trigger);
        spawn_method(*this, &Counter::kicked, "kicked", {kick}, FirstRun::on_trigger);
        spawn_method(*this, &Counter::started, "started", {kick});
    }
    void changed() { order.push_back("changed"); }
    void rose() { order.push_back("rose"); }
    void kicked() { order.push_back("kicked"); }
    void started() { ++at_start; }
};

// The same three methods made by the macros (SC_CTOR: a constructor taking only the name).
SC_MODULE(MacroCounter) {
    WireIn in{"in"};
    std::vector<std::string> order;
    const sc_core::sc_event* kick = nullptr;

    SC_CTOR(MacroCounter) {}
    void make_processes(const sc_core::sc_event& k) {
        SC_METHOD(changed);
        sensitive << in;
        dont_initialize();
        SC_METHOD(rose);
        sensitive << in.pos();
        dont_initialize();
        SC_METHOD(kicked);
        sensitive << k;
        dont_initialize();
    }
    void changed() { order.push_back("changed"); }
    void rose() { order.push_back("rose"); }
    void kicked() { order.push_back("kicked"); }
};

struct Driver : sc_core::sc_module {
    WireOut out{"out"};
    sc_core::sc_event& kick;
    sc_core::sc_process_handle thread;
    Driver(sc_core::sc_module_name name, sc_core::sc_event& k)
        : sc_module(name), kick(k), thread(spawn_thread(*this, &Driver::run, "run")) {}
    void run() {
        wait(sc_time(10, SC_NS));
        out.write(true);
        wait(sc_time(10, SC_NS));
        out.write(false);
        kick.notify(sc_time(5, SC_NS));
    }
};
}  // namespace

TEST(Process, SpawnedProcessesAreWhatTheMacrosMake) {
    sc_core::sc_event kick("kick");
    Wire wire("wire");
    Counter counter("counter", kick);
    MacroCounter macro("macro");
    macro.make_processes(kick);
    Driver driver("driver", kick);
    EXPECT_STREQ(driver.thread.name(), "driver.run");
    counter.in(wire);
    macro.in(wire);
    driver.out(wire);
    sc_core::sc_start(sc_time(100, SC_NS));

    std::vector<std::string> names;
    for (sc_core::sc_object* child : counter.get_child_objects())
        if (sc_core::sc_process_handle(child).valid()) names.emplace_back(child->name());
    EXPECT_EQ(names,
              (std::vector<std::string>{"counter.changed", "counter.rose", "counter.kicked", "counter.started"}));
    EXPECT_EQ(driver.thread.proc_kind(), sc_core::SC_THREAD_PROC_);
    EXPECT_TRUE(driver.thread.terminated());  // it ran to its end

    // Not at time 0 (dont_initialize); the rise wakes two in one delta, in the kernel's order,
    // which is the macros' order.
    EXPECT_EQ(counter.order, (std::vector<std::string>{"rose", "changed", "changed", "kicked"}));
    EXPECT_EQ(counter.order, macro.order);
    EXPECT_EQ(counter.at_start, 2);  // once at time 0, once on the kick
}
