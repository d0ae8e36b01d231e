#include "output/output_target.hpp"

#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <normgen/ref/input_error.hpp>

namespace normgen::output {

namespace {
std::string real_path(const std::string& path) {
    char buffer[PATH_MAX];
    return realpath(path.c_str(), buffer) ? std::string(buffer) : path;
}

std::string name_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A dangling symlink names the file it points to: that is what is created (a link to an
// existing file is written through too), the link itself stays. Follows a chain of links.
std::string link_target(const std::string& path, const std::string& cannot) {
    std::string current = path;
    for (int depth = 0; depth < 40; ++depth) {
        struct stat s {};
        if (lstat(current.c_str(), &s) != 0 || !S_ISLNK(s.st_mode)) return current;
        char buffer[PATH_MAX];
        const ssize_t n = readlink(current.c_str(), buffer, sizeof buffer - 1);
        if (n <= 0) throw InputError(cannot + std::strerror(errno));
        const std::string target(buffer, static_cast<std::size_t>(n));
        current = target.front() == '/' ? target : directory_of(current) + "/" + target;
    }
    throw InputError(cannot + std::strerror(ELOOP));
}
}  // namespace

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

OutputTarget check_target(const std::string& path, const std::string& option) {
    if (path.empty()) throw InputError(option + " needs a file name, got ''");
    OutputTarget t{option, path, "", false, false, 0, 0};
    const std::string cannot = option + ": cannot write '" + path + "': ";
    struct stat s {};
    if (path == "-") {  // standard output itself, whatever it is: written in place through fd 1
        if (fstat(STDOUT_FILENO, &s) != 0) throw InputError(cannot + "standard output is closed");
        t.exists = t.special = true;
        t.resolved = path;
        t.dev = s.st_dev;
        t.ino = s.st_ino;
        return t;
    }
    if (stat(path.c_str(), &s) == 0) {
        if (S_ISDIR(s.st_mode)) throw InputError(option + ": '" + path + "' is a directory, not a file name");
        t.exists = true;
        t.special = !S_ISREG(s.st_mode);
        t.dev = s.st_dev;
        t.ino = s.st_ino;
        // Root may write anything: a file without any write bit was made read-only on purpose.
        if (access(path.c_str(), W_OK) != 0 || (!t.special && (s.st_mode & 0222) == 0))
            throw InputError(cannot + "it exists and is read-only (normgen does not replace it)");
        t.resolved = t.special ? path : real_path(path);
        if (t.special) return t;
    } else if (errno != ENOENT && errno != ENOTDIR) {
        throw InputError(cannot + std::strerror(errno));
    }
    const std::string created = t.exists ? t.resolved : link_target(path, cannot);
    const std::string via = created == path || t.exists ? "" : "(a symlink to '" + created + "') ";
    const std::string dir = directory_of(created);
    if (stat(dir.c_str(), &s) != 0) throw InputError(cannot + via + "directory '" + dir + "' does not exist");
    if (!S_ISDIR(s.st_mode)) throw InputError(cannot + via + "'" + dir + "' is not a directory");
    if (access(dir.c_str(), W_OK) != 0) throw InputError(cannot + via + "directory '" + dir + "' is not writable");
    if (!t.exists) {
        const std::string real_dir = real_path(dir);
        t.resolved = real_dir + (real_dir.back() == '/' ? "" : "/") + name_of(created);
    }
    return t;
}

bool same_file(const OutputTarget& a, const OutputTarget& b) {
    if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
    return !a.exists && !b.exists && a.resolved == b.resolved;
}

}  // namespace normgen::output
