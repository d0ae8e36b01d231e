#pragma once
// The arithmetic of one slice, block by block, exactly as the patent wires it
// (adder 1 / multiplier 2 for X; 5/6 for Y; 9/10 for Z). Header-only so the sweep's
// inner loop inlines it; the SystemC blocks call the same functions.
#include <normgen/ref/fixed_point.hpp>

namespace normgen::ref {

struct BlockResult {
    code_t code;     // the W-bit output as the next block sees it (sign-extended)
    bool overflow;   // the exact result did not fit W bits and was wrapped
};

// Multiplier 2/6/10: input 1 = register 13 (unsigned cos code), input 2 = the N(t) register
// shifted up one bit by wiring (LSB grounded), i.e. 2*code on W+1 bits. The W product bits that
// reach the adder start at bit cos_frac_bits: plain wiring truncates (floor), `nearest` adds half
// an LSB first (round half up).
inline BlockResult multiplier_product_of_shifted(code_t cos_code, code_t shifted_input, const ArithConfig& cfg) {
    wide_t product = static_cast<wide_t>(cos_code) * shifted_input;
    const int cut = cfg.cos_frac_bits();
    if (cfg.rounding == Rounding::nearest) product += wide_t{1} << (cut - 1);
    const wide_t kept = product >> cut;  // arithmetic shift: floor
    return {wrap_signed(kept, cfg.width), !fits_signed(kept, cfg.width)};
}

inline BlockResult multiplier_product(code_t cos_code, code_t n_code, const ArithConfig& cfg) {
    return multiplier_product_of_shifted(cos_code, n_code * 2, cfg);
}

// Adder 1/5/9: input A = the inverted output of register 3/7/11 (~N(t-1)), input B = the product,
// carry-in as tied (0 in the patent). A + B + cin = B - N(t-1) - 1 + cin, modulo 2^W.
inline BlockResult adder_sum(code_t inverted_prev, code_t product, int carry_in, int width) {
    const wide_t sum = static_cast<wide_t>(inverted_prev) + product + carry_in;
    return {wrap_signed(sum, width), !fits_signed(sum, width)};
}

// Register 46's inverted output: the bitwise NOT of the stored W-bit code.
inline code_t inverted_output(code_t stored, int width) { return wrap_signed(~static_cast<wide_t>(stored), width); }

struct StepResult {
    code_t next;            // N(t+1) as adder output
    bool product_overflow;  // multiplier cut wrapped (harmless when the adder's wrap undoes it)
    bool adder_overflow;    // adder's own signed overflow
    bool result_overflow;   // N(t+1) differs from an unbounded-width datapath: the normal is wrong
};

// One clock of one slice: N(t+1) = 2 cos(phi) N(t) - N(t-1) through multiplier and adder.
inline StepResult slice_step(code_t prev, code_t cur, code_t cos_code, const ArithConfig& cfg) {
    const BlockResult product = multiplier_product(cos_code, cur, cfg);
    const BlockResult sum = adder_sum(inverted_output(prev, cfg.width), product.code, cfg.carry_in, cfg.width);
    bool result_overflow = false;
    if (product.overflow || sum.overflow) {
        wide_t exact = static_cast<wide_t>(cos_code) * (static_cast<wide_t>(cur) * 2);
        if (cfg.rounding == Rounding::nearest) exact += wide_t{1} << (cfg.cos_frac_bits() - 1);
        exact = (exact >> cfg.cos_frac_bits()) - prev - 1 + cfg.carry_in;
        result_overflow = !fits_signed(exact, cfg.width);
    }
    return {sum.code, product.overflow, sum.overflow, result_overflow};
}

// The same step in 64-bit arithmetic, for the sweep's inner loop: exact whenever the product of
// the C-bit cos code and the (W+1)-bit shifted input fits, W + C <= 61 (checked by the caller).
inline bool narrow_step_exact(const ArithConfig& cfg) { return cfg.width + cfg.cos_width <= 61; }

inline StepResult slice_step_narrow(code_t prev, code_t cur, code_t cos_code, const ArithConfig& cfg) {
    const int cut = cfg.cos_frac_bits();
    std::int64_t product = cos_code * (cur * 2);
    if (cfg.rounding == Rounding::nearest) product += std::int64_t{1} << (cut - 1);
    const std::int64_t kept = product >> cut;
    const code_t product_code = wrap_signed(kept, cfg.width);
    const std::int64_t sum = wrap_signed(~prev, cfg.width) + product_code + cfg.carry_in;
    const code_t next = wrap_signed(sum, cfg.width);
    const bool product_overflow = product_code != kept, adder_overflow = next != sum;
    bool result_overflow = false;
    if (product_overflow || adder_overflow) {
        const std::int64_t exact = kept - prev - 1 + cfg.carry_in;
        result_overflow = wrap_signed(exact, cfg.width) != exact;
    }
    return {next, product_overflow, adder_overflow, result_overflow};
}

// The hot path: N(t+1) of one slice as a code alone, no overflow flags. Equal to slice_step's
// `next` on every input: the adder's inputs ~N(t-1) and the product cut are taken modulo 2^W and so
// is its sum, so N(t+1) = (floor((2 N(t) cos + r) / 2^cut) - N(t-1) - 1 + cin) mod 2^W, sign-extended
// (tests CodeStep.*). The product is 64-bit where narrow_step_exact holds, 128-bit otherwise; the
// cut itself always fits 64 bits (|kept| < 2^(W+2)). Everything that depends on the configuration
// alone is fixed once, at construction.
class CodeStep {
public:
    explicit CodeStep(const ArithConfig& cfg)
        : cut_(cfg.cos_frac_bits()),
          shift_(64 - cfg.width),
          round_(cfg.rounding == Rounding::nearest ? std::int64_t{1} << (cfg.cos_frac_bits() - 1) : 0),
          offset_(cfg.carry_in - 1),
          narrow_(narrow_step_exact(cfg)) {}

    bool narrow() const { return narrow_; }

    // The W-bit code of any integer, sign-extended (wrap_signed without the mask and the xor).
    code_t sign_extend(std::uint64_t v) const { return static_cast<code_t>(v << shift_) >> shift_; }
    code_t next_narrow(code_t prev, code_t cur, code_t cos_code) const {
        const std::int64_t kept = (cos_code * (cur * 2) + round_) >> cut_;
        return sign_extend(static_cast<std::uint64_t>(kept) - static_cast<std::uint64_t>(prev) +
                           static_cast<std::uint64_t>(offset_));
    }
    code_t next_wide(code_t prev, code_t cur, code_t cos_code) const {
        const auto kept = static_cast<std::int64_t>((static_cast<wide_t>(cos_code) * (cur * 2) + round_) >> cut_);
        return sign_extend(static_cast<std::uint64_t>(kept) - static_cast<std::uint64_t>(prev) +
                           static_cast<std::uint64_t>(offset_));
    }
    code_t next(code_t prev, code_t cur, code_t cos_code) const {
        return narrow_ ? next_narrow(prev, cur, cos_code) : next_wide(prev, cur, cos_code);
    }
    // The same code, and whether multiplier or adder wrapped (StepResult's product_overflow ||
    // adder_overflow) in the same pass: two compares more. Narrow configurations only.
    code_t next_narrow_wrapped(code_t prev, code_t cur, code_t cos_code, bool& wrapped) const {
        const std::int64_t kept = (cos_code * (cur * 2) + round_) >> cut_;
        const code_t product = sign_extend(static_cast<std::uint64_t>(kept));
        const std::int64_t sum = ~prev + product + (offset_ + 1);
        const code_t next = sign_extend(static_cast<std::uint64_t>(sum));
        wrapped |= (product != kept) | (next != sum);
        return next;
    }

private:
    int cut_, shift_;
    std::int64_t round_, offset_;
    bool narrow_;
};

}  // namespace normgen::ref
