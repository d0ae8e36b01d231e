#include "output/output_set.hpp"

#include <iostream>

#include <normgen/ref/input_error.hpp>
#include "output/standard_output.hpp"

namespace normgen::output {

AtomicFile& OutputSet::add(const std::string& path, const std::string& option) {
    OutputTarget target = check_target(path, option);
    for (const auto& f : files_)
        if (same_file(f->target(), target))
            throw InputError(f->target().option + " and " + option + " name the same file '" + path + "'");
    files_.push_back(std::make_unique<AtomicFile>(std::move(target)));
    return *files_.back();
}

void OutputSet::discard(const AtomicFile& file) {
    notes_.erase(&file);
    for (auto it = files_.begin(); it != files_.end(); ++it)
        if (it->get() == &file) {
            files_.erase(it);
            return;
        }
}

namespace {
bool announce = false;
}  // namespace

void announce_written_files(bool on) { announce = on; }

void OutputSet::commit() {
    for (const auto& f : files_) f->finish();
    // Exit 2 promises no file under its final name: what the command printed so far must have
    // reached standard output before the first rename.
    finish_standard_output();
    for (const auto& f : files_) f->publish();
    if (!announce) return;
    for (const auto& f : files_)
        if (!f->target().special) {
            std::cerr << "normgen: wrote " << f->target().path;
            if (const auto note = notes_.find(f.get()); note != notes_.end()) std::cerr << " (" << note->second << ')';
            std::cerr << '\n';
        }
}

}  // namespace normgen::output
