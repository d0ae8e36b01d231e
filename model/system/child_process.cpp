#include <normgen/system/child_process.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <normgen/system/temporaries.hpp>

namespace normgen::output {

int run_child(const std::vector<std::string>& argv, const ChildOutput& output) {
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = getpid();
    // The cleanup signals wait until the child is tracked (parent) or has its own handlers (child).
    sigset_t cleanup, previous;
    sigemptyset(&cleanup);
    for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGABRT}) sigaddset(&cleanup, s);
    sigprocmask(SIG_BLOCK, &cleanup, &previous);
    const pid_t pid = fork();
    if (pid < 0) {
        sigprocmask(SIG_SETMASK, &previous, nullptr);
        return -1;
    }
    if (pid == 0) {  // only async-signal-safe calls until exec
        struct sigaction action {};
        action.sa_handler = SIG_DFL;  // not normgen's cleanup handlers: they would remove its temporaries
        for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGABRT}) {
            struct sigaction old {};
            sigaction(s, nullptr, &old);
            if (old.sa_handler != SIG_IGN) sigaction(s, &action, nullptr);
        }
        sigprocmask(SIG_SETMASK, &previous, nullptr);
        setpgid(0, 0);
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent) _exit(127);  // normgen died before the line above
        if (!output.path.empty()) {
            const int fd = open(output.path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
            if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || (output.with_stderr && dup2(fd, STDERR_FILENO) < 0))
                _exit(127);
        }
        execvp(args[0], args.data());
        _exit(127);
    }
    setpgid(pid, pid);  // also here, so the group exists before the handler could signal it
    const int slot = track_child(pid);
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    int status = 0;
    pid_t done;
    while ((done = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {}
    untrack_child(slot);
    if (done < 0) return -1;
    return WIFEXITED(status) && WEXITSTATUS(status) != 127 ? WEXITSTATUS(status) : -1;
}

}  // namespace normgen::output
