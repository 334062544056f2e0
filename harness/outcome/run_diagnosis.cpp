#include "outcome/run_diagnosis.hpp"

#include <algorithm>

#include "diagnose/shader_fact_diagnosis.hpp"

namespace glint {

std::optional<Diagnosis> run_diagnosis(const RunReport& report) { return run_diagnosis(report.shaders, report.cases); }

std::optional<Diagnosis> run_diagnosis(std::span<const ShaderReport> shaders, const std::vector<CaseOutcome>& cases) {
    const std::vector<CaseEvidence> evidence = evidence_of(cases);
    const bool fails = std::any_of(evidence.begin(), evidence.end(), [](const CaseEvidence& c) { return c.failed; });
    if (fails)
        for (const ShaderReport& s : shaders)
            if (!s.rejected)
                if (auto d = shader_fact_diagnosis(s.facts, s.light, s.vertex)) return d;
    return combined_diagnosis(evidence);
}

}  // namespace glint
