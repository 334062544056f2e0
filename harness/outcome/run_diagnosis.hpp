#pragma once
// The check's one diagnosis. A fact from the shader's own text that explains
// a failure (a varying never written, an output no light reaches) is it,
// ahead of any guess from the failing images; a check with no failing case
// gets none, whatever its text says.
#include <optional>

#include "diagnose/diagnosis.hpp"
#include "outcome/run_report.hpp"

namespace glint {

std::optional<Diagnosis> run_diagnosis(const RunReport& report);

}  // namespace glint
