#include <normgen/explore/widths_query.hpp>

#include <map>

#include <normgen/explore/form_registry.hpp>

namespace normgen::explore {

void widths_rows(const WidthsQuery& query, const WidthsSteps& steps) {
    const auto patent_form = make_form("patent");
    std::map<long long, std::vector<Candidate>> patent_by_n;  // the reference of the share column
    for (const Form* form : query.forms)
        for (const long long n : query.pixels) {
            if (steps.begin) steps.begin(*form, n);
            WidthQuery q;
            q.form = form;
            q.domain = {query.min_pixels, n, query.psi, query.setup_error_lsb};
            q.search.threads = query.threads;
            q.search.seed = query.seed;
            q.objective = query.objective;
            const std::vector<Candidate> all = candidates(*form, q.domain, true, query.threads);
            auto reference_n = patent_by_n.find(n);
            if (reference_n == patent_by_n.end())
                reference_n =
                    patent_by_n
                        .emplace(
                            n, form->name() == "patent" ? all : candidates(*patent_form, q.domain, true, query.threads))
                        .first;
            const std::vector<Candidate>& patent = reference_n->second;
            for (const WidthTarget& target : query.targets) {
                q.target = target;
                const auto reference = query.objective == Objective::area
                                           ? cheapest_certified(patent, target)
                                           : cheapest_certified(ordered_for(patent, query.objective), target);
                for (const WidthAnswer& a : choose_widths(q, all)) {
                    WidthsRow row{form->name(), n, target, form, a, q.domain, std::nullopt};
                    if (reference) row.patent_total_cost_ge = reference->total_cost_ge;
                    if (steps.row) steps.row(row);
                }
            }
            if (steps.end) steps.end();
        }
}

}  // namespace normgen::explore
