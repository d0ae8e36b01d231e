// The generated Verilog of the set-up unit (model/rtl/setup_unit_verilog) under Icarus against
// the C++ unit, value for value: psi/2, phi, cos phi, sin(phi/2) and N(t) on a few hundred lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <normgen/ref/setup_unit.hpp>
#include <normgen/explore/setup_unit_cost.hpp>
#include <normgen/rtl/setup_unit_verilog.hpp>

using namespace normgen;
using namespace normgen::ref;

namespace {
std::string hex(wide_t value, int bits) {
    uwide_t u = static_cast<uwide_t>(value);
    if (bits < 128) u &= (static_cast<uwide_t>(1) << bits) - 1;
    std::string s;
    do {
        s.insert(s.begin(), "0123456789abcdef"[static_cast<int>(u & 15)]);
        u >>= 4;
    } while (u != 0);
    return s;
}

// Icarus prints %h with leading zeros: strip them to compare.
std::string strip(const std::string& s) {
    const auto first = s.find_first_not_of('0');
    return first == std::string::npos ? "0" : s.substr(first);
}

Vec3 unit(Vec3 v) { return (1.0 / norm(v)) * v; }

struct Line {
    Vec3 na, nb;
    long long n, t;
};

std::vector<Line> lines(int l, unsigned seed, int count) {
    std::vector<Line> out;
    const long long max_n = 1LL << l;
    // Adversarial: parallel, tiny and near-antiparallel angles, n = 3 and n = 2^L, axis planes.
    const Vec3 a{0, 0, 1};
    for (double psi : {0.0, 1e-9, 1e-5, 0.3, 1.5707963, 3.0, 3.14})
        for (long long n : {3LL, 17LL, max_n})
            out.push_back({a, {std::sin(psi), 0, std::cos(psi)}, n, n == 3 ? 1 : n / 3});
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g;
    std::uniform_int_distribution<long long> pixels(3, max_n);
    while (static_cast<int>(out.size()) < count) {
        const Vec3 na = unit({g(rng), g(rng), g(rng)}), nb = unit({g(rng), g(rng), g(rng)});
        if (dot(na, nb) < -0.9999) continue;
        const long long n = pixels(rng);
        out.push_back({na, nb, n, std::uniform_int_distribution<long long>(1, n - 1)(rng)});
    }
    return out;
}

void run_config(int guard_bits, int register_frac, int l, int count) {
    const SetupUnitWidths w = setup_unit_widths(register_frac, guard_bits, l);
    const int f = w.frac_bits, wd = f + 4, zw = f + 4, qw = f + l + 2;
    char pattern[] = "/tmp/normgen-setup-rtl-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    const std::filesystem::path dir(pattern);
    { std::ofstream(dir / "unit.v") << rtl::setup_unit_verilog(w); }
    const std::vector<Line> ls = lines(l, 7 + f, count);
    std::vector<std::string> expected;
    std::ostringstream tb;
    tb << "module tb;\n  reg clk = 0, rst = 1, start = 0;\n  reg signed [" << wd - 1 << ":0] a0, a1, a2, b0, b1, b2;\n"
       << "  reg [" << l - 1 << ":0] nm1, t;\n  wire done, parallel;\n  wire signed [" << zw - 1 << ":0] half_psi;\n"
       << "  wire [" << qw - 1 << ":0] phi_fine;\n  wire signed [" << wd - 1 << ":0] cos_val, sin_val, n0, n1, n2;\n"
       << "  setup_unit dut(clk, rst, start, a0, a1, a2, b0, b1, b2, nm1, t, done, parallel, half_psi, phi_fine,\n"
       << "                 cos_val, sin_val, n0, n1, n2);\n  always #5 clk = !clk;\n"
       << "  integer cycles = 0, begun = 0;\n  always @(posedge clk) cycles = cycles + 1;\n"
       << "  task line(input [" << wd - 1 << ":0] ia0, ia1, ia2, ib0, ib1, ib2, input [" << l - 1 << ":0] inm1, it);\n"
       << "    begin a0 = ia0; a1 = ia1; a2 = ia2; b0 = ib0; b1 = ib1; b2 = ib2; nm1 = inm1; t = it;\n"
       << "      @(negedge clk) start = 1; begun = cycles; @(negedge clk) start = 0; @(posedge done); #1\n"
       << "      $display(\"%h %h %h %h %h %h %h %h %0d\", parallel, half_psi, phi_fine, cos_val, sin_val, n0, n1, n2,\n"
       << "               cycles - begun); end\n"
       << "  endtask\n  initial begin @(negedge clk) rst = 0;\n";
    for (const Line& line : ls) {
        const SetupUnit u(line.na, line.nb, line.n, w);
        tb << "    line(";
        for (int i = 0; i < 3; ++i) tb << wd << "'h" << hex(u.input_a()[i], wd) << ", ";
        for (int i = 0; i < 3; ++i) tb << wd << "'h" << hex(u.input_b()[i], wd) << ", ";
        tb << l << "'d" << line.n - 1 << ", " << l << "'d" << line.t << ");\n";
        std::ostringstream e;
        e << (u.parallel() ? 1 : 0) << ' ' << hex(u.half_psi(), zw) << ' ' << hex(u.phi_fine(), qw) << ' '
          << hex(u.cos_phi_value(), wd) << ' ' << hex(u.sin_half_phi_value(), wd);
        for (int i = 0; i < 3; ++i) e << ' ' << hex(u.normal_value(line.t, i), wd);
        expected.push_back(e.str());
    }
    tb << "    $finish;\n  end\nendmodule\n";
    { std::ofstream(dir / "tb.v") << tb.str(); }
    const std::string command = std::string(NORMGEN_IVERILOG) + " -o " + (dir / "sim").string() + " " +
                                (dir / "tb.v").string() + " " + (dir / "unit.v").string() + " && " + NORMGEN_VVP +
                                " -n " + (dir / "sim").string() + " > " + (dir / "out.txt").string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream out(dir / "out.txt");
    std::string row;
    std::size_t k = 0;
    long long fewest = 1LL << 40, most = 0;
    while (std::getline(out, row) && k < expected.size()) {
        std::istringstream fields(row);
        std::ostringstream got;
        std::string field;
        for (int j = 0; j < 8 && fields >> field; ++j) got << (j ? " " : "") << strip(field);
        EXPECT_EQ(got.str(), expected[k]) << "line " << k << " F=" << f;
        long long cycles = 0;
        fields >> cycles;
        if (expected[k][0] == '0') fewest = std::min(fewest, cycles);  // a parallel line skips D's path
        most = std::max(most, cycles);
        ++k;
    }
    EXPECT_EQ(k, expected.size());
    // The cost model's clocks: the sequencer's worst case (D shifted F times) plus 4 roundings.
    const long long model = explore::setup_unit_clocks(f, w.iterations, l, false, 2) - 4;
    std::printf("F=%d N=%d L=%d: %zu lines, clocks per set-up (non-parallel) %lld..%lld, model %lld\n", f, w.iterations,
                l, k, fewest, most, model);
    EXPECT_LE(most, model);
    EXPECT_GE(fewest, model - 2 * f);
    std::filesystem::remove_all(dir);
}
}  // namespace

TEST(SetupUnitRtl, IcarusMatchesTheUnitValueForValue) {
    run_config(6, 14, 8, 150);
    run_config(10, 22, 16, 150);
}
