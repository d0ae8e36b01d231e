#pragma once
// Where the first line's story happens in a VCD of `normgen run`: the first load pulse on pins
// 27-30, Start on 31, the strobes on 34 and the fall of 35, read back from the file's start (the
// scan stops at 35's first fall). The GTKWave session opens on them.
#include <cstdint>
#include <istream>
#include <optional>
#include <vector>

namespace normgen::report {

struct FirstLine {
    std::optional<std::uint64_t> first_load_ps;  // the first edge on 27-30 after time 0
    std::optional<std::uint64_t> start_ps;       // 31 falls: the Start pulse begins
    std::vector<std::uint64_t> strobes_ps;       // 34 rises, up to 35's fall
    std::optional<std::uint64_t> busy_fall_ps;   // 35 falls after it rose: the line is done
};

// The device's pins under the scope SystemC.device; times in ps whatever the VCD's timescale.
// A VCD without these pins, or cut short, leaves the fields it did not reach empty.
FirstLine first_line_landmarks(std::istream& vcd);

}  // namespace normgen::report
