#include "standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "input_error.hpp"

namespace normgen::output {

void finish_standard_output() {
    errno = 0;
    std::cout.flush();
    const bool flushed = std::fflush(stdout) == 0;
    const int error = errno;
    if (flushed && std::cout && !std::ferror(stdout)) return;
    std::clearerr(stdout);
    throw InputError(std::string("cannot write standard output") + (error ? std::string(": ") + std::strerror(error) : ""));
}

}  // namespace normgen::output
