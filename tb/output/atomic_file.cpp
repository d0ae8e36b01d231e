#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <random>

#include <normgen/ref/input_error.hpp>
#include <normgen/system/temporaries.hpp>

namespace normgen::output {

namespace {
constexpr int attempts = 100;
constexpr std::size_t longest_name = 200;  // NAME_MAX 255 less the suffix

std::string random_suffix() {
    static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    static std::mt19937_64 generator{std::random_device{}() ^ static_cast<unsigned long long>(getpid())};
    std::string s(6, ' ');
    for (char& c : s) c = letters[generator() % (sizeof letters - 1)];
    return s;
}
}  // namespace

AtomicFile::AtomicFile(OutputTarget target) : target_(std::move(target)) {
    if (target_.special) {
        // `-` shares fd 1's file offset with std::cout (a new open of /dev/stdout would not).
        fd_ = target_.path == "-" ? fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0)
                                  : open(target_.path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd_ < 0) fail("cannot write '" + target_.path + "'", errno);
    } else {
        const std::string dir = directory_of(target_.resolved);
        const std::string name = target_.resolved.substr(dir.size() + (dir == "/" ? 0 : 1)).substr(0, longest_name);
        for (int i = 0; i < attempts && fd_ < 0; ++i) {
            temporary_ = dir + (dir == "/" ? "" : "/") + name + ".partial-" + random_suffix();
            fd_ = open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
            if (fd_ < 0 && errno != EEXIST) fail("cannot create a temporary file in '" + dir + "'", errno);
        }
        if (fd_ < 0) fail("cannot create a temporary file in '" + dir + "'", EEXIST);
        struct stat s {};
        fstat(fd_, &s);
        dev_ = s.st_dev;
        ino_ = s.st_ino;
        slot_ = track_temporary(temporary_, dev_, ino_);
    }
    buffer_ = std::make_unique<FdStreamBuf>(fd_);
    stream_.rdbuf(buffer_.get());
    // Written in place, `-` or /dev/stdout shares its terminal, pipe or file with std::cout:
    // tied, the report printed before a CSV stays before it.
    if (target_.special) stream_.tie(&std::cout);
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) close(fd_);
    if (slot_ >= 0) {
        remove_own(temporary_, dev_, ino_);
        untrack_temporary(slot_);
    }
}

void AtomicFile::fail(const std::string& what, int error) const {
    throw InputError(target_.option + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::finish() {
    if (fd_ < 0) return;
    stream_.flush();
    int error = buffer_->flush() ? 0 : buffer_->error();
    // A device or pipe cannot be synced (EINVAL); a file's delayed write-back errors show here.
    if (error == 0 && fsync(fd_) != 0 && !(target_.special && (errno == EINVAL || errno == EROFS))) error = errno;
    if (close(fd_) != 0 && error == 0) error = errno;
    fd_ = -1;
    if (error != 0) fail("cannot write '" + target_.path + "'", error);
}

void AtomicFile::publish() {
    finish();
    if (slot_ < 0) return;
    if (std::rename(temporary_.c_str(), target_.resolved.c_str()) != 0)
        fail("cannot rename the finished file to '" + target_.path + "'", errno);
    untrack_temporary(slot_);
    slot_ = -1;
}

}  // namespace normgen::output
