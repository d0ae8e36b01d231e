#pragma once
// A search that tries to break an accuracy claim: the line, of any span length the device draws
// (min_pixels .. n), on which a configuration's error is largest. A search can show that an answer
// is wrong, never that it is right; the bound (error_bound.hpp) is what proves. Lines tried, in
// order: lines where the bound peaks and where register 13's code changes with the span; dense
// psi in six planes (the sweep's, the three axis planes, two diagonal ones) at n pixels and,
// coarser, at short spans; seeded random small-psi pairs of random lengths; then a coordinate search
// over N_A, N_B and the length from the worst lines found.
#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

#include <normgen/explore/form.hpp>

namespace normgen::explore {

struct TestLine {
    ref::Vec3 na, nb;
    long long pixels = 0;  // the span's length m
};

struct LineError {
    TestLine line;
    double psi_deg = 0;
    double shade8 = 0;   // max over pixels of 255 |N - ideal|
    double degrees = 0;  // max over pixels of the angle to the ideal
};

// The error of one line through one configuration (what `normgen sweep` measures), at the line's
// own length, or at `pixels`.
LineError measure_line(const Form& form, const ref::ArithConfig& arith, const TestLine& line);
LineError measure_line(const Form& form, const ref::ArithConfig& arith, long long pixels, const TestLine& line);

struct SearchTarget {
    double shade8 = std::numeric_limits<double>::infinity();
    double degrees = std::numeric_limits<double>::infinity();
    bool broken_by(const LineError& e) const { return e.shade8 > shade8 || e.degrees > degrees; }
    // How far a line is from breaking the target (> 1: broken); the shade error without a target.
    double badness(const LineError& e) const;
};

struct SearchOptions {
    PsiRange psi;
    long long min_pixels = 0;  // the shortest span searched; 0: only lines of n pixels
    // Where the configuration's bound peaks (ErrorBound::phi_lo/phi_hi/span): lines are tried there.
    std::vector<ErrorBound> probes;
    int threads = 1;
    std::uint64_t seed = 1;
    bool stop_at_break = false;  // return the first line that breaks `target`
    SearchTarget target;
    long long random_pairs = 4000;
    int local_starts = 4;         // 0: no local search
    int local_evaluations = 400;  // per start
    double density = 1;           // scales the number of dense angles (tests use less)
    int coefficient_multiple = 1;  // register 13 holds cos(multiple phi): adversarial_search sets the form's
};

struct SearchResult {
    LineError worst;  // the largest badness found
    bool broken = false;
    long long lines_tried = 0;
};

// Lines of `pixels` pixels.
std::vector<TestLine> dense_lines(PsiRange psi, long long pixels, double density = 1);
std::vector<TestLine> random_small_psi_lines(long long count, std::uint64_t seed, PsiRange psi, long long pixels);
// The span lengths the search tries below n, at an eighth of the dense angles: every length to 8,
// then doubling.
std::vector<long long> short_spans(long long min_pixels, long long pixels);

// The lines the search tries before its local search, in order (coarse to fine with stop_at_break).
std::vector<TestLine> search_lines(const ref::ArithConfig& arith, long long pixels, const SearchOptions& options);

SearchResult adversarial_search(const Form& form, const ref::ArithConfig& arith, long long pixels,
                                const SearchOptions& options);

// The worst of `lines` on `threads` threads; stops early at the first line that breaks
// `target` when stop_at_break.
SearchResult worst_of(const Form& form, const ref::ArithConfig& arith, const std::vector<TestLine>& lines,
                      const SearchOptions& options);

}  // namespace normgen::explore
