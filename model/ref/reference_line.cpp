#include <normgen/ref/reference_line.hpp>

#include <algorithm>
#include <cmath>

namespace normgen::ref {

ReferenceNormal ReferenceDatapath::output() const {
    ReferenceNormal out;
    out.t = t_;
    for (int i = 0; i < 3; ++i) {
        const StepResult r = slice_step(prev_[i], cur_[i], cos_code_, arith_);
        out.code[i] = r.next;
        out.overflow[i] = {r.product_overflow, r.adder_overflow, r.result_overflow};
    }
    return out;
}

std::vector<ReferenceNormal> reference_line(const LineSetup& setup, const ArithConfig& arith, long long count) {
    std::vector<ReferenceNormal> normals;
    normals.reserve(static_cast<std::size_t>(std::max(0LL, count)));
    ReferenceDatapath datapath(setup, arith);
    for (long long k = 0; k < count; ++k) {
        normals.push_back(datapath.output());
        datapath.clock();
    }
    return normals;
}

Vec3 decode_normal(const std::array<code_t, 3>& code, const ArithConfig& arith) {
    return {decode(code[0], arith.frac_bits()), decode(code[1], arith.frac_bits()), decode(code[2], arith.frac_bits())};
}

NormalError measure_error(const std::array<code_t, 3>& code, Vec3 ideal, const ArithConfig& arith) {
    // decode_normal with one ldexp: code * 2^-(W-2) is exact in a double (|code| < 2^47), as ldexp is.
    const double lsb = arith.lsb();
    const Vec3 got{static_cast<double>(code[0]) * lsb, static_cast<double>(code[1]) * lsb,
                   static_cast<double>(code[2]) * lsb};
    NormalError e;
    const double length = norm(got);
    e.angle_deg = length > 0 ? angle_degrees(got, ideal) : 180.0;
    e.norm_error = length - 1.0;
    for (int i = 0; i < 3; ++i)
        e.max_lsb = std::max(e.max_lsb, std::fabs(component(got, i) - component(ideal, i)) / lsb);
    return e;
}

}  // namespace normgen::ref
