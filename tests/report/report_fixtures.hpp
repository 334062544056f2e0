#pragma once
// Hand-made RunReports for the reporters' tests: every verdict, untrusted text
// with markup and quotes, and a rejected shader pair.
#include "outcome/run_report.hpp"

namespace glint::test {

// Shader messages and case warnings come from students: markup, quotes, an
// ampersand, a control character and a byte that is not UTF-8.
inline const std::string kHostile = "<script>alert(\"x\")</script> & 'q' \x01 \xff";

inline RunReport checked_report() {
    RunReport r;
    r.command = "check";
    r.task = "phong";
    r.gl = {"Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)", "OpenGL ES 3.2 Mesa 22.3.6", "surfaceless"};
    ShaderReport s;
    s.vertex = "student.vert";
    s.fragment = "student.frag";
    s.version = "300 es";
    s.glslang_ms = 12.5;
    s.driver_ms = 40.0;
    s.warnings = {"uniform " + kHostile + " is never set"};
    r.shaders.push_back(s);

    CaseOutcome passed;
    passed.name = "phong/sphere-fine";
    passed.description = "a finely tessellated sphere";
    passed.task = Task::phong;
    passed.verdict = Verdict::passed;
    passed.variant = "specular x objectColor";
    passed.metrics.pixels = 16384;
    passed.metrics.max_error = 1.0;
    passed.metrics.rmse = 0.25;
    passed.metrics.passed = true;
    passed.times = {12.5, 40.0, 5.0, 20.0, 3.0, 0.0};

    CaseOutcome failed;
    failed.name = "phong/light-behind";
    failed.description = "light behind the surface";
    failed.task = Task::phong;
    failed.verdict = Verdict::failed;
    failed.variant = "reference";
    failed.closest_variant_rmse = 31.2;
    failed.explaining = {{"light-reversed", "light vector reversed", 0.4, 0.0, "", {}}};
    failed.metrics.pixels = 16384;
    failed.metrics.max_error = 97.0;
    failed.metrics.rmse = 31.2;
    failed.metrics.p99_error = 80.0;
    failed.metrics.failing = 3021;
    failed.metrics.failing_fraction = 3021.0 / 16384.0;
    PixelReport p;
    p.x = 10;
    p.y = 20;
    p.expected = {200, 100, 50};
    p.actual = {0, 0, 0};
    p.error = 200;
    p.coverage = "full";
    failed.metrics.first_failures = {p};
    failed.warnings = {"raw output " + kHostile};
    failed.times = {12.5, 40.0, 6.0, 21.0, 3.5, 50.5};

    CaseOutcome na;
    na.name = "phong/torus-directional";
    na.task = Task::phong;
    na.verdict = Verdict::not_applicable;
    na.reason = "needs lightDirection, which the shader does not use";

    CaseOutcome timed_out;
    timed_out.name = "phong/teapot";
    timed_out.task = Task::phong;
    timed_out.verdict = Verdict::timed_out;
    timed_out.reason = "timed out after 10.0 s";

    CaseOutcome not_run;
    not_run.name = "phong/plane-highlight";
    not_run.task = Task::phong;
    not_run.verdict = Verdict::not_run;
    not_run.reason = "the check stopped at an earlier case";

    CaseOutcome error;
    error.name = "phong/cube-offaxis-close";
    error.task = Task::phong;
    error.verdict = Verdict::error;
    error.reason = "mesh not found";

    r.cases = {passed, failed, na, timed_out, not_run, error};
    Diagnosis d;
    d.name = "light-reversed";
    d.description = "light vector reversed";
    d.rmse = 0.4;
    d.closest_variant_rmse = 31.2;
    r.diagnosis = d;
    r.wall_ms = 1234.0;
    return r;
}

inline RunReport rejected_report() {
    RunReport r;
    r.command = "check";
    r.task = "lambert";
    ShaderReport s;
    s.vertex = "shader.vert";
    s.fragment = "shader.frag";
    s.version = "300 es";
    s.rejected = true;
    s.diagnostics = {{"glslang", "shader.frag", 22, "error", "'" + kHostile + "' : syntax error",
                      "    fragColor = vec4(<oops> && \"x\");", ""}};
    r.shaders.push_back(s);
    r.wall_ms = 80.0;
    return r;
}

// A pair whose sampler nothing binds: no case ran, exit 5.
inline RunReport cannot_check_report() {
    RunReport r = rejected_report();
    r.shaders[0].rejected = false;
    r.shaders[0].diagnostics.clear();
    r.shaders[0].cannot_check = "the shader samples texture diffuseMap, which no --bind gives a texture; "
                                "bind a 1x1 constant texture with --bind diffuseMap=1,1,1";
    return r;
}

}  // namespace glint::test
