#pragma once
// The bit-accurate reference: the codes pins 24-26 carry at each strobe of pin 34, computed
// with the same block functions the SystemC model uses, but with no simulation kernel.
#include <array>
#include <vector>

#include <normgen/ref/datapath.hpp>
#include <normgen/ref/line_setup.hpp>

namespace normgen::ref {

struct OverflowFlags {
    bool product = false;  // a multiplier cut wrapped
    bool adder = false;    // an adder wrapped
    bool result = false;   // the normal differs from an unbounded datapath
};

struct ReferenceNormal {
    long long t = 0;                 // pixel index: the first strobe carries N(2)
    std::array<code_t, 3> code{};    // X, Y, Z adder outputs
    std::array<OverflowFlags, 3> overflow{};
};

// The three registers pairs of the datapath, stepped one clock at a time. One step per clock:
// clock() computes the codes the adders show next, once, and codes() hands them out; the overflow
// flags are computed only when asked (output(), or wrapped() when tracking wraps).
class ReferenceDatapath {
public:
    // track_wraps: clock() also notes whether a multiplier or an adder wrapped (wrapped()), in the
    // same pass (64-bit configurations; 128-bit ones ask slice_step).
    ReferenceDatapath(const LineSetup& setup, const ArithConfig& arith, bool track_wraps = false)
        : arith_(arith),
          code_step_(arith),
          cos_code_(setup.cos_code),
          track_wraps_(track_wraps),
          prev_(setup.n0),
          cur_(setup.n1) {
        step();
    }
    const std::array<code_t, 3>& codes() const { return next_; }  // what the adders show now (N(t+1))
    ReferenceNormal output() const;   // codes() with every block's overflow flags (computed here)
    bool wrapped() const { return wrapped_; }  // some block of codes() wrapped (track_wraps only)
    void clock() {                    // 36 rises: N(t-1) <- N(t), N(t) <- adder
        prev_ = cur_;
        cur_ = next_;
        ++t_;
        step();
    }
    long long t() const { return t_; }
    // `count` strobes at once: consume(codes()) then clock(), `count` times, with the registers in
    // locals (no store and reload of the state between steps). The same codes as the loop; consume
    // must not use this datapath (its state is updated at the end).
    template <typename Consume>
    void run(long long count, Consume&& consume) {
        if (count <= 0) return;
        if (track_wraps_ || !code_step_.narrow()) {
            for (; count > 0; --count) {
                consume(next_);
                clock();
            }
            return;
        }
        const CodeStep step = code_step_;
        const code_t cos = cos_code_;
        std::array<code_t, 3> prev = prev_, cur = cur_, next = next_;
        t_ += count;
        for (; count > 0; --count) {
            consume(static_cast<const std::array<code_t, 3>&>(next));
            prev = cur;
            cur = next;
            for (int i = 0; i < 3; ++i) next[i] = step.next_narrow(prev[i], cur[i], cos);
        }
        prev_ = prev, cur_ = cur, next_ = next;
    }

private:
    void step() {
        if (track_wraps_) return step_tracking_wraps();
        if (code_step_.narrow())
            for (int i = 0; i < 3; ++i) next_[i] = code_step_.next_narrow(prev_[i], cur_[i], cos_code_);
        else
            for (int i = 0; i < 3; ++i) next_[i] = code_step_.next_wide(prev_[i], cur_[i], cos_code_);
    }
    void step_tracking_wraps() {
        wrapped_ = false;
        if (code_step_.narrow()) {
            for (int i = 0; i < 3; ++i)
                next_[i] = code_step_.next_narrow_wrapped(prev_[i], cur_[i], cos_code_, wrapped_);
            return;
        }
        for (int i = 0; i < 3; ++i) {
            const StepResult r = slice_step(prev_[i], cur_[i], cos_code_, arith_);
            next_[i] = r.next;
            wrapped_ |= r.product_overflow || r.adder_overflow;
        }
    }

    ArithConfig arith_;
    CodeStep code_step_;
    code_t cos_code_;
    bool track_wraps_;
    bool wrapped_ = false;
    std::array<code_t, 3> prev_{}, cur_{}, next_{};
    long long t_ = 2;
};

// `count` strobes of one line (the variant decides how many the device gives; see Variant).
std::vector<ReferenceNormal> reference_line(const LineSetup& setup, const ArithConfig& arith, long long count);

// One 8-bit shade LSB is 1/255 of the diffuse term N.L; a normal off by dN moves N.L by at most
// |dN| for a unit light, so 255 |dN| bounds the shade error (the unit `normgen widths` certifies in).
constexpr double shade8_levels = 255.0;

// Error of one fixed-point normal against the ideal slerp.
struct NormalError {
    double angle_deg = 0;       // angle between decoded and ideal
    double max_lsb = 0;         // max over components of |decoded - ideal| in LSB of W
    double norm_error = 0;      // |N| - 1 of the decoded normal
};
NormalError measure_error(const std::array<code_t, 3>& code, Vec3 ideal, const ArithConfig& arith);
Vec3 decode_normal(const std::array<code_t, 3>& code, const ArithConfig& arith);

}  // namespace normgen::ref
