#pragma once
// The temporaries this process has created and not yet renamed or removed. A SIGINT, SIGTERM,
// SIGHUP, SIGPIPE or SIGABRT removes them (only if the name still holds the file normgen created)
// before the signal's default action ends the process, so an interrupted run leaves no litter.
#include <sys/types.h>

#include <string>

namespace normgen::output {

// Tracks the file `path` created as inode `ino` on `dev`; returns the slot to pass to
// untrack_temporary. Installs the signal handlers once.
int track_temporary(const std::string& path, dev_t dev, ino_t ino);
void untrack_temporary(int slot);

// A name only normgen's own temporaries lead to (vcd2fst's FILE.partial-XXXXXX.hier beside
// the FST's temporary), removed on a signal whatever it holds.
int track_scratch_name(const std::string& path);
// A scratch directory normgen made (an RTL build directory): the whole tree goes on a signal.
int track_scratch_directory(const std::string& path);

// A running child (child_process.hpp): on a signal its process group is terminated and reaped
// before the temporaries are removed, so it cannot recreate them.
int track_child(pid_t pid);
void untrack_child(int slot);

// Removes `path` if it is still the inode normgen created; false if it was not (left alone).
bool remove_own(const std::string& path, dev_t dev, ino_t ino);

}  // namespace normgen::output
