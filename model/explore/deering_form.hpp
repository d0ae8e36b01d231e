#pragma once
// Deering et al. (SIGGRAPH '88) as the patent cites it: linear interpolation, then division by
// sqrt(N.N) through a lookup table. The table holds 1/sqrt(m) for the mantissa m in [1/4, 1)
// of N.N = m 4^e (a leading-one detector gives e; the parity of the leading one's position picks
// the octave [1/4, 1/2) or [1/2, 1)), T entries, T/2 per octave, indexed by the bits below the
// leading one, each entry the C-bit value (frac C-1) at its cell's midpoint; no interpolation.
#include <array>
#include <mutex>
#include <vector>

#include <normgen/explore/form.hpp>

namespace normgen::explore {

class DeeringForm : public Form {
public:
    explicit DeeringForm(int table_size);  // a power of two, 2 .. max_table_size
    std::string name() const override { return "deering:" + std::to_string(table_size_); }
    bool uses_cos_width() const override { return true; }  // C = width of a table entry
    // Its external unit passes N_A and N_B through: no set-up to price.
    std::optional<SetupNeeds> setup_needs(const ref::ArithConfig&, const BoundDomain&) const override {
        return std::nullopt;
    }
    Cost cost(const ref::ArithConfig& arith, long long pixels) const override;
    void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const override;

    static constexpr int max_table_size = 1 << 16;
    // One pixel's normalisation of the interpolated W-bit codes (a zero vector passes through);
    // `overflow` is set if a component does not fit W bits. tools/prior_art_rtl.py checks its Verilog
    // against it.
    std::array<ref::code_t, 3> normalise(const std::array<ref::code_t, 3>& n, const ref::ArithConfig& arith,
                                         bool& overflow) const;
    // The table for entry width C, built on first use (thread-safe).
    const std::vector<ref::code_t>& table(int cos_width) const;

private:
    int table_size_;
    int index_bits_;  // log2(T/2)
    mutable std::array<std::once_flag, ref::max_width + 1> built_;
    mutable std::array<std::vector<ref::code_t>, ref::max_width + 1> tables_;
};

}  // namespace normgen::explore
