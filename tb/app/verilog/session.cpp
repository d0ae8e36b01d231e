#include "app/verilog/session.hpp"

#include <systemc>

#include <filesystem>

#include <normgen/rtl/device_harness.hpp>
#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"
#include <normgen/rtl/verilog_netlist.hpp>

namespace normgen::tb {

namespace fs = std::filesystem;

namespace {
// The directories `dir` needs that do not exist yet, outermost first: created before the files,
// removed again (if still empty) when the command fails, so a failed run leaves the tree as it was.
class CreatedDirectories {
public:
    explicit CreatedDirectories(const std::string& dir) {
        if (dir.empty()) throw InputError("--out needs a directory name, got ''");
        if (dir == "-")
            throw InputError("--out takes a directory, not '-' (the .v files cannot go to standard output)");
        std::vector<fs::path> missing;
        std::error_code error;
        for (fs::path p = fs::path(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
            if (fs::exists(fs::symlink_status(p, error)) || fs::exists(p, error)) {
                if (!fs::is_directory(p, error))
                    throw InputError("--out: cannot write into '" + dir + "': '" + p.string() + "' is not a directory");
                break;
            }
            missing.push_back(p);
            if (p == p.parent_path()) break;
        }
        for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
            if (!fs::create_directory(*it, error) && error)
                throw InputError("--out: cannot create directory '" + it->string() + "': " + error.message());
            created_.push_back(*it);
        }
    }
    ~CreatedDirectories() {
        std::error_code error;
        for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, error);  // only if empty
    }
    void keep() { created_.clear(); }

private:
    std::vector<fs::path> created_;
};
}  // namespace

void verilog_session(const DeviceConfig& config, const std::string& dir, std::ostream& out) {
    CreatedDirectories directories(dir);
    rtl::DeviceHarness harness("rtl", config);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // completes port binding
    const auto files = rtl::device_verilog(harness.device(), rtl::verilog_header(config));

    output::OutputSet outputs;
    for (const rtl::VerilogFile& f : files) outputs.add((fs::path(dir) / f.name).string(), "--out").stream() << f.text;
    out << "wrote " << files.size() << " files to " << dir << " (top module " << rtl::top_module << ")\n";
    outputs.commit();  // checks the summary on standard output first
    directories.keep();
}

}  // namespace normgen::tb
