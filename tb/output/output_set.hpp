#pragma once
// The output files of one command: each checked and its temporary created before any work, no
// two the same file, all committed together at the end (every file finished before any is
// renamed, so a write failure in one leaves none of them under its final name).
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "output/atomic_file.hpp"

namespace normgen::output {

class OutputSet {
public:
    // InputError if `path` cannot be written or is the same file as an output added before;
    // `-` is standard output.
    AtomicFile& add(const std::string& path, const std::string& option);
    void discard(const AtomicFile& file);  // not written after all: its temporary is removed
    // Said after the file's "wrote" line, in parentheses: "normgen: wrote out/line.gtkw (replacing ...)".
    void note(const AtomicFile& file, const std::string& text) { notes_[&file] = text; }
    // Finishes every file, checks standard output (what the command printed before), then renames
    // each onto its target: an error in any leaves none of them under its final name. Whatever
    // the command still prints after commit must not be able to fail it.
    void commit();

private:
    std::vector<std::unique_ptr<AtomicFile>> files_;
    std::map<const AtomicFile*, std::string> notes_;
};

// From then on each commit names every file it wrote on standard error ("normgen: wrote
// out/line.vcd"); the command line turns it on, and off again for --quiet.
void announce_written_files(bool on);

}  // namespace normgen::output
