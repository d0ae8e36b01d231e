#pragma once
// `normgen widths` end to end: for each form, pixel count and target, the certified and the
// unbroken configuration (explore::choose_widths) for every span up to n; a table a person reads
// on standard output, the CSV into --csv FILE (or alone on standard output for --csv -);
// progress and the file written on standard error.
#include <ostream>

#include "app/widths/request.hpp"

namespace normgen::tb {

// The table on `out` (and the CSV into --csv FILE), or the CSV alone on `out` for --csv -.
void widths_session(const WidthsRequest& request, std::ostream& out);

}  // namespace normgen::tb
