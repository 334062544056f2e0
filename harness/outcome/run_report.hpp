#pragma once
// Everything one glint invocation learned, in the form every reporter reads:
// the GL driver, each shader pair with its diagnostics, each case's outcome.
#include <string>
#include <vector>

#include "diagnose/diagnosis.hpp"
#include "diagnose/shader_fact_diagnosis.hpp"
#include "gl/egl_context.hpp"
#include "outcome/case_outcome.hpp"
#include "outcome/exit_code.hpp"
#include "outcome/repair_result.hpp"
#include "shader/shader_source.hpp"

namespace glint {

struct ShaderReport {
    std::string vertex, fragment;
    std::string version;
    bool rejected = false;
    std::vector<Diagnostic> diagnostics;  // glslang's and the driver's
    std::vector<std::string> warnings;    // binding
    double glslang_ms = 0.0, driver_ms = 0.0;
    // Why the pair could not be judged (an unbound sampler); no case runs. "" when it could.
    std::string cannot_check;
    bool asks_reduced_precision = false;  // mediump or lowp anywhere: the check runs it at 16 bits too
    std::string rejected_as_written;      // the driver's error for the as-written pair, when it rejects only that
    ShaderFacts facts;                    // from glslang's AST (shader/shader_facts.hpp), when it accepts the pair
    LightUniforms light;                  // the declared uniforms that carry the light, as bound
};

// The 16-bit run of every case, summed up (shaders that ask for mediump or lowp).
struct SixteenBitSummary {
    size_t cases = 0;
    size_t would_fail = 0;
    double worst_lsb = 0.0;
    std::string worst_case;
    std::string rejected;  // the driver rejects the pair as written: no case ran so
    size_t missing = 0;    // compared cases the 16-bit pass did not reach (its time ran out)
};

struct RunReport {
    std::string command;   // "check", "run"
    std::string task;      // for check
    GlInfo gl;
    std::vector<ShaderReport> shaders;
    std::vector<CaseOutcome> cases;
    std::optional<Diagnosis> diagnosis;
    // The repair search on a failing pair (nullopt: it did not run: a passing
    // pair, --no-fix, or a verdict other than FAIL).
    std::optional<RepairResult> repair;
    double wall_ms = 0.0;

    size_t count(Verdict v) const;
    bool any_rejected() const;
    bool any_cannot_check() const;
    // No shader pair was rejected or beyond checking: its cases ran.
    bool ran_cases() const { return !any_rejected() && !any_cannot_check(); }
    // pass, fail, rejected, or cannot_check (an unbound sampler)
    ExitCode exit_code() const;
    // The rendered-and-compared cases, slowest (total time) first: what accuracy cost what time.
    std::vector<const CaseOutcome*> by_total_time() const;
    std::optional<SixteenBitSummary> sixteen_bit() const;  // nullopt: no shader asks for mediump or lowp
};

// "PASS", "FAIL", "SHADER REJECTED" or "CANNOT CHECK", as the text report's closing line says.
std::string_view run_verdict_word(const RunReport& r);

// "cannot check: <why>" for a pair no case could judge (an unbound sampler); "" otherwise.
std::string cannot_check_text(const RunReport& r);

// The 16-bit note of a shader that asks for mediump or lowp, one line: "at 16
// bits (mediump as phones run it): 17 of 25 cases would fail, worst 37 LSB in
// phong/stiff/light-far-away"; "" when the shader asks for neither.
std::string sixteen_bit_text(const RunReport& r);

}  // namespace glint
