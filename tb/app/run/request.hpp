#pragma once
// What `normgen run` asks, read from its options (app/run/options declares them): the model, the
// device with the clock and the delays as the pin-level testbench takes them, the lines (with at
// most one protocol misuse), the output files and the report's layout.
#include <systemc>

#include <optional>
#include <vector>

#include "app/common/model.hpp"
#include "app/common/named_file.hpp"
#include "app/run/options.hpp"
#include "report/gtkw_writer.hpp"
#include "report/run_report.hpp"
#include "sim/line_job.hpp"
#include "sim/testbench.hpp"

namespace normgen::tb {

struct RunFiles {
    std::optional<NamedFile> csv;  // the shown line's per-pixel CSV
    std::optional<NamedFile> vcd;  // X: X.vcd and the session X.gtkw (a model with pins only)
    report::GtkwView gtkw_view = report::GtkwView::first_line;  // what the session opens on
};

struct RunRequest {
    Model model = Model::pin;
    // The device, the clock and (pin) the delays and timing-check limits, as the pin-level testbench
    // takes them; the TLM model reads the device and the clock from here too.
    TestbenchOptions bench;
    // The lines in order. The TLM model takes a reset_mid_line job as a line cut by RESET and
    // refuses every other misuse (it has no pins to misuse).
    std::vector<LineJob> jobs;
    int misused_line = -1;                // index in jobs of the misused line, or -1
    bool show_line_after_misuse = false;  // show the clean line after the misused one (--reset-after)
    std::optional<sc_core::sc_time> quantum;  // --model tlm: the initiator decoupled with this global quantum
    RunFiles files;
    report::RunReportLayout layout;
};

RunRequest run_request(const RunOptions& options);

}  // namespace normgen::tb
