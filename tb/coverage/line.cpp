#include "coverage/line.hpp"

#include <cmath>

#include "coverage/model.hpp"

namespace normgen::coverage {

Covergroup make_line() {
    Covergroup g("line");
    // psi in degrees; the set-up treats |N_B - N_A (N_A.N_B)| < 1e-12 as parallel (psi = 0).
    g.coverpoint("psi")
        .value("zero", 0)
        .bin("below_0.1deg", [](double d) { return d > 0 && d < 0.1; })
        .bin("0.1_to_1deg", [](double d) { return d >= 0.1 && d < 1; })
        .bin("1_to_5deg", [](double d) { return d >= 1 && d < 5; })
        .bin("5_to_45deg", [](double d) { return d >= 5 && d < 45; })
        .bin("45_to_135deg", [](double d) { return d >= 45 && d < 135; })
        .range("135_to_179deg", 135, 179)
        .above("above_179deg", 179);
    g.coverpoint("span")
        .value("3", 3)
        .value("4", 4)
        .range("5_to_8", 5, 8)
        .range("9_to_64", 9, 64)
        .range("65_to_1024", 65, 1024)
        .above("above_1024", 1024);
    g.coverpoint("counter_max").value("at_max", 1).value("below_max", 0, BinKind::ignore);
    g.cross("psi_x_span", {"psi", "span"});
    return g;
}

void sample_line(const ref::LineSetup& s, std::optional<long long> max_pixels) {
    if (!active()) return;
    const double psi_deg = s.parallel ? 0.0 : s.psi * 180.0 / M_PI;
    Covergroup& g = model().line;
    if (max_pixels)
        g.sample({{"psi", psi_deg},
                  {"span", static_cast<double>(s.pixels)},
                  {"counter_max", s.pixels == *max_pixels ? 1.0 : 0.0}});
    else g.sample({{"psi", psi_deg}, {"span", static_cast<double>(s.pixels)}});
}

}  // namespace normgen::coverage
