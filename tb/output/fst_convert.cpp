#include "fst_convert.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "input_error.hpp"

extern char** environ;

namespace normgen::output {

bool is_fst_path(const std::string& path) {
    return path.size() > 4 && path.compare(path.size() - 4, 4, ".fst") == 0;
}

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
    throw InputError(option + " FILE.fst needs GTKWave's vcd2fst, which is not on PATH (tools/setup.sh installs "
                     "the Debian package gtkwave); or give a FILE.vcd");
}

void convert_to_fst(const std::string& vcd2fst, AtomicFile& vcd, AtomicFile& fst) {
    vcd.finish();
    // vcd2fst opens its output by name and truncates it: the FST's temporary keeps its inode,
    // so the AtomicFile publishes what vcd2fst wrote.
    std::vector<std::string> args = {vcd2fst, "--vcdname=" + vcd.temporary(), "--fstname=" + fst.temporary()};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);  // its banner
    pid_t child = 0;
    const int spawned = posix_spawn(&child, vcd2fst.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw std::runtime_error("cannot start " + vcd2fst);
    int status = 0;
    while (waitpid(child, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error("waiting for " + vcd2fst + " failed");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(vcd2fst + " failed to convert the VCD into " + fst.target().path);
}

}  // namespace normgen::output
