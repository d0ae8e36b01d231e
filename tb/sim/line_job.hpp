#pragma once
// What the driver is asked to do for one line, and the narrow interfaces through which the
// driver and the monitor tell the checkers what happens on the pins.
#include <systemc>

#include <array>

#include <normgen/ref/line_setup.hpp>
#include <normgen/pin/types.hpp>

namespace normgen::tb {

// Protocol misuse the driver can commit on purpose, to exercise the checkers (docs/misuse.md).
enum class Misuse {
    none,
    reset_mid_line,      // pulse 33 after `after_strobes` strobes
    start_while_busy,    // pulse 31 again after `after_strobes` strobes
    load_while_busy,     // pulse 27 and 28 after `after_strobes` strobes
    start_without_load,  // Start with no load since the last line
    clock_stopped,       // stop clock 32 for `stop_cycles` periods after `after_strobes` strobes
    load_held_low,       // pull 30 low after `after_strobes` strobes and keep it low
    overlapping_writes,  // load with the pulses on 27, 28, 29 overlapping
};

// The kinds committed while the line runs, after `after_strobes` strobes.
inline bool is_mid_line(Misuse m) {
    return m != Misuse::none && m != Misuse::start_without_load && m != Misuse::overlapping_writes;
}

struct LineJob {
    ref::LineSetup setup;
    long long expected_strobes = 0;   // what the variant's counter gives (Variant::strobes_per_line)
    Misuse misuse = Misuse::none;
    long long after_strobes = 0;
    long long stop_cycles = 4;
};

enum class LineEnd { finished, reset, timed_out };

// Told by the driver when a line starts (just before Start) and ends.
class LineListener {
public:
    virtual ~LineListener() = default;
    virtual void begin_line(const LineJob& job) = 0;
    virtual void end_line(LineEnd how) = 0;
};

struct Strobe {
    sc_core::sc_time time;
    std::array<pin::bus_t, 3> code{};
};

// Told by the monitor at each rising edge of pin 34.
class StrobeListener {
public:
    virtual ~StrobeListener() = default;
    virtual void on_strobe(const Strobe& strobe) = 0;
};

}  // namespace normgen::tb
