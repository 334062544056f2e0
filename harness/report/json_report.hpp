#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "report/run_report.hpp"

namespace glint {

nlohmann::json to_json(const RunReport& report);
nlohmann::json case_to_json(const CaseOutcome& c);
nlohmann::json shader_to_json(const ShaderReport& s);
// The inverse, for what an isolated child reported before it died (no images).
CaseOutcome case_from_json(const nlohmann::json& j);
ShaderReport shader_from_json(const nlohmann::json& j);

}  // namespace glint
