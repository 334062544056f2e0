#include "report/run_report.hpp"

#include <algorithm>

namespace glint {

size_t RunReport::count(Verdict v) const {
    return size_t(std::count_if(cases.begin(), cases.end(), [&](const auto& c) { return c.verdict == v; }));
}

bool RunReport::any_rejected() const {
    return std::any_of(shaders.begin(), shaders.end(), [](const auto& s) { return s.rejected; });
}

std::vector<const CaseOutcome*> RunReport::by_total_time() const {
    std::vector<const CaseOutcome*> rows;
    for (const auto& c : cases)
        if (c.verdict == Verdict::passed || c.verdict == Verdict::failed) rows.push_back(&c);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const CaseOutcome* a, const CaseOutcome* b) { return a->times.total_ms() > b->times.total_ms(); });
    return rows;
}

int RunReport::exit_code() const {
    if (any_rejected()) return 2;
    for (const auto& c : cases)
        if (is_failure(c.verdict)) return 1;
    return 0;
}

}  // namespace glint
