#pragma once
// The coverage model as a UCIS XML interchange database, in the layout pyucis reads and writes
// (tools/coverage.py merges and reports them): one instance "normgen_tb", one covergroup
// instance per covergroup, coverpoints with their bins (type bins / ignore / illegal) and
// at_least, crosses with one bin per combination.
#include <ostream>
#include <string>

#include "coverage/model.hpp"

namespace normgen::coverage {

// `test_name`: the history node's logical name (the run's command line).
void write_ucis(const Model& model, std::ostream& out, const std::string& test_name);
// To `path` (replaced); false when it cannot be written.
bool write_ucis_file(const Model& model, const std::string& path, const std::string& test_name);

}  // namespace normgen::coverage
