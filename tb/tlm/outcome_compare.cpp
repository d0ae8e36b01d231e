#include "tlm/outcome_compare.hpp"

#include <algorithm>
#include <sstream>

namespace normgen::tb {

namespace {
class Differ {
public:
    Differ(OutcomeComparison& result, std::size_t limit) : result_(result), limit_(limit) {}
    template <typename A, typename B>
    void check(bool same, std::size_t line, const std::string& what, const A& expected, const B& got) {
        if (same) return;
        ++result_.differences;
        if (result_.shown.size() >= limit_) return;
        std::ostringstream s;
        s << "line " << line << ": " << what << ": TLM model " << expected << ", pin transactor " << got;
        result_.shown.push_back(s.str());
    }

private:
    OutcomeComparison& result_;
    std::size_t limit_;
};

std::string codes(const tlm_model::ResultEntry& e) {
    std::ostringstream s;
    s << "t=" << e.t << " (" << e.code[0] << ',' << e.code[1] << ',' << e.code[2] << ')';
    return s.str();
}
}  // namespace

OutcomeComparison compare_outcomes(const std::vector<TlmLineOutcome>& a, const std::vector<TlmLineOutcome>& b,
                                   std::size_t limit, bool normal_times) {
    OutcomeComparison r;
    Differ d(r, limit);
    d.check(a.size() == b.size(), 0, "lines completed", a.size(), b.size());
    const std::size_t lines = std::min(a.size(), b.size());
    for (std::size_t l = 0; l < lines; ++l) {
        const TlmLineOutcome &x = a[l], &y = b[l];
        ++r.lines;
        d.check(x.start_time == y.start_time, l, "START issued at", x.start_time, y.start_time);
        d.check(x.start_response == y.start_response, l, "START response", x.start_response, y.start_response);
        d.check(x.normals.size() == y.normals.size(), l, "normals", x.normals.size(), y.normals.size());
        const std::size_t n = std::min(x.normals.size(), y.normals.size());
        for (std::size_t k = 0; k < n; ++k) {
            const TlmNormal &p = x.normals[k], &q = y.normals[k];
            ++r.normals;
            d.check(p.entry.t == q.entry.t && p.entry.code == q.entry.code, l, "normal " + std::to_string(k),
                    codes(p.entry), codes(q.entry));
            d.check(!normal_times || p.time == q.time, l, "34 strobe of normal " + std::to_string(k), p.time, q.time);
        }
        d.check(x.done_time == y.done_time, l, x.reset ? "RESET done at" : "35 fell at", x.done_time, y.done_time);
        d.check(x.strobes == y.strobes, l, "strobes", x.strobes, y.strobes);
        d.check(x.status == y.status, l, "STATUS", x.status, y.status);
    }
    return r;
}

}  // namespace normgen::tb
