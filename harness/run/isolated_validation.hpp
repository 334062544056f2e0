#pragma once
// glslang on a student's text, in a child under the check's limits. glslang is
// as exposed to a hostile shader as the driver: a 1.2 KB macro bomb
// (`#define B A A A ...`, nested) grows its preprocessor to gigabytes and runs
// for minutes. The check's child runs it under --timeout and --memory-limit;
// the verbs that need glslang's answer in the parent (export --piglit, the
// browser cross-check) get it from here, serialised over the child's pipe,
// never by running glslang themselves.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "isolate/supervisor.hpp"
#include "shader/glslang_validator.hpp"

namespace glint {

struct IsolatedValidation {
    std::optional<ValidationResult> result;  // glslang's answer; nullopt when it did not give one
    // Why not, in words for the user: "glslang did not finish within --timeout
    // (10 s of CPU time)", "glslang ran out of memory
    // (--memory-limit 8192 MiB)", "glslang crashed (signal 11, SIGSEGV)".
    std::string failure;
    ChildOutcome child;
    // with_driver: the pair compiled and linked on the driver too, in the same
    // child (a driver crash or hang is the child's, never the parent's).
    bool driver_ok = false;
    std::vector<std::string> driver_diagnostics;  // formatted, as Diagnostic::format() gives them
    std::vector<std::string> active_attributes;   // the attributes the driver kept
};

IsolatedValidation validate_isolated(const ShaderPair& shaders, const IsolationLimits& limits, bool with_driver = false);

nlohmann::json validation_to_json(const ValidationResult& v);
ValidationResult validation_from_json(const nlohmann::json& j);

}  // namespace glint
