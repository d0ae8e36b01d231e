#include <normgen/explore/widths_csv.hpp>

#include <iomanip>
#include <limits>

#include <normgen/explore/depth_model.hpp>

namespace normgen::explore {

const std::vector<std::string> widths_columns = {"form",
                                                 "pixels",
                                                 "kind",
                                                 "width",
                                                 "cos_width",
                                                 "rounding",
                                                 "carry_in",
                                                 "target_shade8_lsb",
                                                 "bound_shade8_lsb",
                                                 "worst_found_shade8_lsb",
                                                 "worst_psi_deg",
                                                 "worst_na",
                                                 "worst_nb",
                                                 "cost_ge",
                                                 "multipliers",
                                                 "adders",
                                                 "register_bits",
                                                 "table_bits",
                                                 "target_deg",
                                                 "bound_deg",
                                                 "worst_found_deg",
                                                 "bound_setup_shade8_lsb",
                                                 "bound_rounding_shade8_lsb",
                                                 "bound_coefficient_shade8_lsb",
                                                 "lines_searched",
                                                 "note",
                                                 "min_pixels",
                                                 "worst_pixels",
                                                 "bound_pixels",
                                                 "total_cost_ge",
                                                 "patent_share",
                                                 "setup_error_lsb",
                                                 "setup_state_bits",
                                                 "setup_coef_bits",
                                                 "setup_coef_exp_bits",
                                                 "setup_guard_bits",
                                                 "setup_units",
                                                 "setup_cost_ge",
                                                 "setup_clocks",
                                                 "depth_levels",
                                                 "clock_mhz",
                                                 "normals_per_s"};

namespace {
// A note may hold a comma: quote it as RFC 4180 does.
void write_text(std::ostream& out, const std::string& text) {
    if (text.find_first_of(",\"") == std::string::npos) {
        out << text;
        return;
    }
    out << '"';
    for (const char c : text) out << (c == '"' ? "\"\"" : std::string(1, c));
    out << '"';
}
}  // namespace

void write_widths_header(std::ostream& out, const HeaderKeys& keys) {
    write_csv_header(out, "normgen widths csv", 2, keys, widths_columns);  // 2: depth_levels, clock_mhz, normals_per_s
}

void write_widths_row(std::ostream& out, const WidthsRow& row) {
    const WidthAnswer& a = row.answer;
    out << std::setprecision(10) << row.form << ',' << row.pixels << ',' << a.kind << ',';
    const Candidate* choice = a.choice ? &*a.choice : nullptr;
    const bool searched = a.search.lines_tried > 0;
    if (choice) {
        write_config_cells(out, *row.form_model, choice->arith);
    } else {
        out << ",,,";
    }
    out << ',' << row.target.shade8 << ',';
    const ErrorBound* bound = choice && choice->bound && choice->bound->normal < std::numeric_limits<double>::infinity()
                                  ? &*choice->bound
                                  : nullptr;  // a finite proven bound
    if (bound) out << bound->shade8();
    out << ',';
    if (searched) {
        out << a.search.worst.shade8 << ',' << a.search.worst.psi_deg << ',';
        write_vector(out, a.search.worst.line.na);
        out << ',';
        write_vector(out, a.search.worst.line.nb);
    } else {
        out << ",,,";
    }
    out << ',';
    if (choice) {
        const Cost& c = choice->cost;
        out << choice->cost_ge << ',' << c.multipliers << ',' << c.adders << ',' << c.register_bits << ','
            << c.table_bits;
    } else {
        out << ",,,,";
    }
    out << ',';
    if (row.target.degrees) out << *row.target.degrees;
    out << ',';
    if (bound) out << bound->degrees();
    out << ',';
    if (searched) out << a.search.worst.degrees;
    out << ',';
    if (bound) {
        const ErrorBound& b = *bound;
        out << ref::shade8_levels * b.setup << ',' << ref::shade8_levels * b.rounding << ','
            << ref::shade8_levels * b.coefficient;
    } else {
        out << ",,";
    }
    out << ',' << a.search.lines_tried << ',';
    write_text(out, a.note);
    out << ',' << row.domain.min_pixels << ',';
    if (searched) out << a.search.worst.line.pixels;
    out << ',';
    if (bound) out << bound->span;
    out << ',';
    if (choice) out << choice->total_cost_ge;
    out << ',';
    if (choice && row.patent_total_cost_ge) out << choice->total_cost_ge / *row.patent_total_cost_ge;
    out << ',';
    if (choice) out << choice->domain.setup_error_lsb;
    out << ',';
    if (choice && choice->setup && choice->setup_needs) {  // a unit is priced for its needs only
        const SetupNeeds& needs = *choice->setup_needs;
        const SetupUnitPrice& unit = *choice->setup;
        out << needs.state_bits << ',' << needs.coef_bits << ',' << needs.coef_exp_bits << ',' << unit.guard_bits << ','
            << unit.units << ',' << unit.cost_ge << ',' << unit.clocks;
    } else {
        out << ",,,,,,";
    }
    out << ',';
    if (choice) {
        const Throughput rate = throughput(choice->cost);
        out << rate.depth_levels << ',' << rate.clock_mhz << ',' << rate.normals_per_s;
    } else {
        out << ",,";
    }
    out << '\n';
}

}  // namespace normgen::explore
