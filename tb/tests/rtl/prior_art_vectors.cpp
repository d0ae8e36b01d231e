// Test vectors for the Verilog of the prior-art normalisers (tools/prior_art_rtl.py): random
// interpolator accumulators, and what model/explore's Lyon or Deering form makes of them, one
// line "acc_x acc_y acc_z out_x out_y out_z" in hexadecimal two's complement each. For Deering, a
// first line "table E0 E1 ..." gives the form's 1/sqrt table, from which the Verilog's ROM is built.
//   prior_art_vectors lyon|deering:T WIDTH COS_WIDTH GUARD_BITS truncate|nearest COUNT SEED
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <random>
#include <string>

#include <normgen/explore/deering_form.hpp>
#include <normgen/explore/fixed_cut.hpp>
#include <normgen/explore/lyon_form.hpp>

namespace {

using normgen::ref::code_t;
using normgen::ref::wide_t;

unsigned long long bits_of(wide_t value, int width) {
    return static_cast<unsigned long long>(value) & ((width >= 64 ? 0ULL : 1ULL << width) - 1);
}

int fail(const std::string& message) {
    std::cerr << "prior_art_vectors: " << message << '\n';
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 8)
        return fail("usage: prior_art_vectors lyon|deering:T WIDTH COS_WIDTH GUARD_BITS truncate|nearest COUNT SEED");
    const std::string form = argv[1];
    normgen::ref::ArithConfig arith;
    arith.width = std::atoi(argv[2]);
    arith.cos_width = std::atoi(argv[3]);
    const int guard = std::atoi(argv[4]);
    const std::string rounding = argv[5];
    const long count = std::atol(argv[6]);
    std::mt19937_64 rng(std::strtoull(argv[7], nullptr, 10));
    if (arith.width < 6 || arith.width > 30 || arith.cos_width < 0 || arith.cos_width > 30 || guard < 1 || guard > 20)
        return fail("WIDTH 6..30, COS_WIDTH 0..30 (Deering's table entries; Lyon has none), GUARD_BITS 1..20");
    if (rounding != "truncate" && rounding != "nearest") return fail("rounding is truncate or nearest");
    arith.rounding = rounding == "nearest" ? normgen::ref::Rounding::nearest : normgen::ref::Rounding::truncate;

    std::unique_ptr<normgen::explore::DeeringForm> deering;
    if (form.rfind("deering:", 0) == 0) {
        const int entries = std::atoi(form.c_str() + 8);
        if (entries < 2 || entries > normgen::explore::DeeringForm::max_table_size || (entries & (entries - 1)) != 0)
            return fail("deering:T needs T a power of two, 2..65536");
        if (arith.cos_width < 2) return fail("deering needs COS_WIDTH 2..30");
        deering = std::make_unique<normgen::explore::DeeringForm>(entries);
    } else if (form != "lyon") {
        return fail("form is lyon or deering:T");
    }

    if (deering) {
        std::printf("table");
        for (const code_t entry : deering->table(arith.cos_width))
            std::printf(" %llx", static_cast<unsigned long long>(entry));
        std::printf("\n");
    }
    const int acc_width = arith.width + guard, frac = arith.frac_bits() + guard;
    std::uniform_real_distribution<double> component(-1.0, 1.0), length(0.6, 1.02);
    std::uniform_int_distribution<long long> any_code(-(1LL << (acc_width - 1)), (1LL << (acc_width - 1)) - 1);
    for (long k = 0; k < count; ++k) {
        // Mostly points on a lerp chord (length cos(psi/2) .. 1), some anywhere in the register's range.
        wide_t acc[3];
        double v[3], norm = 0;
        for (double& c : v) {
            c = component(rng);
            norm += c * c;
        }
        const double scale = length(rng) / std::sqrt(norm);
        for (int i = 0; i < 3; ++i)
            acc[i] = k % 8 == 7 ? any_code(rng) : static_cast<wide_t>(std::llround(std::ldexp(v[i] * scale, frac)));
        if (k == 0) acc[0] = acc[1] = acc[2] = 0;
        std::array<code_t, 3> n{};
        bool overflow = false;
        for (int i = 0; i < 3; ++i)
            n[i] =
                normgen::ref::wrap_signed(normgen::explore::cut_low_bits(acc[i], guard, arith.rounding), arith.width);
        const std::array<code_t, 3> out =
            deering ? deering->normalise(n, arith, overflow) : normgen::explore::lyon_normalise(n, arith, overflow);
        std::printf("%llx %llx %llx %llx %llx %llx\n", bits_of(acc[0], acc_width), bits_of(acc[1], acc_width),
                    bits_of(acc[2], acc_width), bits_of(out[0], arith.width), bits_of(out[1], arith.width),
                    bits_of(out[2], arith.width));
    }
    return 0;
}
