#include "vcd_capture.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "input_error.hpp"
#include "temporaries.hpp"

namespace normgen::output {

namespace {
void identify(const std::string& path, dev_t& dev, ino_t& ino) {
    struct stat s {};
    lstat(path.c_str(), &s);
    dev = s.st_dev;
    ino = s.st_ino;
}
}  // namespace

VcdCapture::VcdCapture(AtomicFile& vcd) : vcd_(vcd) {
    const OutputTarget& t = vcd.target();
    std::string pattern = t.resolved + ".pipe-XXXXXX";
    const auto fail = [this, &t](const std::string& what) {
        const int error = errno;
        finish();  // removes what was made so far
        throw InputError(t.option + ": cannot write '" + t.path + "': " + what + ": " + std::strerror(error));
    };
    if (!mkdtemp(pattern.data())) fail("cannot create a private directory beside it");
    dir_ = pattern;
    identify(dir_, dir_dev_, dir_ino_);
    dir_slot_ = track_temporary(dir_, true, dir_dev_, dir_ino_);
    fifo_ = dir_ + "/trace.vcd";
    if (mkfifo(fifo_.c_str(), 0600) != 0) fail("cannot create a FIFO for the tracer");
    identify(fifo_, fifo_dev_, fifo_ino_);
    fifo_slot_ = track_temporary(fifo_, false, fifo_dev_, fifo_ino_);
    // Opening the read end without blocking, then a write end, never waits for the tracer.
    read_fd_ = open(fifo_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (read_fd_ < 0) fail("cannot open the tracer's FIFO");
    hold_fd_ = open(fifo_.c_str(), O_WRONLY | O_CLOEXEC);
    if (hold_fd_ < 0) fail("cannot open the tracer's FIFO");
    fcntl(read_fd_, F_SETFL, fcntl(read_fd_, F_GETFL) & ~O_NONBLOCK);
    copier_ = std::thread([this] { copy(); });
}

void VcdCapture::copy() {
    std::vector<char> buffer(1 << 16);
    for (;;) {
        const ssize_t n = read(read_fd_, buffer.data(), buffer.size());
        if (n > 0) {
            vcd_.stream().write(buffer.data(), n);  // checked by the AtomicFile; keeps draining on error
        } else if (n == 0) {
            return;
        } else if (errno != EINTR) {
            read_error_ = errno;
            return;
        }
    }
}

void VcdCapture::finish() {
    if (hold_fd_ >= 0) close(hold_fd_);
    hold_fd_ = -1;
    if (copier_.joinable()) copier_.join();
    if (read_fd_ >= 0) close(read_fd_);
    read_fd_ = -1;
    if (fifo_slot_ >= 0) {
        remove_own(fifo_, false, fifo_dev_, fifo_ino_);
        untrack_temporary(fifo_slot_);
        fifo_slot_ = -1;
    }
    if (dir_slot_ >= 0) {
        remove_own(dir_, true, dir_dev_, dir_ino_);
        untrack_temporary(dir_slot_);
        dir_slot_ = -1;
    }
    if (read_error_ != 0)
        throw InputError(vcd_.target().option + ": cannot write '" + vcd_.target().path +
                         "': reading the tracer's output: " + std::strerror(read_error_));
}

VcdCapture::~VcdCapture() {
    try {
        finish();
    } catch (const InputError&) {  // the VCD is dropped with its AtomicFile
    }
}

}  // namespace normgen::output
