#include "temporaries.hpp"

#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace normgen::output {

namespace {
// Fixed storage, no allocation: the handler may only read it (async-signal-safe).
struct Slot {
    std::atomic<int> state{0};  // 0 free, 1 being filled, 2 tracked
    char path[PATH_MAX];
    dev_t dev;
    ino_t ino;
};
constexpr int slot_count = 32;
Slot slots[slot_count];
const int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGABRT};

bool is_own(const char* path, dev_t dev, ino_t ino) {
    struct stat s {};
    return lstat(path, &s) == 0 && s.st_dev == dev && s.st_ino == ino;
}

void on_signal(int signal) {
    for (Slot& s : slots)
        if (s.state.load() == 2 && is_own(s.path, s.dev, s.ino)) unlink(s.path);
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
}  // namespace

int track_temporary(const std::string& path, dev_t dev, ino_t ino) {
    static std::once_flag installed;
    std::call_once(installed, install_handlers);
    if (path.size() >= PATH_MAX) throw std::length_error("temporary path too long: " + path);
    for (int i = 0; i < slot_count; ++i) {
        int expected = 0;
        if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
        slots[i].dev = dev;
        slots[i].ino = ino;
        slots[i].state.store(2);
        return i;
    }
    throw std::length_error("more than 32 temporary files at once");
}

void untrack_temporary(int slot) { slots[slot].state.store(0); }

bool remove_own(const std::string& path, dev_t dev, ino_t ino) {
    return is_own(path.c_str(), dev, ino) && unlink(path.c_str()) == 0;
}

}  // namespace normgen::output
