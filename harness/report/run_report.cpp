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

bool RunReport::any_cannot_check() const {
    return std::any_of(shaders.begin(), shaders.end(), [](const auto& s) { return !s.cannot_check.empty(); });
}

std::optional<SixteenBitSummary> RunReport::sixteen_bit() const {
    if (std::none_of(shaders.begin(), shaders.end(), [](const auto& s) { return s.asks_reduced_precision; }))
        return std::nullopt;
    SixteenBitSummary out;
    for (const auto& s : shaders)
        if (!s.rejected_as_written.empty()) out.rejected = s.rejected_as_written;
    for (const auto& c : cases) {
        if (!c.at_16_bits) {
            out.missing += c.verdict == Verdict::passed || c.verdict == Verdict::failed;
            continue;
        }
        ++out.cases;
        if (!c.at_16_bits->passed) ++out.would_fail;
        if (out.worst_case.empty() || c.at_16_bits->max_error > out.worst_lsb) {
            out.worst_lsb = c.at_16_bits->max_error;
            out.worst_case = c.name;
        }
    }
    return out;
}

int RunReport::exit_code() const {
    if (any_rejected()) return 2;
    if (any_cannot_check()) return kExitCannotCheck;
    for (const auto& c : cases)
        if (is_failure(c.verdict)) return 1;
    return 0;
}

}  // namespace glint
