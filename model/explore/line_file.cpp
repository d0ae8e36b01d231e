#include <normgen/explore/line_file.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include <normgen/ref/input_error.hpp>
#include <normgen/explore/sweep_grid.hpp>

namespace normgen::explore {

namespace {
void check_end(const ref::Vec3& v, const std::string& where, const char* which) {
    const double largest = std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
    if (!(largest > 0)) throw InputError(where + ": " + which + " is not a non-zero vector");
}

// The next row of `in` into `row`, false at the end; InputError past max_row_chars characters
// (`--lines /dev/zero` is one endless row) or past max_file_rows rows (endless blank rows).
bool next_row(std::istream& in, std::string& row, long long number, const std::string& file) {
    row.clear();
    if (number > max_file_rows && in.peek() != std::char_traits<char>::eof())
        throw InputError(file + ": more than " + std::to_string(max_file_rows) +
                         " rows (comments and blank rows count)");
    for (int c; (c = in.get()) != std::char_traits<char>::eof();) {
        if (c == '\n') return true;
        if (row.size() >= static_cast<std::size_t>(max_row_chars))
            throw InputError(file + " row " + std::to_string(number) + ": longer than " +
                             std::to_string(max_row_chars) + " characters");
        row.push_back(static_cast<char>(c));
    }
    return !row.empty();
}
}  // namespace

std::vector<LineEnds> read_line_file(const std::string& path, const std::string& option) {
    std::ifstream in(path);
    if (!in) throw InputError(option + ": cannot read '" + path + "'");
    std::vector<LineEnds> lines;
    std::string row;
    for (long long number = 1; next_row(in, row, number, option + " " + path); ++number) {
        if (const auto hash = row.find('#'); hash != std::string::npos) row.erase(hash);
        std::istringstream fields(row);
        std::string a, b, extra;
        if (!(fields >> a)) continue;
        const std::string where = option + " " + path + " row " + std::to_string(number);
        if (!(fields >> b) || (fields >> extra)) throw InputError(where + ": expected 'ax,ay,az bx,by,bz'");
        const LineEnds ends{ref::parse_vec3(a, where + ": N_A"), ref::parse_vec3(b, where + ": N_B")};
        check_end(ends.first, where, "N_A");
        check_end(ends.second, where, "N_B");
        // Scaled by the largest component first, so 1e-200 or 1e300 components keep their angle.
        const auto scaled = [](ref::Vec3 v) {
            const double m = std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
            return (1.0 / m) * v;
        };
        const double psi = ref::angle_degrees(scaled(ends.first), scaled(ends.second));
        if (!(psi <= max_psi_deg))
            throw InputError(where + ": N_A and N_B are " + std::to_string(psi) + " degrees apart, more than " +
                             std::to_string(max_psi_deg));
        if (static_cast<long long>(lines.size()) >= max_file_lines)
            throw InputError(option + " " + path + ": more than " + std::to_string(max_file_lines) + " lines");
        lines.push_back(ends);
    }
    if (in.bad()) throw InputError(option + ": reading '" + path + "' failed");
    if (lines.empty()) throw InputError(option + " " + path + ": no line in the file");
    return lines;
}

}  // namespace normgen::explore
