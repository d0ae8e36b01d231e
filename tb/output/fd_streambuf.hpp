#pragma once
// A stream buffer on a file descriptor whose every write is checked: the first failure (disk
// full, EFBIG, /dev/full, EIO) is kept, later output is dropped, and the owner reports it.
#include <streambuf>
#include <vector>

namespace normgen::output {

class FdStreamBuf : public std::streambuf {
public:
    explicit FdStreamBuf(int fd);
    FdStreamBuf(const FdStreamBuf&) = delete;
    FdStreamBuf& operator=(const FdStreamBuf&) = delete;

    bool flush();                      // writes what is buffered; false once any write failed
    int error() const { return error_; }  // errno of the first failed write, 0 if none

protected:
    int_type overflow(int_type c) override;
    int sync() override { return flush() ? 0 : -1; }

private:
    void write_all(const char* data, std::size_t size);
    int fd_;
    int error_ = 0;
    std::vector<char> buffer_;
};

}  // namespace normgen::output
