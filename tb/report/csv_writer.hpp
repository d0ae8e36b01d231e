#pragma once
// The per-pixel CSV (docs/csv-format.md): `# key=value` header lines, then one row per pixel.
// The caller owns the file (output::AtomicFile: written under a unique temporary, renamed when complete).
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <normgen/ref/line_record.hpp>

namespace normgen::report {

void write_line_csv(std::ostream& out, const ref::LineRecord& record,
                    const std::vector<std::pair<std::string, std::string>>& extra_keys = {});

}  // namespace normgen::report
