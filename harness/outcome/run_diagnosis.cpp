#include "outcome/run_diagnosis.hpp"

#include <algorithm>

#include "diagnose/shader_fact_diagnosis.hpp"

namespace glint {

std::optional<Diagnosis> run_diagnosis(const RunReport& report) {
    const std::vector<CaseEvidence> evidence = evidence_of(report.cases);
    const bool fails = std::any_of(evidence.begin(), evidence.end(), [](const CaseEvidence& c) { return c.failed; });
    if (fails)
        for (const ShaderReport& s : report.shaders)
            if (!s.rejected)
                if (auto d = shader_fact_diagnosis(s.facts, s.light, s.vertex)) return d;
    return combined_diagnosis(evidence);
}

}  // namespace glint
