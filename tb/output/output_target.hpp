#pragma once
// One output file named on the command line, checked before any work: a file name (not a
// directory) in an existing writable directory, not a read-only file. Two targets are the same
// file when they are one inode (hard links, ./x and x, a symlink and its target) or, not yet
// existing, the same name in the same real directory.
#include <sys/types.h>

#include <string>

namespace normgen::output {

struct OutputTarget {
    std::string option;      // "--csv": named in every message
    std::string path;        // as given
    std::string resolved;    // what is replaced: the real path of the file or of its directory + name
    bool exists = false;
    bool special = false;    // an existing device or FIFO (/dev/stdout): written in place, no temporary
    dev_t dev = 0;
    ino_t ino = 0;
};

// InputError naming `option` unless `path` can be created or replaced; `-` is standard output.
OutputTarget check_target(const std::string& path, const std::string& option);

bool same_file(const OutputTarget& a, const OutputTarget& b);

// "dir/name" -> "dir"; "name" -> "."; "/name" -> "/".
std::string directory_of(const std::string& path);

}  // namespace normgen::output
