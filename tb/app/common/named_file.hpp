#pragma once
// An output file and the name its errors give it (the command line's option).
#include <string>

namespace normgen::tb {

struct NamedFile {
    std::string path, name;
};

}  // namespace normgen::tb
