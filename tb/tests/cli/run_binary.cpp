#include "run_binary.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace normgen::test {

ProcessResult run_normgen(const std::string& args) {
    const std::string out = temp_path("stdout.txt"), err = temp_path("stderr.txt");
    const std::string command = std::string(NORMGEN_BINARY) + " " + args + " >" + out + " 2>" + err + " </dev/null";
    const int status = std::system(command.c_str());
    ProcessResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_file(out);
    r.err = without_asan_stack_notice(read_file(err));
    return r;
}

std::string without_asan_stack_notice(const std::string& err) {
    const std::size_t at = err.find("WARNING: ASan is ignoring requested __asan_handle_no_return");
    if (at == std::string::npos) return err;
    const std::size_t begin = err.rfind('\n', at) == std::string::npos ? 0 : err.rfind('\n', at) + 1;
    const std::string last = "For details see https://github.com/google/sanitizers/issues/189\n";
    const std::size_t end = err.find(last, at);
    return end == std::string::npos ? err : err.substr(0, begin) + err.substr(end + last.size());
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string temp_path(const std::string& name) {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/normgen_test_" + std::to_string(getpid()) + "_" + name;
}

}  // namespace normgen::test
