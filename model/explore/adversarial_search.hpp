#pragma once
// A search that tries to break an accuracy claim (issue 11): the line of n pixels on which a
// configuration's error is largest. A search can show that an answer is wrong, never that it is
// right; the bound (error_bound.hpp) is what proves. Lines tried, in order: dense psi in six
// planes (the sweep's, the three axis planes, two diagonal ones), seeded random small-psi pairs,
// then a coordinate search over N_A, N_B from the worst lines found.
#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

#include "form.hpp"

namespace normgen::explore {

struct TestLine {
    ref::Vec3 na, nb;
};

struct LineError {
    TestLine line;
    double psi_deg = 0;
    double shade8 = 0;   // max over pixels of 255 |N - ideal|
    double degrees = 0;  // max over pixels of the angle to the ideal
};

// The error of one line through one configuration (what `normgen sweep` measures).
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
    int threads = 1;
    std::uint64_t seed = 1;
    bool stop_at_break = false;  // return the first line that breaks `target`
    SearchTarget target;
    long long random_pairs = 4000;
    int local_starts = 4;         // 0: no local search
    int local_evaluations = 400;  // per start
    double density = 1;           // scales the number of dense angles (tests use less)
};

struct SearchResult {
    LineError worst;  // the largest badness found
    bool broken = false;
    long long lines_tried = 0;
};

std::vector<TestLine> dense_lines(PsiRange psi, double density = 1);
std::vector<TestLine> random_small_psi_lines(long long count, std::uint64_t seed, PsiRange psi);

SearchResult adversarial_search(const Form& form, const ref::ArithConfig& arith, long long pixels,
                                const SearchOptions& options);

// The worst of `lines` on `threads` threads; stops early at the first line that breaks
// `target` when stop_at_break.
SearchResult worst_of(const Form& form, const ref::ArithConfig& arith, long long pixels, const std::vector<TestLine>& lines,
                      const SearchOptions& options);

}  // namespace normgen::explore
