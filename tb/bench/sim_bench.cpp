// Simulation speed of the native reference arithmetic, the TLM model and the pin-level model on
// the same seeded lines, and how the pin-level run scales in line length and line count.
// Every configuration runs in a child process of its own (this executable with --case), one
// after another; the orchestrator collects the children's JSON lines and their peak memory,
// writes sim_bench.json and sim_bench.csv and prints the ratios to the native baseline.
// Targets are reported, never asserted (docs/performance.md).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <systemc>

#include "bench/bench_report.hpp"
#include "bench/child_process.hpp"
#include <normgen/ref/input_error.hpp>
#include "app/common/command_line.hpp"
#include "bench/sim_bench_cases.hpp"

using namespace normgen;
using namespace normgen::bench;

namespace {
const char* const description =
    "Measures normals/s of the scalar limit (a plain loop of the recurrence, no project code), the\n"
    "native reference, the TLM model (without and with a quantum keeper) and the pin-level\n"
    "testbench (plain, with VCD, with typical delays) on the same seeded lines, then the pin-level\n"
    "run's time and peak memory for n = 3 .. 65,536 and 1 .. 10^4 lines.\n"
    "Each measurement is a child process of its own; every case checks its normals bit-exactly.\n"
    "Exit status: 0 every case ran clean and bit-exact, 1 a case failed, 2 bad input.";

struct BenchOptions {
    std::optional<std::string> out, name;
    std::optional<long long> pixels, lines, vcd_lines, repeat, seed, max_scaling_lines;
    std::optional<double> quantum_ns;
    bool no_scaling = false;
};

const cli::TextOption out_option{"--out", "DIR", "where sim_bench.json, sim_bench.csv (and the VCD while it runs) go",
                                 "out/bench"};
const cli::IntegerOption pixels_option{
    "--pixels", "N", "pixels per line of the throughput cases (counter 14 of 16 bits)", 3, 65538, 256};
const cli::IntegerOption lines_option{"--lines", "K", "lines per throughput case", 1, 1000000, 1000};
const cli::IntegerOption vcd_lines_option{
    "--vcd-lines", "K", "lines of the pin_vcd case (about 0.25 MB of VCD per 256-pixel line)", 1, 10000, 100};
const cli::IntegerOption repeat_option{"--repeat", "R", "runs of each throughput case, interleaved", 1, 100, 7};
const cli::IntegerOption seed_option{"--seed", "S", "seed of the lines", 0, 1LL << 62, 1};
const cli::NumberOption quantum_ns_option{"--quantum-ns",  "Q",  "global quantum of the tlm_qk case, ns", 0, 1e9,
                                          tb::Lower::open, 10000};
const cli::FlagOption no_scaling_option{"--no-scaling", "throughput cases only"};
const cli::IntegerOption max_scaling_lines_option{
    "--max-scaling-lines", "K", "largest line count of the line scaling", 1, 1000000, 10000};
const cli::TextOption case_option{"--case", "NAME",
                                  "(internal) run one case and print its JSON line: limit, native, tlm, tlm_qk, pin, "
                                  "pin_vcd, pin_delays, rtl"};

CaseRequest parse_request(const BenchOptions& o) {
    CaseRequest r;
    r.pixels = pixels_option.read(o.pixels);
    r.lines = lines_option.read(o.lines);
    r.seed = static_cast<unsigned long long>(seed_option.read(o.seed));
    r.quantum_ns = quantum_ns_option.read(o.quantum_ns);
    r.vcd_base = (std::filesystem::path(out_option.read(o.out)) / "sim_bench").string();
    return r;
}

// Child mode: run one case, print its JSON line.
int run_child_case(const BenchOptions& o) {
    CaseRequest r = parse_request(o);
    r.name = *o.name;
    const auto& names = case_names();
    if (std::find(names.begin(), names.end(), r.name) == names.end())
        throw InputError("--case must be one of limit, native, tlm, tlm_qk, pin, pin_vcd, pin_delays, rtl, got '" +
                         r.name + "'");
    const CaseResult c = run_case(r);
    const auto num = [](double v) { return json_number(v); };
    const auto per = [](double count, double s) { return json_number(s > 0 ? count / s : NAN); };
    const Fields fields{{"case", json_string(r.name)},
                        {"pixels", num(static_cast<double>(r.pixels))},
                        {"lines", num(static_cast<double>(r.lines))},
                        {"normals", num(static_cast<double>(c.normals))},
                        {"expected_normals", num(static_cast<double>(c.expected_normals))},
                        {"errors", num(static_cast<double>(c.errors))},
                        {"digest", c.digest ? json_string(std::to_string(c.digest)) : "null"},
                        {"checksum", c.checksum ? json_string(std::to_string(c.checksum)) : "null"},
                        {"cycles", num(static_cast<double>(c.cycles))},
                        {"elaborate_s", num(c.elaborate_s)},
                        {"run_s", num(c.run_s)},
                        {"run_cpu_s", num(c.run_cpu_s)},
                        {"normals_per_s", per(static_cast<double>(c.normals), c.run_s)},
                        {"normals_per_cpu_s", per(static_cast<double>(c.normals), c.run_cpu_s)},
                        {"cycles_per_s", c.cycles ? per(static_cast<double>(c.cycles), c.run_s) : "null"},
                        {"simulated_ns", num(c.simulated_ns)},
                        {"clock_ns", num(c.clock_ns)},
                        {"vcd_bytes", num(static_cast<double>(c.vcd_bytes))}};
    std::cout << to_json(fields) << std::endl;
    return c.errors == 0 ? 0 : 1;
}

std::string first_value(const char* path, const std::string& key) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(key, 0) == 0) {
            const auto value = line.find_first_not_of(" \t", line.find(':') + 1);
            return value == std::string::npos ? "" : line.substr(value);
        }
    return "";
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

class Orchestrator {
public:
    explicit Orchestrator(const BenchOptions& o)
        : request_(parse_request(o)),
          out_dir_(out_option.read(o.out)),
          vcd_lines_(vcd_lines_option.read(o.vcd_lines)),
          repeat_(repeat_option.read(o.repeat)),
          max_scaling_lines_(max_scaling_lines_option.read(o.max_scaling_lines)),
          scaling_(!o.no_scaling) {}

    int run() {
        std::filesystem::create_directories(out_dir_);
        const auto num = [](double v) { return json_number(v); };
        results_.machine = {{"cores", num(static_cast<double>(sysconf(_SC_NPROCESSORS_ONLN)))},
                            {"cpu", json_string(first_value("/proc/cpuinfo", "model name"))},
                            {"memory", json_string(first_value("/proc/meminfo", "MemTotal"))},
                            {"load_before", json_string(load_average())},
                            {"pixels", num(static_cast<double>(request_.pixels))},
                            {"lines", num(static_cast<double>(request_.lines))},
                            {"vcd_lines", num(static_cast<double>(vcd_lines_))},
                            {"seed", num(static_cast<double>(request_.seed))},
                            {"quantum_ns", num(request_.quantum_ns)},
                            {"repeat", num(static_cast<double>(repeat_))}};
        std::cout << "machine: " << text(results_.machine, "cores") << " cores, " << text(results_.machine, "cpu")
                  << ", " << text(results_.machine, "memory") << ", load average "
                  << text(results_.machine, "load_before") << std::endl;
        // Interleaved repeats: a burst of load from the other users of the machine spreads over
        // every case instead of spoiling one.
        for (long long k = 0; k < repeat_; ++k)
            for (const std::string& name : case_names())
                measure("throughput", name, request_.pixels, name == "pin_vcd" ? vcd_lines_ : request_.lines, k);
        if (scaling_) {
            for (long long n : {3LL, 16LL, 64LL, 256LL, 1024LL, 4096LL, 16384LL, 65536LL})
                measure("scale_pixels", "pin", n, 1, 0);
            for (long long lines = 1; lines <= max_scaling_lines_; lines *= 10)
                measure("scale_lines", "pin", request_.pixels, lines, 0);
        }
        results_.machine.emplace_back("load_after", json_string(load_average()));
        write_results(out_dir_, results_);
        std::cout << "wrote " << (out_dir_ / "sim_bench.json").string() << " and "
                  << (out_dir_ / "sim_bench.csv").string() << '\n';
        print_summary(std::cout, results_);
        if (failures_) std::cout << failures_ << " case(s) FAILED: see the rows with a non-zero exit_status\n";
        return failures_ == 0 ? 0 : 1;
    }

private:
    void measure(const std::string& group, const std::string& name, long long pixels, long long lines, long long k) {
        const ChildRun child = run_self({"--case", name, "--pixels", std::to_string(pixels), "--lines",
                                         std::to_string(lines), "--seed", std::to_string(request_.seed), "--quantum-ns",
                                         json_number(request_.quantum_ns), "--out", out_dir_.string()});
        Fields row{{"group", json_string(group)}, {"repeat", json_number(static_cast<double>(k))}};
        if (child.last_json_line.empty()) {
            row.insert(row.end(), {{"case", json_string(name)},
                                   {"pixels", json_number(static_cast<double>(pixels))},
                                   {"lines", json_number(static_cast<double>(lines))}});
        } else {
            const Fields fields = parse_flat_json(child.last_json_line);
            row.insert(row.end(), fields.begin(), fields.end());
        }
        row.insert(row.end(), {{"max_rss_kb", json_number(static_cast<double>(child.max_rss_kb))},
                               {"process_wall_s", json_number(child.wall_s)},
                               {"exit_status", json_number(child.exit_status)}});
        const bool failed = child.exit_status != 0 || child.last_json_line.empty();
        failures_ += failed ? 1 : 0;
        std::cout << std::left << std::setw(13) << group << std::setw(11) << name << " n=" << std::setw(6) << pixels
                  << " lines=" << std::setw(6) << lines << std::right << std::fixed << std::setprecision(3) << " run "
                  << std::setw(8) << number(row, "run_s").value_or(NAN) << " s " << std::scientific
                  << std::setprecision(3) << std::setw(11) << number(row, "normals_per_s").value_or(NAN)
                  << " normals/s " << std::setw(8) << child.max_rss_kb << " KB peak"
                  << (failed ? "  FAILED (exit " + std::to_string(child.exit_status) + ")" : "") << std::endl;
        results_.rows.push_back(std::move(row));
    }

    CaseRequest request_;
    std::filesystem::path out_dir_;
    long long vcd_lines_, repeat_, max_scaling_lines_;
    bool scaling_;
    BenchResults results_;
    int failures_ = 0;
};
}  // namespace

int sc_main(int argc, char* argv[]) {
    try {
        cli::Command c("sim_bench", description);
        BenchOptions o;
        c.add(out_option, o.out);
        c.add(pixels_option, o.pixels);
        c.add(lines_option, o.lines);
        c.add(vcd_lines_option, o.vcd_lines);
        c.add(repeat_option, o.repeat);
        c.add(seed_option, o.seed);
        c.add(quantum_ns_option, o.quantum_ns);
        c.add(no_scaling_option, o.no_scaling);
        c.add(max_scaling_lines_option, o.max_scaling_lines);
        c.add(case_option, o.name);
        return c.run(std::vector<std::string>(argv + 1, argv + argc), [&] {
            if (o.name) return run_child_case(o);
            Orchestrator orchestrator(o);
            return orchestrator.run();
        });
    } catch (const InputError& e) {
        std::cerr << "sim_bench: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "sim_bench: " << e.what() << '\n';
        return 1;
    }
}
