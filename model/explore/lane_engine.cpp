#include <normgen/explore/lane_engine.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <typeinfo>

#include <normgen/ref/datapath.hpp>
#include <normgen/explore/patent_form.hpp>

namespace normgen::explore {

bool lane_eligible(const FormPoint& point) {
    return point.form && typeid(*point.form) == typeid(PatentForm) && ref::narrow_step_exact(point.arith);
}

namespace {
// Every lane's configuration, registers and running totals. The registers are two's-complement
// 64-bit words held unsigned, so that the step is additions, masks and logical shifts, which
// vectorise. The totals a lane loop updates are doubles (first_over and the overflow count too:
// integers far below 2^53), so that the metric loop is all double.
template <int L>
struct Lanes {
    std::uint64_t cos[L], round[L], offset[L], cut[L], bias_cut[L], half[L], mask[L];
    double lsb[L];
    std::uint64_t prev[3][L], cur[3][L], wrapped[L];
    double g[3][L], overflow[L];  // the decoded normal of this pixel, whether a register wrapped it
    double theta2[L], cross2[L], dot[L], g2[L], slow[L];  // this pixel's angle and what atan2 needs
    double max_component[L], max_dist2[L], min_g2[L], max_g2[L], max_theta2[L], sum_theta2[L], first_over[L],
        overflow_count[L];
};

// floor(p / 2^cut) as a logical shift: p + bias is non-negative for |p| < 2^62, and bias is a
// multiple of 2^cut, so (p + bias) >> cut - bias >> cut is the arithmetic shift of p.
constexpr std::uint64_t shift_bias = std::uint64_t{1} << 62;
// An integer |v| < 2^51 to double without a conversion instruction (AVX2 has none for 64 bits):
// v added to the bits of 1.5 * 2^52 is that double plus v, exactly.
constexpr std::uint64_t magic_bits = 0x4338000000000000;
constexpr double magic = 0x1.8p52;

// N(t+1) of every lane and component: ref::CodeStep::next_narrow, kept = floor((2 N(t) cos + r) /
// 2^cut), then (kept - N(t-1) - 1 + cin) mod 2^W sign-extended as ((x + 2^(W-1)) & (2^W - 1)) -
// 2^(W-1); and whether that wrapped the exact result (StepResult::result_overflow, which is just
// that: the adder's inputs and sum are taken modulo 2^W). |product| < 2^(W+C) <= 2^61 and
// |N| <= 2^47 (W <= 48) keep both tricks exact.
template <int L>
[[gnu::always_inline]] inline void step(Lanes<L>& s) {
    for (int l = 0; l < L; ++l) s.wrapped[l] = 0;
    for (int c = 0; c < 3; ++c)
#pragma GCC unroll 1
        for (int l = 0; l < L; ++l) {
            const std::uint64_t prev = s.prev[c][l], cur = s.cur[c][l];
            const std::uint64_t kept = ((s.cos[l] * (cur * 2) + s.round[l] + shift_bias) >> s.cut[l]) - s.bias_cut[l];
            const std::uint64_t exact = kept - prev + s.offset[l];
            const std::uint64_t next = ((exact + s.half[l]) & s.mask[l]) - s.half[l];
            s.wrapped[l] |= next ^ exact;
            s.prev[c][l] = cur;
            s.cur[c][l] = next;
            double decoded;
            const std::uint64_t bits = next + magic_bits;
            std::memcpy(&decoded, &bits, sizeof decoded);
            s.g[c][l] = (decoded - magic) * s.lsb[l];
        }
    for (int l = 0; l < L; ++l) s.overflow[l] = s.wrapped[l] != 0 ? 1.0 : 0.0;
}

template <int L>
[[gnu::always_inline]] inline void decode(Lanes<L>& s, const std::uint64_t (&codes)[3][L]) {
    for (int c = 0; c < 3; ++c)
        for (int l = 0; l < L; ++l) s.g[c][l] = static_cast<double>(static_cast<std::int64_t>(codes[c][l])) * s.lsb[l];
}

// std::max and std::min by value (same results: (a < b) ? b : a and (b < a) ? b : a), which the
// vectoriser takes; std::max's reference result keeps it from if-converting the loop.
inline double max_of(double a, double b) { return a < b ? b : a; }
inline double min_of(double a, double b) { return b < a ? b : a; }

// LineMetrics::add for every lane at pixel t, written expression for expression as there. The
// angle takes angle_squared.hpp's series in every lane; where a lane's angle is beyond it, its
// atan2 is computed for all lanes at once (vectorised too) and selected in those lanes. The
// branch skips that on accurate configurations, where no lane ever takes it.
template <int L>
[[gnu::always_inline]] inline void measure(Lanes<L>& s, const IdealNormal i, double t, double threshold_dist2) {
    for (int l = 0; l < L; ++l) {
        const double gx = s.g[0][l], gy = s.g[1][l], gz = s.g[2][l];
        const double dx = gx - i.x, dy = gy - i.y, dz = gz - i.z;
        const double component = max_of(std::fabs(dx), max_of(std::fabs(dy), std::fabs(dz)));
        const double dist2 = dx * dx + dy * dy + dz * dz;
        const double g2 = gx * gx + gy * gy + gz * gz;
        const double cx = gy * i.z - gz * i.y, cy = gz * i.x - gx * i.z, cz = gx * i.y - gy * i.x;
        const double cross2 = cx * cx + cy * cy + cz * cz, dot = gx * i.x + gy * i.y + gz * i.z;
        const double x = cross2 / (g2 * i.norm2);
        s.theta2[l] = asin2::series(x);
        s.slow[l] = asin2::applies(x, dot, g2) ? 0.0 : 1.0;
        s.cross2[l] = cross2;
        s.dot[l] = dot;
        s.g2[l] = g2;
        s.max_component[l] = max_of(s.max_component[l], component);
        s.max_dist2[l] = max_of(s.max_dist2[l], dist2);
        const double first_over = s.first_over[l];
        s.first_over[l] = first_over < 0 ? (dist2 > threshold_dist2 ? t : first_over) : first_over;
        s.min_g2[l] = min_of(s.min_g2[l], g2);
        s.max_g2[l] = max_of(s.max_g2[l], g2);
        s.overflow_count[l] += s.overflow[l];
    }
    double any_slow = 0;
    for (int l = 0; l < L; ++l) any_slow += s.slow[l];
    if (any_slow > 0)
        for (int l = 0; l < L; ++l) {
            const double general = angle_squared_atan(s.cross2[l], s.dot[l], s.g2[l]);
            s.theta2[l] = s.slow[l] != 0 ? general : s.theta2[l];
        }
    for (int l = 0; l < L; ++l) {
        s.max_theta2[l] = max_of(s.max_theta2[l], s.theta2[l]);
        s.sum_theta2[l] += s.theta2[l];
    }
}

template <int L>
void copy_lane(Lanes<L>& s, int from, int to) {
    for (std::uint64_t* a : {s.cos, s.round, s.offset, s.cut, s.bias_cut, s.half, s.mask, s.prev[0], s.prev[1],
                             s.prev[2], s.cur[0], s.cur[1], s.cur[2]})
        a[to] = a[from];
    for (double* a : {s.lsb, s.min_g2, s.first_over}) a[to] = a[from];
}

template <int L>
[[gnu::always_inline]] inline void run_lanes(const LineInput& line, const FormPoint* const* points, int count,
                                             double threshold_shade8, LineSummary* out) {
    // The set-up's real-valued part depends on the line alone: one setup_line, then each lane's codes.
    const ref::LineSetup setup = patent_setup(line.setup, points[0]->arith);
    const ref::Vec3 n1 = setup.ideal(1);
    const double cos_phi = std::cos(setup.phi);
    Lanes<L> s{};
    for (int l = 0; l < count; ++l) {
        const ref::ArithConfig& a = points[l]->arith;
        const int cut = a.cos_frac_bits();
        s.cos[l] = static_cast<std::uint64_t>(ref::quantize(cos_phi, cut, 0, a.cos_max_code()));
        s.cut[l] = static_cast<std::uint64_t>(cut);
        s.bias_cut[l] = shift_bias >> cut;
        s.round[l] = a.rounding == ref::Rounding::nearest ? std::uint64_t{1} << (cut - 1) : 0;
        s.offset[l] = static_cast<std::uint64_t>(a.carry_in - 1);
        s.half[l] = std::uint64_t{1} << (a.width - 1);
        s.mask[l] = (std::uint64_t{1} << a.width) - 1;
        s.lsb[l] = std::ldexp(1.0, -a.frac_bits());
        const auto c0 = quantize_normal(setup.na, a), c1 = quantize_normal(n1, a);
        for (int c = 0; c < 3; ++c) {
            s.prev[c][l] = static_cast<std::uint64_t>(c0[c]);
            s.cur[c][l] = static_cast<std::uint64_t>(c1[c]);
        }
        s.min_g2[l] = std::numeric_limits<double>::infinity();
        s.first_over[l] = -1;
    }
    for (int l = count; l < L; ++l) copy_lane(s, 0, l);  // spare lanes repeat lane 0
    const double threshold = (threshold_shade8 / ref::shade8_levels) * (threshold_shade8 / ref::shade8_levels);
    const IdealLine& ideal = line.ideal;
    decode(s, s.prev);  // N(0)
    measure(s, ideal[0], 0, threshold);
    decode(s, s.cur);  // N(1)
    measure(s, ideal[1], 1, threshold);
    for (long long t = 2; t < setup.pixels; ++t) {
        step(s);
        measure(s, ideal[t], static_cast<double>(t), threshold);
    }
    for (int l = 0; l < count; ++l) {
        MetricTotals m;
        m.max_component = s.max_component[l];
        m.max_dist2 = s.max_dist2[l];
        m.min_g2 = s.min_g2[l];
        m.max_g2 = s.max_g2[l];
        m.max_theta2 = s.max_theta2[l];
        m.sum_theta2 = s.sum_theta2[l];
        m.first_over = static_cast<long long>(s.first_over[l]);
        m.count = setup.pixels;
        m.overflow_count = static_cast<long long>(s.overflow_count[l]);
        out[l] = summarise(m, 1 / s.lsb[l]);
    }
}

// Each width three times: AVX-512 (8 doubles a vector, 64-bit multiplies and conversions) and
// AVX2 (4 doubles) where the processor has them, chosen at run time, and the x86-64 baseline
// (SSE2). The file is compiled without FP contraction: a fused multiply-add would round
// differently from LineMetrics.
#define NORMGEN_LANES(L) \
    __attribute__((target("avx512f,avx512dq,avx512vl"))) void run_lanes_avx512_##L( \
        const LineInput& line, const FormPoint* const* points, int count, double threshold_shade8, LineSummary* out) { \
        run_lanes<L>(line, points, count, threshold_shade8, out); \
    } \
    __attribute__((target("avx2"))) void run_lanes_avx2_##L(const LineInput& line, const FormPoint* const* points, \
                                                            int count, double threshold_shade8, LineSummary* out) { \
        run_lanes<L>(line, points, count, threshold_shade8, out); \
    } \
    void run_lanes_baseline_##L(const LineInput& line, const FormPoint* const* points, int count, \
                                double threshold_shade8, LineSummary* out) { \
        run_lanes<L>(line, points, count, threshold_shade8, out); \
    }
NORMGEN_LANES(2)
NORMGEN_LANES(4)
NORMGEN_LANES(8)
#undef NORMGEN_LANES

using LaneRun = void (*)(const LineInput&, const FormPoint* const*, int, double, LineSummary*);
}  // namespace

LaneIsa best_lane_isa() {
    static const LaneIsa best =
        __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")
            ? LaneIsa::avx512
        : __builtin_cpu_supports("avx2") ? LaneIsa::avx2
                                         : LaneIsa::baseline;
    return best;
}

void run_patent_lanes(const LineInput& line, const FormPoint* const* points, int count, double threshold_shade8,
                      LineSummary* out, LaneIsa isa) {
    if (isa == LaneIsa::best || isa > best_lane_isa()) isa = best_lane_isa();
    // As few spare lanes as the vector width allows: a lane costs as much whether used or not.
    const int width = count <= 2 ? 0 : count <= 4 ? 1 : 2;
    static constexpr LaneRun runs[3][3] = {{run_lanes_baseline_2, run_lanes_baseline_4, run_lanes_baseline_8},
                                           {run_lanes_avx2_2, run_lanes_avx2_4, run_lanes_avx2_8},
                                           {run_lanes_avx512_2, run_lanes_avx512_4, run_lanes_avx512_8}};
    runs[static_cast<int>(isa) - 1][width](line, points, count, threshold_shade8, out);
}

}  // namespace normgen::explore
