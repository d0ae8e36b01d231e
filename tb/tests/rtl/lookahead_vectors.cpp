// The look-ahead datapath's Verilog and its test vectors (tools/lookahead_rtl.py):
//   lookahead_vectors verilog WIDTH COS_WIDTH K truncate|nearest CARRY_IN
//     model/rtl's Verilog of lookahead:K at these widths, on standard output;
//   lookahead_vectors vectors WIDTH COS_WIDTH K truncate|nearest CARRY_IN PIXELS LINES SEED
//     LINES lines of PIXELS pixels through explore::LookaheadForm: per line "line LOADS COS" and
//     then PIXELS rows "x y z", the codes of N(0) .. N(PIXELS-1) in hexadecimal two's complement
//     (the first LOADS are the set-up's loads, COS is register 13's code of cos(K phi)). Lines
//     alternate between random pairs (seed SEED + i) and the sweep's plane at psi spread over
//     0.05 .. 179.9 degrees.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <normgen/explore/ideal_line.hpp>
#include <normgen/explore/lookahead_form.hpp>
#include <normgen/explore/sweep.hpp>
#include <normgen/rtl/lookahead_verilog.hpp>

namespace {

using normgen::ref::code_t;

unsigned long long bits_of(code_t value, int width) {
    return static_cast<unsigned long long>(value) & ((1ULL << width) - 1);
}

int fail(const std::string& message) {
    std::cerr << "lookahead_vectors: " << message << '\n';
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    namespace explore = normgen::explore;
    const std::string usage =
        "usage: lookahead_vectors verilog|vectors WIDTH COS_WIDTH K truncate|nearest CARRY_IN [PIXELS LINES SEED]";
    if (argc < 7) return fail(usage);
    const std::string what = argv[1];
    normgen::ref::ArithConfig arith;
    arith.width = std::atoi(argv[2]);
    arith.cos_width = std::atoi(argv[3]);
    const int k = std::atoi(argv[4]);
    const std::string rounding = argv[5];
    arith.carry_in = std::atoi(argv[6]);
    if (arith.width < 6 || arith.width > 48 || arith.cos_width < 6 || arith.cos_width > 48 || k < 1 ||
        k > explore::max_lookahead || (arith.carry_in != 0 && arith.carry_in != 1))
        return fail("WIDTH and COS_WIDTH 6..48, K 1.." + std::to_string(explore::max_lookahead) + ", CARRY_IN 0 or 1");
    if (rounding != "truncate" && rounding != "nearest") return fail("rounding is truncate or nearest");
    arith.rounding = rounding == "nearest" ? normgen::ref::Rounding::nearest : normgen::ref::Rounding::truncate;
    if (what == "verilog" && argc == 7) {
        std::cout << normgen::rtl::lookahead_verilog(arith, k);
        return 0;
    }
    if (what != "vectors" || argc != 10) return fail(usage);
    const long long pixels = std::atoll(argv[7]), lines = std::atoll(argv[8]);
    const unsigned long long seed = std::strtoull(argv[9], nullptr, 10);
    if (pixels < 3 || pixels > 1 << 16 || lines < 1 || lines > 100000) return fail("PIXELS 3..65536, LINES 1..100000");

    const explore::LookaheadForm form(k);
    const explore::FormPoint point{&form, arith};
    for (long long i = 0; i < lines; ++i) {
        explore::LinePoint line;
        line.pixels = pixels;
        if (i % 2 == 0) {
            std::tie(line.na, line.nb) = explore::random_pair(seed + static_cast<unsigned long long>(i));
        } else {
            line.psi_deg = 0.05 + (179.85 * static_cast<double>(i / 2)) / static_cast<double>(std::max(1LL, lines / 2));
            line.na = explore::psi_line_start();
            line.nb = explore::psi_line_end(line.psi_deg);
        }
        const normgen::ref::LineSetup setup = explore::line_setup(line);
        const explore::IdealLine ideal(setup);
        const explore::SweepResult r = explore::run_point({setup, ideal}, point, 0.5, true);
        std::printf("line %lld %llx\n", std::min(pixels, 2LL * k),
                    bits_of(explore::lookahead_cos_code(setup.phi, k, arith), arith.cos_width));
        for (const explore::PixelTrace& px : r.trace)
            std::printf("%llx %llx %llx\n", bits_of(px.code[0], arith.width), bits_of(px.code[1], arith.width),
                        bits_of(px.code[2], arith.width));
    }
    return 0;
}
