#pragma once
// Everything one glint invocation learned, in the form every reporter reads:
// the GL driver, each shader pair with its diagnostics, each case's outcome.
#include <string>
#include <vector>

#include "gl/egl_context.hpp"
#include "diagnose/diagnosis.hpp"
#include "run/case_outcome.hpp"
#include "shader/shader_source.hpp"

namespace glint {

struct ShaderReport {
    std::string vertex, fragment;
    std::string version;
    bool rejected = false;
    std::vector<Diagnostic> diagnostics;  // glslang's and the driver's
    std::vector<std::string> warnings;    // binding
    double glslang_ms = 0.0, driver_ms = 0.0;
};

struct RunReport {
    std::string command;   // "check", "run"
    std::string task;      // for check
    GlInfo gl;
    std::vector<ShaderReport> shaders;
    std::vector<CaseOutcome> cases;
    std::optional<Diagnosis> diagnosis;
    double wall_ms = 0.0;

    size_t count(Verdict v) const;
    bool any_rejected() const;
    int exit_code() const;  // 0 all pass, 1 a case fails, 2 a shader is rejected
    // The rendered-and-compared cases, slowest (total time) first: what accuracy cost what time.
    std::vector<const CaseOutcome*> by_total_time() const;
};

}  // namespace glint
