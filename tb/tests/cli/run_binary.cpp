#include "tests/cli/run_binary.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

namespace {
// One directory per test process under $TMPDIR, removed with everything in it when the process
// ends: the suite leaves /tmp as it found it.
class TestDirectory {
public:
    TestDirectory() {
        const char* dir = std::getenv("TMPDIR");
        std::string pattern = std::string(dir && *dir ? dir : "/tmp") + "/normgen_test_XXXXXX";
        if (!mkdtemp(pattern.data())) std::abort();
        path_ = pattern;
    }
    ~TestDirectory() {
        std::error_code error;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add,
                                     error);
        std::filesystem::remove_all(path_, error);
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};
}  // namespace

std::string temp_path(const std::string& name) {
    static const TestDirectory directory;
    return directory.path() + "/" + name;
}

ProcessResult run_normgen(const std::string& args, const std::string& stdout_path) {
    const std::string err = temp_path("stderr.txt");
    const std::string command =
        std::string(NORMGEN_BINARY) + " " + args + " >" + stdout_path + " 2>" + err + " </dev/null";
    const int status = std::system(command.c_str());
    ProcessResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = without_asan_stack_notice(read_file(err));
    return r;
}

}  // namespace normgen::test
