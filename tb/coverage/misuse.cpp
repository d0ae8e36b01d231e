#include "coverage/misuse.hpp"

#include "coverage/model.hpp"

namespace normgen::coverage {

namespace {
enum When { before_start, first_strobes, mid_line, last_strobe };

When when(const MisuseSeen& seen) {
    if (!seen.mid_line) return before_start;
    if (seen.after_strobes >= seen.expected_strobes - 1) return last_strobe;
    return seen.after_strobes < 2 ? first_strobes : mid_line;  // after strobe 0 or 1
}
}  // namespace

Covergroup make_misuse() {
    Covergroup g("misuse");
    // In tb::Misuse's order; `none` is a clean line.
    g.coverpoint("kind")
        .value("none", 0, BinKind::ignore)
        .value("reset_mid_line", 1)
        .value("start_while_busy", 2)
        .value("load_while_busy", 3)
        .value("start_without_load", 4)
        .value("clock_stopped", 5)
        .value("load_held_low", 6)
        .value("overlapping_writes", 7);
    g.coverpoint("when").enumerated({"before_start", "first_strobes", "mid_line", "last_strobe"});
    g.coverpoint("line_end").enumerated({"finished", "reset", "timed_out"});
    // A kind committed before Start has no moment in the line, a mid-line kind no moment before it.
    g.cross("kind_x_when", {"kind", "when"}, 1, [](const std::vector<std::string>& b) {
        const bool before = b[0] == "start_without_load" || b[0] == "overlapping_writes";
        return before != (b[1] == "before_start");
    });
    return g;
}

void sample_misuse(const MisuseSeen& seen) {
    if (!active() || seen.kind == 0) return;
    model().misuse.sample({{"kind", static_cast<double>(seen.kind)},
                           {"when", static_cast<double>(when(seen))},
                           {"line_end", static_cast<double>(seen.line_end)}});
}

}  // namespace normgen::coverage
