#include "coverage/output.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>

#include <normgen/ref/input_error.hpp>
#include "coverage/ucis_xml.hpp"

namespace normgen::coverage {

CommandCoverage::CommandCoverage(std::optional<std::string> path) : path_(std::move(path)) {
    if (path_ && path_->empty()) throw FieldError({"coverage"}, "coverage: the file name is empty");
    if (path_) activate(*path_);
}

int CommandCoverage::finish(int exit_status) const {
    if (exit_status != 0) mark_failed();
    if (!path_) return exit_status;
    if (!write_ucis_file(model(), *path_, command_line()))
        throw FieldError({"coverage"}, "coverage: cannot write '" + *path_ + "': " + std::strerror(errno));
    bool illegal = false;
    for (const Covergroup* g : model().all())
        for (const std::string& bin : g->illegal_hits()) {
            std::cerr << "coverage: illegal bin hit: " << bin << '\n';
            illegal = true;
        }
    return illegal ? std::max(exit_status, 1) : exit_status;
}

}  // namespace normgen::coverage
