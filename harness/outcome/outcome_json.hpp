#pragma once
// The one serialisation of a check's results: the isolated child's events to
// its parent and --json are the same objects (case_to_json, shader_to_json),
// and the parent rebuilds what a child reported before it died from them.
#include <string>

#include <nlohmann/json.hpp>

#include "outcome/run_report.hpp"
#include "util/json_dump.hpp"

namespace glint {

nlohmann::json to_json(const RunReport& report);

// with_shown: the shown image too, base64 (an isolated child's event for a
// parent that compares it in memory; never in --json).
nlohmann::json case_to_json(const CaseOutcome& c, bool with_shown = false);
nlohmann::json shader_to_json(const ShaderReport& s);
// The inverse, for what an isolated child reported before it died (no images).
CaseOutcome case_from_json(const nlohmann::json& j);
ShaderReport shader_from_json(const nlohmann::json& j);
// A shader pair's AST facts and the light uniforms they are read against (ShaderReport's "facts").
nlohmann::json facts_to_json(const ShaderFacts& facts, const LightUniforms& light);
void facts_from_json(const nlohmann::json& j, ShaderFacts& facts, LightUniforms& light);
// The repair search's result; with_sources: the repaired pair's text too (the child's event).
nlohmann::json repair_to_json(const RepairResult& r, bool with_sources);
RepairResult repair_from_json(const nlohmann::json& j);

}  // namespace glint
