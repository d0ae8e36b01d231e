#include <normgen/explore/csv_cells.hpp>

#include <iomanip>

namespace normgen::explore {

void write_csv_header(std::ostream& out, const std::string& title, int version, const HeaderKeys& keys,
                      const std::vector<std::string>& columns) {
    if (!title.empty()) out << "# " << title << '\n';
    out << "# csv_version=" << version << '\n';
    for (const auto& [key, value] : keys) out << "# " << key << '=' << value << '\n';
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << '\n';
}

void write_config_cells(std::ostream& out, const Form& form, const ref::ArithConfig& arith) {
    out << arith.width << ',';
    if (form.uses_cos_width()) out << arith.cos_width;
    out << ',';
    if (form.uses_rounding()) out << ref::to_string(arith.rounding);
    out << ',';
    if (form.uses_carry_in()) out << arith.carry_in;
}

void write_vector(std::ostream& out, const ref::Vec3& v) {
    out << std::setprecision(17) << v.x << ';' << v.y << ';' << v.z << std::setprecision(10);
}

}  // namespace normgen::explore
