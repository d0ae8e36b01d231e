#include <normgen/explore/widths_table.hpp>

#include <cstdio>
#include <limits>
#include <string>

#include <normgen/explore/depth_model.hpp>

namespace normgen::explore {

namespace {
std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string configuration(const Form& f, const Candidate& k) {
    std::string text = "W " + std::to_string(k.arith.width);
    if (f.uses_cos_width()) text += " C " + std::to_string(k.arith.cos_width);
    if (f.uses_rounding()) text += k.arith.rounding == ref::Rounding::nearest ? " nearest" : " truncate";
    if (f.uses_carry_in()) text += " cin " + std::to_string(k.arith.carry_in);
    return text;
}

// What the external unit delivers and costs: "N 19 b, cos 21 b within 0.531 LSB: 1 unit, 24817 GE".
std::string setup(const Candidate& k) {
    if (!k.setup || !k.setup_needs) return "N_A, N_B passed through";  // a unit is priced for its needs only
    const SetupNeeds& needs = *k.setup_needs;
    std::string coefficient = needs.coef_is_k ? "k " : "cos ";
    coefficient += std::to_string(needs.coef_bits) + " b";
    if (needs.coef_exp_bits > 0) coefficient += " + " + std::to_string(needs.coef_exp_bits) + " b exp";
    std::string text = "N " + std::to_string(needs.state_bits) + " b, " + coefficient + " within " +
                       fixed(k.domain.setup_error_lsb, 3) + " LSB: " + std::to_string(k.setup->units) +
                       (k.setup->units == 1 ? " unit, " : " units, ") + fixed(k.setup->cost_ge, 0) + " GE";
    if (needs.normals_per_line > 2) text += ", " + std::to_string(needs.normals_per_line) + " normals a line";
    return text;
}

void cells(std::ostream& out, const std::vector<std::string>& items, const std::vector<int>& widths) {
    std::string line;
    for (std::size_t i = 0; i < items.size(); ++i) {
        std::string item = items[i];
        if (i + 1 < items.size())
            item.resize(std::max<std::size_t>(item.size(), static_cast<std::size_t>(widths[i])), ' ');
        line += (i ? "  " : "") + item;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
}
}  // namespace

void write_widths_table(std::ostream& out, const WidthsTable& t) {
    out << "Lines of " << t.domain.min_pixels << "..n pixels, psi " << fixed(t.domain.psi.lo_deg, 1) << ".."
        << fixed(t.domain.psi.hi_deg, 1) << " deg, set-up codes within " << fixed(t.domain.setup_error_lsb, 3)
        << " LSB (requested; each row's unit proves its own); errors in 8-bit shade LSB (255 |N - ideal|).\n"
        << "certified: proven bound; unbroken: no line found above the target; total GE: datapath and set-up unit.\n";
    const bool rates = t.objective != Objective::area;
    if (rates)
        out << "best by " << to_string(t.objective) << "; levels: logic depth, MHz at " << fixed(gate_delay_ps, 0)
            << " ps a level + " << fixed(register_overhead_ps, 0) << " ps a register (docs/exploration.md).\n";
    std::vector<int> widths = {18, 5, 6, 9, 28, 7, 7, 6, 10, 7, 10};
    std::vector<std::string> heads = {"form",  "n",     "target", "kind",     "configuration",
                                      "bound", "worst", "at m",   "total GE", "patent"};
    if (rates) {
        widths.insert(widths.end() - 1, {6, 6, 9});
        heads.insert(heads.end(), {"levels", "MHz", "normals/s"});
    }
    heads.push_back("set-up");
    cells(out, heads, widths);
    for (const WidthsRow& row : t.rows) {
        const WidthAnswer& a = row.answer;
        std::vector<std::string> items = {row.form, std::to_string(row.pixels), fixed(row.target.shade8, 2), a.kind};
        if (!a.choice) {
            items.push_back("none: " + a.note);
            cells(out, items, widths);
            continue;
        }
        items.push_back(configuration(*row.form_model, *a.choice));
        const auto& bound = a.choice->bound;
        items.push_back(bound && bound->normal < std::numeric_limits<double>::infinity() ? fixed(bound->shade8(), 3)
                                                                                         : "-");
        items.push_back(a.search.lines_tried > 0 ? fixed(a.search.worst.shade8, 3) : "-");
        items.push_back(a.search.lines_tried > 0 ? std::to_string(a.search.worst.line.pixels) : "-");
        items.push_back(fixed(a.choice->total_cost_ge, 0));
        items.push_back(row.patent_total_cost_ge
                            ? fixed(100 * a.choice->total_cost_ge / *row.patent_total_cost_ge, 0) + " %"
                            : "-");
        if (rates) {
            const Throughput rate = throughput(a.choice->cost);
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", rate.normals_per_s);
            items.insert(items.end(), {fixed(rate.depth_levels, 0), fixed(rate.clock_mhz, 0), text});
        }
        items.push_back(setup(*a.choice));
        cells(out, items, widths);
    }
}

}  // namespace normgen::explore
