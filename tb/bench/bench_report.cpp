#include "bench/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <stdexcept>
#include <string>

#include "bench/sim_bench_cases.hpp"

namespace normgen::bench {

namespace {
std::vector<std::string> column_keys(const std::vector<Fields>& rows) {
    std::vector<std::string> keys;
    for (const auto& row : rows)
        for (const auto& [key, value] : row)
            if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    return keys;
}

std::string csv_cell(const std::string& s) {
    if (s == "null") return "";  // no value (a rate with no time, a digest the case does not take)
    return s.find_first_of(",\"") == std::string::npos ? s : json_string(s);
}

struct Spread {
    double median = NAN, min = NAN, max = NAN;
};

Spread spread(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return {v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2, v.front(), v.back()};
}

// `key` over the throughput runs of one case.
Spread throughput(const BenchResults& r, const std::string& name, const std::string& key) {
    std::vector<double> v;
    for (const auto& row : r.rows)
        if (text(row, "group") == "throughput" && text(row, "case") == name)
            if (auto x = number(row, key)) v.push_back(*x);
    return spread(v);
}

std::vector<const Fields*> group_rows(const BenchResults& r, const std::string& group) {
    std::vector<const Fields*> rows;
    for (const auto& row : r.rows)
        if (text(row, "group") == group && number(row, "run_s")) rows.push_back(&row);
    return rows;
}

// Least-squares slope of log(run_s) against log(normals) over rows with at least `from` normals:
// 1 is linear time.
double time_exponent(const std::vector<const Fields*>& rows, double from) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Fields* row : rows) {
        const double x = number(*row, "normals").value_or(0), y = number(*row, "run_s").value_or(0);
        if (x < from || y <= 0) continue;
        n += 1, sx += std::log(x), sy += std::log(y), sxx += std::log(x) * std::log(x),
            sxy += std::log(x) * std::log(y);
    }
    return n < 2 ? NAN : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

const char* verdict(bool met) { return met ? "met" : "MISSED"; }

void print_throughput(std::ostream& out, const BenchResults& r) {
    const double native = throughput(r, "native", "normals_per_s").median;
    out << "\nthroughput on " << text(r.machine, "pixels") << "-pixel lines, median of " << text(r.machine, "repeat")
        << " runs (min .. max), wall clock; per CPU second in brackets:\n";
    for (const std::string& name : case_names()) {
        const Spread s = throughput(r, name, "normals_per_s");
        const double cpu = throughput(r, name, "normals_per_cpu_s").median;
        const double cycles = throughput(r, name, "cycles_per_s").median;
        out << "  " << std::left << std::setw(11) << name << std::right << std::scientific << std::setprecision(3)
            << s.median << " normals/s (" << s.min << " .. " << s.max << ") [" << cpu << "]";
        if (cycles > 0) out << ", " << cycles << " cycles/s";
        out << std::fixed << std::setprecision(4) << ", " << s.median / native << " x native\n";
    }
}

void print_targets(std::ostream& out, const BenchResults& r) {
    const auto median = [&r](const char* name) { return throughput(r, name, "normals_per_s").median; };
    const double native = median("native"), tlm = median("tlm"), tlm_qk = median("tlm_qk");
    const double pin = median("pin"), vcd = median("pin_vcd");
    const double pin_cpu = throughput(r, "pin", "normals_per_cpu_s").median;
    out << "targets (docs/performance.md; reported, not asserted):\n"
        << std::scientific << std::setprecision(3) << "  pin-level >= 1e6 normals/s without VCD: " << pin
        << " (per CPU second " << pin_cpu << ") -> " << verdict(pin >= 1e6) << '\n'
        << std::fixed << std::setprecision(2) << "  VCD slowdown <= 5x: " << pin / vcd << "x -> "
        << verdict(pin / vcd <= 5) << '\n'
        << "  TLM >= 30 % of native: " << 100 * tlm / native << " % -> " << verdict(tlm >= 0.3 * native)
        << "; with quantum keeper " << 100 * tlm_qk / native << " % -> " << verdict(tlm_qk >= 0.3 * native) << '\n'
        << "  TLM >= 100x pin-level: " << tlm / pin << "x -> " << verdict(tlm >= 100 * pin) << "; with quantum keeper "
        << tlm_qk / pin << "x -> " << verdict(tlm_qk >= 100 * pin) << '\n';
}

// The lane engine's targets (docs/performance.md), as ratios of medians of the same run.
void print_ratios(std::ostream& out, const BenchResults& r) {
    const Fields f = ratios(r);
    const auto get = [&f](const char* key) { return number(f, key).value_or(NAN); };
    out << std::fixed << std::setprecision(3)
        << "targets (docs/performance.md; ratios of medians in this run, reported, not asserted):\n"
        << "  native >= 0.5 x limit: " << get("native_over_limit") << " -> " << verdict(get("native_over_limit") >= 0.5)
        << '\n'
        << std::setprecision(1) << "  tlm >= 100 x pin: " << get("tlm_over_pin") << " -> "
        << verdict(get("tlm_over_pin") >= 100) << "; tlm_qk " << get("tlm_qk_over_pin") << " -> "
        << verdict(get("tlm_qk_over_pin") >= 100) << '\n'
        << "  pin >= limit / 180: limit / pin = " << 1 / get("pin_over_limit") << " -> "
        << verdict(get("pin_over_limit") >= 1.0 / 180) << '\n'
        << std::setprecision(3) << "  pin_vcd >= 0.2 x pin: " << get("pin_vcd_over_pin") << " -> "
        << verdict(get("pin_vcd_over_pin") >= 0.2) << '\n';
}

void print_scaling(std::ostream& out, const BenchResults& r, const std::string& group, const char* key) {
    const auto rows = group_rows(r, group);
    if (rows.empty()) return;
    out << "\npin-level scaling in " << key << " (" << group << "):\n  " << std::setw(8) << key << std::setw(11)
        << "normals" << std::setw(11) << "run s" << std::setw(13) << "ns/normal" << std::setw(14) << "peak RSS KB\n";
    for (const Fields* row : rows) {
        const double normals = number(*row, "normals").value_or(NAN), run_s = number(*row, "run_s").value_or(NAN);
        out << "  " << std::setw(8) << text(*row, key) << std::setw(11) << text(*row, "normals") << std::fixed
            << std::setprecision(4) << std::setw(11) << run_s << std::setprecision(0) << std::setw(13)
            << 1e9 * run_s / normals << std::setw(13) << text(*row, "max_rss_kb") << '\n';
    }
    const Fields &first = *rows.front(), &last = *rows.back();
    const double grown_kb = number(last, "max_rss_kb").value_or(NAN) - number(first, "max_rss_kb").value_or(NAN);
    const double more = number(last, key).value_or(NAN) - number(first, key).value_or(NAN);
    const double exponent = time_exponent(rows, 1e4);
    out << std::setprecision(1) << "  peak RSS grows " << grown_kb << " KB from " << text(first, key) << " to "
        << text(last, key) << " " << key << " (" << 1024 * grown_kb / more << " bytes per one more)";
    if (group == "scale_pixels") out << " -> memory constant in line length " << verdict(1024 * grown_kb / more < 8);
    out << std::setprecision(3) << "\n  run time ~ normals^" << exponent << " over runs of >= 1e4 normals";
    if (group == "scale_pixels") out << " -> time linear in n " << verdict(std::fabs(exponent - 1) < 0.1);
    out << '\n';
}
}  // namespace

Fields ratios(const BenchResults& r) {
    const auto median = [&r](const char* name) { return throughput(r, name, "normals_per_s").median; };
    const double limit = median("limit"), native = median("native"), tlm = median("tlm"), tlm_qk = median("tlm_qk");
    const double pin = median("pin"), vcd = median("pin_vcd"), delays = median("pin_delays"), rtl = median("rtl");
    const auto ratio = [](double a, double b) { return json_number(a / b); };
    return {{"native_over_limit", ratio(native, limit)},   {"tlm_over_native", ratio(tlm, native)},
            {"tlm_qk_over_native", ratio(tlm_qk, native)}, {"tlm_over_pin", ratio(tlm, pin)},
            {"tlm_qk_over_pin", ratio(tlm_qk, pin)},       {"pin_over_limit", ratio(pin, limit)},
            {"pin_over_native", ratio(pin, native)},       {"pin_vcd_over_pin", ratio(vcd, pin)},
            {"pin_delays_over_pin", ratio(delays, pin)},   {"rtl_over_pin", ratio(rtl, pin)}};
}

void write_results(const std::filesystem::path& dir, const BenchResults& r) {
    std::ofstream json(dir / "sim_bench.json");
    json << "{\"machine\": " << to_json(r.machine) << ",\n \"ratios\": " << to_json(ratios(r)) << ",\n \"runs\": [\n";
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        json << "  " << to_json(r.rows[i]) << (i + 1 < r.rows.size() ? ",\n" : "\n");
    json << " ]}\n";
    std::ofstream csv(dir / "sim_bench.csv");
    for (const auto& [key, value] : r.machine) csv << "# " << key << '=' << text(r.machine, key) << '\n';
    const std::vector<std::string> keys = column_keys(r.rows);
    for (std::size_t i = 0; i < keys.size(); ++i) csv << (i ? "," : "") << keys[i];
    csv << '\n';
    for (const auto& row : r.rows) {
        for (std::size_t i = 0; i < keys.size(); ++i) csv << (i ? "," : "") << csv_cell(text(row, keys[i]));
        csv << '\n';
    }
    if (!json || !csv) throw std::runtime_error("cannot write sim_bench.json / sim_bench.csv in " + dir.string());
}

void print_summary(std::ostream& out, const BenchResults& r) {
    print_throughput(out, r);
    print_targets(out, r);
    print_ratios(out, r);
    print_scaling(out, r, "scale_pixels", "pixels");
    print_scaling(out, r, "scale_lines", "lines");
}

}  // namespace normgen::bench
