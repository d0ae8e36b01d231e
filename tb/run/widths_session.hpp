#pragma once
// `normgen widths` end to end: for each form and pixel count, the certified and the unbroken
// configuration (explore::choose_widths), one CSV row each, on `out` without a file; progress
// and the file written on standard error.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "form.hpp"
#include "run_session.hpp"
#include "width_chooser.hpp"

namespace normgen::tb {

struct WidthsJob {
    std::vector<std::unique_ptr<explore::Form>> forms;
    std::vector<long long> pixels;
    explore::WidthTarget target;
    double psi_min_deg = 0, psi_max_deg = 0;
    int threads = 1;
    std::uint64_t seed = 1;
    bool progress = true;
    std::string command_line;  // for the CSV header
    std::optional<NamedFile> csv;
};

void widths_session(const WidthsJob& job, std::ostream& out);

}  // namespace normgen::tb
