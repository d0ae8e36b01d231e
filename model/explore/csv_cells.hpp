#pragma once
// What the CSV files of sweep, widths and render share: the header block and the cells of a
// configuration and of a vector.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <normgen/explore/form.hpp>
#include <normgen/ref/vec3.hpp>

namespace normgen::explore {

using HeaderKeys = std::vector<std::pair<std::string, std::string>>;  // written as `# key=value`

// `# TITLE` (none when empty), `# csv_version=VERSION`, a `# key=value` line per key, the column
// names.
void write_csv_header(std::ostream& out, const std::string& title, int version, const HeaderKeys& keys,
                      const std::vector<std::string>& columns);

// The cells width,cos_width,rounding,carry_in of a configuration; an axis the form does not use is
// left empty.
void write_config_cells(std::ostream& out, const Form& form, const ref::ArithConfig& arith);

// A vector field as x;y;z with every digit: a row replays exactly through --lines or --na/--nb.
void write_vector(std::ostream& out, const ref::Vec3& v);

}  // namespace normgen::explore
