#pragma once
// `normgen run --model tlm`: the same line(s), report and CSV as the pin-level run, through the
// TLM-2.0 model and the TLM test sequence (docs/tlm.md).
#include <set>
#include <string>
#include <vector>

#include "device_config.hpp"
#include "line_setup.hpp"
#include "options.hpp"
#include "atomic_file.hpp"

namespace normgen::cli {

extern const std::set<std::string> model_value_options;  // --model, --quantum-ns
extern const char* const model_options_help;

enum class Model { pin, tlm, rtl };
Model parse_model(const Options& options);

struct RunRequest {
    DeviceConfig config;
    std::vector<ref::LineSetup> setups;  // the lines, in order (the same one again for a repeat count)
    double clock_ns = 100;
    long long reset_after = -1;  // strobes of the first line before a reset, or -1
    std::size_t rows = 40;
    bool line_table = false;  // print one row per line (--lines FILE)
};

int run_tlm(const Options& options, const RunRequest& request, output::AtomicFile* csv);

}  // namespace normgen::cli
