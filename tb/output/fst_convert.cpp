#include "output/fst_convert.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <normgen/system/child_process.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/system/temporaries.hpp>

namespace normgen::output {

bool is_fst_path(const std::string& path) { return path.size() > 4 && path.compare(path.size() - 4, 4, ".fst") == 0; }

std::string find_vcd2fst(const std::string& option) {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "";
    for (std::size_t begin = 0; begin <= dirs.size();) {
        const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
        const std::string dir = dirs.substr(begin, end - begin);
        const std::string candidate = (dir.empty() ? "." : dir) + "/vcd2fst";
        if (access(candidate.c_str(), X_OK) == 0) return candidate;
        begin = end + 1;
    }
    throw InputError(option +
                     " FILE.fst needs GTKWave's vcd2fst, which is not on PATH (tools/setup.sh installs "
                     "the Debian package gtkwave); or give a FILE.vcd");
}

void convert_to_fst(const std::string& vcd2fst, AtomicFile& vcd, AtomicFile& fst) {
    vcd.finish();
    // vcd2fst opens its output by name and truncates it: the FST's temporary keeps its inode,
    // so the AtomicFile publishes what vcd2fst wrote. Its scratch FSTNAME.hier goes on every exit.
    // vcd2fst may write a new inode under the temporary's name, which the AtomicFile would not
    // take for its own: while it runs, a signal removes the name whatever it holds.
    const std::string hier = fst.temporary() + ".hier";
    const int slots[] = {track_scratch_name(hier), track_scratch_name(fst.temporary())};
    const int status = run_child({vcd2fst, "--vcdname=" + vcd.temporary(), "--fstname=" + fst.temporary()},
                                 {"/dev/null", false});  // its banner
    std::remove(hier.c_str());
    if (status != 0) std::remove(fst.temporary().c_str());
    for (const int slot : slots) untrack_temporary(slot);
    if (status != 0) throw std::runtime_error(vcd2fst + " failed to convert the VCD into " + fst.target().path);
}

}  // namespace normgen::output
