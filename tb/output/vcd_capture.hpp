#pragma once
// The testbench's tracer (trace::VcdWriter) writes to a file name, and a VCD must reach its
// target whole or not at all, like every output (AtomicFile). So the tracer is given a FIFO in a
// private directory normgen creates (NAME.pipe-XXXXXX, mode 0700) and a thread copies what it
// writes into the VCD's AtomicFile, every write checked there. (SystemC's own tracer, used until
// VcdWriter replaced it, never checked a write and aborted on a name it could not open.)
#include <sys/types.h>

#include <string>
#include <thread>

#include "atomic_file.hpp"

namespace normgen::output {

class VcdCapture {
public:
    explicit VcdCapture(AtomicFile& vcd);  // InputError if the FIFO cannot be made
    ~VcdCapture();                        // after the tracer is closed (or was never opened)
    VcdCapture(const VcdCapture&) = delete;
    VcdCapture& operator=(const VcdCapture&) = delete;

    // The name to give the tracer; it ends in ".vcd", as the testbench expects.
    const std::string& tracer_path() const { return fifo_; }
    // Call once the tracer is closed: waits for the copy to end; write errors surface when the
    // AtomicFile is finished.
    void finish();

private:
    void copy();
    AtomicFile& vcd_;
    std::string dir_, fifo_;
    int dir_slot_ = -1, fifo_slot_ = -1;
    dev_t dir_dev_ = 0, fifo_dev_ = 0;
    ino_t dir_ino_ = 0, fifo_ino_ = 0;
    int read_fd_ = -1;
    int hold_fd_ = -1;  // a writer of our own, so the copy sees end-of-file only when we close it
    int read_error_ = 0;
    std::thread copier_;
};

}  // namespace normgen::output
