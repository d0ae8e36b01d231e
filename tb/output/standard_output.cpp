#include "output/standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include <normgen/ref/input_error.hpp>
#include "output/output_set.hpp"

namespace normgen::output {

void finish_standard_output() {
    errno = 0;
    std::cout.flush();
    const bool flushed = std::fflush(stdout) == 0;
    const int error = errno;
    if (flushed && std::cout && !std::ferror(stdout)) return;
    std::clearerr(stdout);
    throw InputError(std::string("cannot write standard output") +
                     (error ? std::string(": ") + std::strerror(error) : ""));
}

void finish_standard_output(const char* what) {
    try {
        finish_standard_output();
    } catch (const InputError& e) {
        throw InputError(std::string("writing ") + what + ": " + e.what());
    }
}

std::ostream& report_stream(bool quiet) {
    static std::ostream nowhere(nullptr);  // no buffer: every write is dropped
    announce_written_files(!quiet);
    return quiet ? nowhere : std::cout;
}

}  // namespace normgen::output
