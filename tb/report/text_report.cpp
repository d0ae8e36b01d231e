#include "report/text_report.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace normgen::report {

namespace {
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
    char buffer[256];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buffer, sizeof buffer, fmt, args);
    va_end(args);
    return buffer;
}
}  // namespace

void print_setup(std::ostream& out, const ref::LineRecord& rec) {
    const auto& c = rec.config;
    const auto& s = rec.setup;
    out << "normgen " << rec.model << ": variant " << c.variant.name << ", W=" << c.arith.width << " (Q1."
        << c.arith.frac_bits() << "), C=" << c.arith.cos_width << " (UQ1." << c.arith.cos_frac_bits() << "), "
        << ref::to_string(c.arith.rounding) << ", carry-in " << c.arith.carry_in << '\n';
    out << format("line: n=%lld  psi=%.6f deg  phi=%.6f deg  cos_code=%lld  counter=%lld%s%s%s\n", s.pixels,
                  s.psi * 180 / M_PI, s.phi * 180 / M_PI, static_cast<long long>(s.cos_code), s.counter,
                  s.parallel ? "  (parallel: N(t) = N_A)" : "", s.na_was_normalised ? "  (N_A normalised)" : "",
                  s.nb_was_normalised ? "  (N_B normalised)" : "");
    if (s.device_guard_bits >= 0)
        out << "set-up: the set-up unit of docs/setup-unit.md, F=" << s.device_frac_bits << " (" << s.device_guard_bits
            << " guard bits)\n";
}

void print_normals(std::ostream& out, const ref::LineRecord& rec, std::size_t max_rows) {
    out << "    t      x_code      y_code      z_code          x          y          z   err_deg  shade8  reg_lsb\n";
    const std::size_t n = rec.rows.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (n > max_rows && i == max_rows / 2) out << "  ... " << (n - max_rows) << " rows omitted ...\n";
        if (n > max_rows && i >= max_rows / 2 && i < n - max_rows / 2) continue;
        const auto& r = rec.rows[i];
        const ref::Vec3 v = ref::decode_normal(r.code, rec.config.arith);
        const std::string blocks = ref::overflow_blocks(r.overflow, ',');
        const std::string wrapped = blocks.empty() ? "" : (r.result_overflow ? "  OVERFLOW " : "  wrap ") + blocks;
        out << format("%5lld %11lld %11lld %11lld %10.6f %10.6f %10.6f %9.2e %7.3g %8.2f%s%s\n", r.t,
                      static_cast<long long>(r.code[0]), static_cast<long long>(r.code[1]),
                      static_cast<long long>(r.code[2]), v.x, v.y, v.z, r.error.angle_deg, r.shade8, r.error.max_lsb,
                      wrapped.c_str(), r.in_line ? "" : "  (past the line)");
    }
}

void print_accuracy(std::ostream& out, const ref::LineRecord& rec) {
    const long long at = rec.max_shade8_t();
    out << format(
        "accuracy vs ideal slerp (t = 2..n-1): max %.3g shade LSB (8-bit)%s, max %.3e deg, rms %.3e deg, "
        "max ||N|-1| %.3e, overflows %lld; register: max %.2f LSB of W=%d\n",
        rec.max_shade8(), at >= 0 ? format(" at t = %lld", at).c_str() : "", rec.max_angle_deg(), rec.rms_angle_deg(),
        rec.max_norm_error(), rec.overflow_count(), rec.max_lsb(), rec.config.arith.width);
}

void print_line_table(std::ostream& out, const std::vector<ref::LineRecord>& records) {
    out << "lines: " << records.size() << "\n  line  psi_deg      max_shade8  max_angle_deg  reg_lsb    N_A -> N_B\n";
    for (std::size_t k = 0; k < records.size(); ++k) {
        const ref::LineRecord& r = records[k];
        const ref::Vec3 a = r.setup.na, b = r.setup.nb;
        out << format("  %-5zu %-12.6g %-11.3g %-14.3e %-10.2f %.6g,%.6g,%.6g -> %.6g,%.6g,%.6g\n", k + 1,
                      r.setup.psi * 180 / M_PI, r.max_shade8(), r.max_angle_deg(), r.max_lsb(), a.x, a.y, a.z, b.x, b.y,
                      b.z);
    }
}

void print_verdict(std::ostream& out, const std::vector<ref::LineRecord>& records, double target_shade8,
                   const std::string& target_option, const std::string& widths_command) {
    const ref::LineRecord* worst = nullptr;
    std::size_t worst_line = 0;
    for (std::size_t k = 0; k < records.size(); ++k)
        if (records[k].max_shade8_t() >= 0 && (!worst || records[k].max_shade8() > worst->max_shade8()))
            worst = &records[k], worst_line = k + 1;
    if (!worst) {
        out << "verdict: no normal inside a line was strobed: nothing to judge against the "
            << format("%g", target_shade8) << " shade LSB target\n";
        return;
    }
    const auto& a = worst->config.arith;
    const bool above = worst->max_shade8() > target_shade8;
    out << format("verdict: worst %.3g shade LSB at t = %lld%s (worst angle %.3g deg): %s the %g target",
                  worst->max_shade8(), worst->max_shade8_t(),
                  records.size() > 1 ? format(" of line %zu", worst_line).c_str() : "", worst->max_angle_deg(),
                  above ? "above" : "within", target_shade8);
    if (!target_option.empty()) out << " (" << target_option << ")";
    if (above) {
        out << format("; what W=%d, C=%d give on %lld pixels", a.width, a.cos_width, worst->setup.pixels);
        if (!widths_command.empty())
            out << format(" ('%s %lld' chooses widths)", widths_command.c_str(), worst->setup.pixels);
    }
    out << '\n';
}

}  // namespace normgen::report
