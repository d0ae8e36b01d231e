#include <normgen/system/temporaries.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cerrno>
#include <iterator>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace normgen::output {

namespace {
// Fixed storage, no allocation: the handler may only read it (async-signal-safe).
enum class Kind : std::uint8_t { own_file, name, directory };
struct Slot {
    std::atomic<int> state{0};  // 0 free, 1 being filled, 2 tracked
    char path[PATH_MAX];
    Kind kind;
    dev_t dev;
    ino_t ino;
};
constexpr int slot_count = 32;
Slot slots[slot_count];
std::atomic<pid_t> children[8];
const int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGABRT};

bool is_own(const char* path, dev_t dev, ino_t ino) {
    struct stat s {};
    return lstat(path, &s) == 0 && s.st_dev == dev && s.st_ino == ino;
}

// The tree under the directory `at` in `parent`, with async-signal-safe calls only.
void remove_tree(int parent, const char* at, int depth) {
    const int fd = openat(parent, at, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buffer[4096];
    // Reading on while removing may skip entries: read again from the start until a pass removes nothing.
    for (bool removed = true; removed && depth < 16;) {
        removed = false;
        lseek(fd, 0, SEEK_SET);
        for (long n; (n = syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0;)
            for (long offset = 0; offset < n;) {
                const auto* entry = reinterpret_cast<const dirent64*>(buffer + offset);
                offset += entry->d_reclen;
                const char* name = entry->d_name;
                if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
                if (unlinkat(fd, name, 0) == 0) {
                    removed = true;
                } else if (errno == EISDIR) {
                    remove_tree(fd, name, depth + 1);
                    removed = unlinkat(fd, name, AT_REMOVEDIR) == 0 || removed;
                }
            }
    }
    close(fd);
}

void on_signal(int signal) {
    // The children first: a helper still running could write its output again.
    for (auto& child : children)
        if (const pid_t pid = child.load(); pid > 0) {
            kill(-pid, SIGTERM);
            kill(pid, SIGTERM);
            int status;
            while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
        }
    for (Slot& s : slots) {
        if (s.state.load() != 2) continue;
        if (s.kind == Kind::own_file && is_own(s.path, s.dev, s.ino)) unlink(s.path);
        if (s.kind == Kind::name) unlink(s.path);
        if (s.kind == Kind::directory) {
            remove_tree(AT_FDCWD, s.path, 0);
            rmdir(s.path);
        }
    }
    // The default action, as if normgen had no handler: the exit status still names the signal.
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    sigaction(signal, &action, nullptr);
    raise(signal);
}

void install_handlers() {
    for (const int signal : cleanup_signals) {
        struct sigaction previous {};
        sigaction(signal, nullptr, &previous);
        if (previous.sa_handler == SIG_IGN) continue;  // e.g. SIGHUP under nohup: stays ignored
        struct sigaction action {};
        action.sa_handler = on_signal;
        sigemptyset(&action.sa_mask);
        for (const int other : cleanup_signals) sigaddset(&action.sa_mask, other);
        sigaction(signal, &action, nullptr);
    }
}

void ensure_handlers() {
    static std::once_flag installed;
    std::call_once(installed, install_handlers);
}

int track(const std::string& path, Kind kind, dev_t dev, ino_t ino) {
    ensure_handlers();
    if (path.size() >= PATH_MAX) throw std::length_error("temporary path too long: " + path);
    for (int i = 0; i < slot_count; ++i) {
        int expected = 0;
        if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
        slots[i].kind = kind;
        slots[i].dev = dev;
        slots[i].ino = ino;
        slots[i].state.store(2);
        return i;
    }
    throw std::length_error("more than 32 temporary files at once");
}
}  // namespace

int track_temporary(const std::string& path, dev_t dev, ino_t ino) { return track(path, Kind::own_file, dev, ino); }
int track_scratch_name(const std::string& path) { return track(path, Kind::name, 0, 0); }
int track_scratch_directory(const std::string& path) { return track(path, Kind::directory, 0, 0); }

int track_child(pid_t pid) {
    ensure_handlers();
    for (int i = 0; i < static_cast<int>(std::size(children)); ++i) {
        pid_t expected = 0;
        if (children[i].compare_exchange_strong(expected, pid)) return i;
    }
    throw std::length_error("more than 8 child processes at once");
}

void untrack_child(int slot) { children[slot].store(0); }

void untrack_temporary(int slot) { slots[slot].state.store(0); }

bool remove_own(const std::string& path, dev_t dev, ino_t ino) {
    return is_own(path.c_str(), dev, ino) && unlink(path.c_str()) == 0;
}

}  // namespace normgen::output
