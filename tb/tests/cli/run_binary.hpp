#pragma once
// Runs the normgen binary with arguments and captures its exit code and output.
#include <string>

namespace normgen::test {

struct ProcessResult {
    int exit_code = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};

ProcessResult run_normgen(const std::string& args);
// The same with standard output sent to `stdout_path` (/dev/full); `out` stays empty.
ProcessResult run_normgen(const std::string& args, const std::string& stdout_path);

// `err` without AddressSanitizer's notice that it cannot unpoison SystemC's coroutine stacks when
// an exception is thrown after the kernel ran (printed once per process, ASan builds only): it is
// the sanitizer's line, not normgen's. Real ASan reports stay.
std::string without_asan_stack_notice(const std::string& err);
std::string read_file(const std::string& path);
// `name` in the test process's own directory under $TMPDIR, removed with it when the process ends.
std::string temp_path(const std::string& name);

}  // namespace normgen::test
