#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "report/run_report.hpp"

namespace glint {

nlohmann::json to_json(const RunReport& report);

// Serialises with invalid UTF-8 (a Latin-1 byte in a student's shader) replaced,
// instead of nlohmann's exception.
std::string dump_json(const nlohmann::json& j, int indent = -1);
nlohmann::json case_to_json(const CaseOutcome& c);
nlohmann::json shader_to_json(const ShaderReport& s);
// The inverse, for what an isolated child reported before it died (no images).
CaseOutcome case_from_json(const nlohmann::json& j);
ShaderReport shader_from_json(const nlohmann::json& j);

}  // namespace glint
