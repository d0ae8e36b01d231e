#include "sim/line_driver.hpp"

#include <normgen/pin/process.hpp>

namespace normgen::tb {

using sc_core::sc_time;

LineDriver::LineDriver(sc_core::sc_module_name name, sc_time clock_period, const DriverTiming& timing)
    : sc_module(name), period_(clock_period), timing_(timing) {
    pin::spawn_thread(*this, &LineDriver::run, "run");
    // Counted by methods, not sampled by the thread: on a fast clock a whole line can rise and
    // fall on 35 while the thread is still inside the Start pulse.
    pin::spawn_method(*this, &LineDriver::count_busy_rise, "count_busy_rise", {pin_35_busy.pos()},
                      pin::FirstRun::on_trigger);
    pin::spawn_method(*this, &LineDriver::count_strobe, "count_strobe", {pin_34_valid.pos()},
                      pin::FirstRun::on_trigger);
}

void LineDriver::idle_levels() {
    // Strobes rest high: AND 45/48 pass net 36 to the registers only while 27/28 are high.
    for (pin::WireOut* p :
         {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos, &pin_30_load_n, &pin_31_start_n, &pin_33_reset_n})
        p->write(true);
}

void LineDriver::low_pulse(pin::WireOut& pin) { tb::low_pulse(pin, timing_); }

void LineDriver::reset_pulse() { low_pulse(pin_33_reset_n); }

void LineDriver::load_overlapping(const LineJob& job) {
    // Same data, but 27, 28 and 29 low together: each register still writes on its own rising edge.
    put_line_data(*this, job.setup);
    wait(timing_.setup);
    for (pin::WireOut* p : {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos}) {
        p->write(false);
        wait(timing_.pulse / 2);
    }
    for (pin::WireOut* p : {&pin_27_write_n0, &pin_28_write_n1, &pin_29_write_cos}) {
        p->write(true);
        wait(timing_.pulse / 2);
    }
    wait(timing_.hold);
    low_pulse(pin_30_load_n);
}

void LineDriver::load(const LineJob& job) { load_line(*this, job.setup, timing_); }

bool LineDriver::wait_until(const std::function<bool()>& done, sc_time timeout, const sc_core::sc_event& change) {
    const sc_time deadline = sc_core::sc_time_stamp() + timeout;
    while (!done()) {
        const sc_time now = sc_core::sc_time_stamp();
        if (now >= deadline) return false;
        wait(deadline - now, change);
    }
    return true;
}

bool LineDriver::wait_for(bool busy_level, sc_time timeout) {
    return wait_until([this, busy_level] { return pin_35_busy.read() == busy_level; }, timeout,
                      pin_35_busy.value_changed_event());
}

bool LineDriver::await_strobes(long long count, long long strobes_before) {
    const long long cycles = count + timing_.timeout_margin_cycles;
    if (wait_until([&] { return strobes_ - strobes_before >= count; }, static_cast<double>(cycles) * period_,
                   pin_34_valid.value_changed_event()))
        return true;
    errors_.error("no-strobes", "fewer than " + std::to_string(count) + " strobes on 34 before the planned misuse");
    return false;
}

void LineDriver::misuse_mid_line(const LineJob& job) {
    wait(period_ / 4);  // into the strobe's high phase, away from the clock edges
    switch (job.misuse) {
        case Misuse::start_while_busy: low_pulse(pin_31_start_n); break;
        case Misuse::load_while_busy:
            low_pulse(pin_27_write_n0);
            low_pulse(pin_28_write_n1);
            break;
        case Misuse::clock_stopped:
            if (clock_) {
                clock_->stop();
                wait(static_cast<double>(job.stop_cycles) * period_);
                clock_->start();
            }
            break;
        case Misuse::load_held_low: pin_30_load_n.write(false); break;
        default: break;
    }
}

LineEnd LineDriver::await_end(const LineJob& job, long long busy_rises_before, long long strobes_before) {
    if (!wait_until([&] { return busy_rises_ > busy_rises_before; }, timing_.pulse + 2 * period_,
                    pin_35_busy.value_changed_event())) {
        errors_.error("no-busy", "35 did not rise within two clock periods of Start");
        return LineEnd::timed_out;
    }
    long long cycles = job.expected_strobes + timing_.timeout_margin_cycles;
    if (job.misuse == Misuse::reset_mid_line) {
        await_strobes(job.after_strobes, strobes_before);
        wait(period_ / 4);
        reset_pulse();
        if (pin_35_busy.read()) errors_.error("reset", "35 still 1 after a reset pulse on 33");
        return LineEnd::reset;
    }
    if (is_mid_line(job.misuse) && await_strobes(job.after_strobes, strobes_before)) {
        misuse_mid_line(job);
        cycles += job.misuse == Misuse::clock_stopped ? job.stop_cycles : 0;
    }
    if (!wait_for(false, static_cast<double>(cycles) * period_)) {
        errors_.error("stuck-busy", "35 did not fall within " + std::to_string(cycles) + " clock periods of Start");
        return LineEnd::timed_out;
    }
    return LineEnd::finished;
}

bool LineDriver::recover() {
    pin_30_load_n.write(true);
    reset_pulse();
    return !pin_35_busy.read();
}

void LineDriver::run() {
    idle_levels();
    wait(timing_.hold);
    reset_pulse();
    if (pin_35_busy.read()) errors_.error("stuck-busy", "35 = 1 right after the power-up reset pulse on 33");
    for (const LineJob& job : jobs_) {
        if (pin_35_busy.read() && !wait_for(false, 2 * period_))
            errors_.error("load-while-busy", "35 = 1 when the next line is loaded");
        if (job.misuse == Misuse::overlapping_writes) load_overlapping(job);
        else if (job.misuse != Misuse::start_without_load) load(job);
        for (LineListener* l : listeners_) l->begin_line(job);
        const long long busy_rises_before = busy_rises_, strobes_before = strobes_;
        low_pulse(pin_31_start_n);
        const LineEnd end = await_end(job, busy_rises_before, strobes_before);
        for (LineListener* l : listeners_) l->end_line(end);
        ++lines_done_;
        // A device that never became ready gets a reset; if even that cannot clear 35 there is
        // nothing more to drive.
        if (end == LineEnd::timed_out && !recover()) break;
        wait(timing_.hold);
    }
    finished_ = true;
    sc_core::sc_stop();
}

}  // namespace normgen::tb
