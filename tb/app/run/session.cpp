#include "app/run/session.hpp"

#include <sys/stat.h>

#include <fstream>
#include <memory>

#include "report/csv_writer.hpp"
#include "output/fst_convert.hpp"
#include "report/gtkw_writer.hpp"
#include "report/vcd_landmarks.hpp"
#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"
#include "app/run/model.hpp"

namespace normgen::tb {

namespace {
// X writes the regular files X.vcd and X.gtkw beside X; X itself must not be a device.
output::AtomicFile& add_vcd_file(output::OutputSet& outputs, const NamedFile& given, const std::string& path) {
    const std::string& n = given.name;
    const auto not_regular = [&n](const std::string& file) {
        return InputError(n + ": '" + file + "' is not a regular file (" + n + " X writes the files X.vcd and X.gtkw)");
    };
    if (given.path.empty()) throw InputError(n + " needs a file name, got ''");
    struct stat s {};
    if (stat(given.path.c_str(), &s) == 0 && S_ISDIR(s.st_mode))
        throw InputError(n + ": '" + given.path + "' is a directory, not a file name");
    if (stat(given.path.c_str(), &s) == 0 && !S_ISREG(s.st_mode)) throw not_regular(given.path);
    if (stat(path.c_str(), &s) == 0 && !S_ISREG(s.st_mode) && !S_ISDIR(s.st_mode)) throw not_regular(path);
    return outputs.add(path, n);
}

// X.vcd and X.fst share the session X.gtkw: when it was another waveform's, its "wrote" line says so.
void note_replaced_session(output::OutputSet& outputs, const output::AtomicFile& gtkw, const std::string& wave) {
    std::ifstream old(gtkw.target().path);
    for (std::string line; std::getline(old, line);)
        if (line.rfind("[dumpfile] \"", 0) == 0) {
            const std::string before = line.substr(12, line.size() - 13);
            if (before != wave) outputs.note(gtkw, "replacing the session of " + before);
            return;
        }
}
}  // namespace

int run_session(const RunRequest& request, std::ostream& out) {
    const RunFiles& files = request.files;
    const DeviceConfig& config = request.bench.config;
    // Every output is checked and its temporary created before the simulation starts.
    output::OutputSet outputs;
    output::AtomicFile* csv = files.csv ? &outputs.add(files.csv->path, files.csv->name) : nullptr;
    output::AtomicFile* gtkw = nullptr;     // written after the run: the session zooms to its length
    output::AtomicFile* wave = nullptr;           // FILE.vcd, or FILE.fst
    std::unique_ptr<output::AtomicFile> vcd_text;  // FILE.fst: the VCD before conversion, never published
    std::string vcd2fst;
    std::ostream* vcd = nullptr;
    if (files.vcd) {
        const std::string wave_path = report::vcd_path_for(files.vcd->path);
        if (output::is_fst_path(wave_path)) vcd2fst = output::find_vcd2fst(files.vcd->name);
        wave = &add_vcd_file(outputs, *files.vcd, wave_path);
        gtkw = &add_vcd_file(outputs, *files.vcd, report::gtkw_path_for(wave_path));
        if (!vcd2fst.empty())
            vcd_text = std::make_unique<output::AtomicFile>(output::check_target(wave_path + ".vcd", files.vcd->name));
        vcd = &(vcd_text ? *vcd_text : *wave).stream();  // the tracer writes into it until the run returns
    }
    report::print_run_preamble(out, config, has_pins(request.model) ? &request.bench.delays : nullptr);
    // The bench, and with it the tracer, is closed when the run returns; rtl runs in the pin-level
    // testbench's device slot.
    const report::RunOutcome outcome = request.model == Model::tlm ? run_tlm(request) : run_pin(request, vcd);
    report::print_run_report(out, config, outcome, request.layout);
    if (csv && outcome.shown) {
        report::write_line_csv(
            csv->stream(), outcome.records[*outcome.shown],
            {{"clock_ns", std::to_string(request.bench.clock_period / sc_core::sc_time(1, sc_core::SC_PS) / 1000)}});
    } else if (csv) {
        out << "no line was recorded: no CSV written\n";
        outputs.discard(*csv);
    }
    if (gtkw) {
        // The first line's landmarks, read back from the VCD text the tracer wrote (closed by now).
        output::AtomicFile& text = vcd_text ? *vcd_text : *wave;
        text.stream().flush();
        std::ifstream written(text.temporary());
        const report::FirstLine first = report::first_line_landmarks(written);
        gtkw->stream() << report::gtkw_session(
            files.vcd->path, config, static_cast<std::uint64_t>(outcome.end_time / sc_core::sc_time(1, sc_core::SC_PS)),
            request.model == Model::rtl ? report::TracedSignals::pins_only : report::TracedSignals::pins_and_blocks,
            first, files.gtkw_view);
        note_replaced_session(outputs, *gtkw, report::vcd_path_for(files.vcd->path));
    }
    if (vcd_text) output::convert_to_fst(vcd2fst, *vcd_text, *wave);
    outputs.commit();
    return outcome.errors == 0 ? 0 : 1;
}

}  // namespace normgen::tb
