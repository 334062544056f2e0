#pragma once
// The check's one diagnosis. A fact from the shader's own text that explains
// a failure (a varying never written, an output no light reaches) is it,
// ahead of any guess from the failing images; a check with no failing case
// gets none, whatever its text says.
#include <optional>
#include <span>
#include <vector>

#include "diagnose/diagnosis.hpp"
#include "outcome/run_report.hpp"

namespace glint {

std::optional<Diagnosis> run_diagnosis(const RunReport& report);
// The same, of some shaders and their cases: one group's, in the child that
// judged it, where the repair search orders its edits by it (issue 20).
std::optional<Diagnosis> run_diagnosis(std::span<const ShaderReport> shaders, const std::vector<CaseOutcome>& cases);

}  // namespace glint
