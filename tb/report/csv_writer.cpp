#include "report/csv_writer.hpp"

#include <iomanip>

namespace normgen::report {

void write_line_csv(std::ostream& out, const ref::LineRecord& rec,
                    const std::vector<std::pair<std::string, std::string>>& extra_keys) {
    const auto& s = rec.setup;
    const int w = rec.config.arith.width;
    out << "# normgen line csv\n# model=" << rec.model << '\n';
    for (const auto& [key, value] : rec.config.describe()) out << "# " << key << '=' << value << '\n';
    out << std::setprecision(17);
    out << "# pixels=" << s.pixels << "\n# cos_code=" << s.cos_code << "\n# counter=" << s.counter << '\n'
        << "# na=" << s.na.x << ',' << s.na.y << ',' << s.na.z << "\n# nb=" << s.nb.x << ',' << s.nb.y << ',' << s.nb.z
        << "\n# psi_rad=" << s.psi << "\n# phi_rad=" << s.phi << '\n'
        << "# code_encoding=twos_complement_raw_unsigned\n";
    if (s.device_guard_bits >= 0) out << "# setup=device\n# setup_guard_bits=" << s.device_guard_bits << '\n';
    for (const auto& [key, value] : extra_keys) out << "# " << key << '=' << value << '\n';
    // Columns are only ever appended (the contract of docs/csv-format.md).
    out << "t,x_code,y_code,z_code,x,y,z,ideal_x,ideal_y,ideal_z,angle_err_deg,max_err_lsb,norm_err,overflow,in_line,"
           "overflow_blocks,err_shade8_lsb\n";
    for (const auto& r : rec.rows) {
        const ref::Vec3 v = ref::decode_normal(r.code, rec.config.arith);
        out << r.t;
        for (const auto c : r.code) out << ',' << ref::to_raw(c, w);
        out << ',' << v.x << ',' << v.y << ',' << v.z << ',' << r.ideal.x << ',' << r.ideal.y << ',' << r.ideal.z << ','
            << r.error.angle_deg << ',' << r.error.max_lsb << ',' << r.error.norm_error << ','
            << (r.result_overflow ? 1 : 0) << ',' << (r.in_line ? 1 : 0) << ',' << ref::overflow_blocks(r.overflow)
            << ',' << r.shade8 << '\n';
    }
}

}  // namespace normgen::report
