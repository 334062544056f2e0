#include "outcome/case_outcome.hpp"

#include <algorithm>

namespace glint {

CaseEvidence evidence_of(const CaseOutcome& c) {
    return {c.verdict == Verdict::failed && c.reference_drift.value_or(0) == 0,
            c.closest_variant_failing_fraction * double(c.metrics.pixels), c.closest_variant_rmse, c.explaining, c.fit,
            double(c.raw.alpha_not_one) / double(std::max<size_t>(1, c.metrics.full + c.metrics.partial)),
            c.unpredicting};
}

std::vector<CaseEvidence> evidence_of(const std::vector<CaseOutcome>& cases) {
    std::vector<CaseEvidence> out;
    out.reserve(cases.size());
    for (const auto& c : cases) out.push_back(evidence_of(c));
    return out;
}

}  // namespace glint
