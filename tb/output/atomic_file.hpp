#pragma once
// An output file written whole or not at all. The data goes to a temporary that normgen creates
// itself beside the target (NAME.partial-XXXXXX, O_CREAT|O_EXCL|O_NOFOLLOW: never an existing
// file, never through a symlink), every write checked; finish() flushes, fsyncs and closes it,
// publish() renames it onto the target. Unless published, the destructor removes the temporary
// (if the name still holds it), so concurrent runs never share or tear one file and a failed run
// leaves the target as it was. A special target (/dev/stdout, a FIFO) is written in place.
#include <sys/types.h>

#include <memory>
#include <ostream>
#include <string>

#include "output/fd_streambuf.hpp"
#include "output/output_target.hpp"

namespace normgen::output {

class AtomicFile {
public:
    explicit AtomicFile(OutputTarget target);  // InputError if the temporary cannot be created
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return stream_; }
    const OutputTarget& target() const { return target_; }
    const std::string& temporary() const { return temporary_; }  // empty for a special target

    void finish();   // InputError naming the option and the cause if any write failed
    void publish();  // finishes if not yet, then renames; InputError if either fails
    void commit() { publish(); }

private:
    [[noreturn]] void fail(const std::string& what, int error) const;
    OutputTarget target_;
    std::string temporary_;
    int fd_ = -1;
    dev_t dev_ = 0;
    ino_t ino_ = 0;
    int slot_ = -1;
    std::unique_ptr<FdStreamBuf> buffer_;
    std::ostream stream_{nullptr};
};

}  // namespace normgen::output
