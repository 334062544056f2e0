#pragma once
// JSON text that never throws on a student's bytes: invalid UTF-8 (a Latin-1
// byte in a shader, quoted in a diagnostic) is replaced, not an exception.
#include <string>

#include <nlohmann/json.hpp>

namespace glint {

std::string dump_json(const nlohmann::json& j, int indent = -1);

}  // namespace glint
