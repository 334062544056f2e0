#include "run/isolated_validation.hpp"

#include "gl/egl_context.hpp"
#include "gl/gl_program.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "outcome/outcome_json.hpp"
#include "util/json_dump.hpp"

namespace glint {

namespace {

nlohmann::json variables_json(const std::vector<ReflectedVariable>& vars) {
    nlohmann::json a = nlohmann::json::array();
    // The type as its enumerator: parent and child are one binary (a fork).
    for (const auto& v : vars)
        a.push_back({{"name", v.name}, {"type", int(v.type)}, {"gl_type", v.gl_type}, {"array_size", v.array_size}});
    return a;
}

std::vector<ReflectedVariable> variables_from_json(const nlohmann::json& a) {
    std::vector<ReflectedVariable> out;
    for (const auto& v : a)
        out.push_back({v.value("name", ""), GlslType(v.value("type", int(GlslType::unknown))), v.value("gl_type", 0),
                       v.value("array_size", 1)});
    return out;
}

}  // namespace

nlohmann::json validation_to_json(const ValidationResult& v) {
    nlohmann::json diags = nlohmann::json::array();
    for (const auto& d : v.diagnostics)
        diags.push_back({{"origin", d.origin}, {"file", d.file}, {"line", d.line}, {"severity", d.severity},
                         {"message", d.message}, {"quoted", d.quoted}, {"hint", d.hint}});
    return {{"ok", v.ok},
            {"version", {{"number", v.version.number}, {"es", v.version.es}}},
            {"diagnostics", diags},
            {"uniforms", variables_json(v.reflection.uniforms)},
            {"attributes", variables_json(v.reflection.attributes)},
            {"facts", facts_to_json(v.facts, {})}};
}

ValidationResult validation_from_json(const nlohmann::json& j) {
    ValidationResult v;
    v.ok = j.value("ok", false);
    if (j.contains("version")) {
        v.version.number = j["version"].value("number", 100);
        v.version.es = j["version"].value("es", true);
    }
    for (const auto& d : j.value("diagnostics", nlohmann::json::array()))
        v.diagnostics.push_back({d.value("origin", ""), d.value("file", ""), d.value("line", 0), d.value("severity", ""),
                                 d.value("message", ""), d.value("quoted", ""), d.value("hint", "")});
    v.reflection.uniforms = variables_from_json(j.value("uniforms", nlohmann::json::array()));
    v.reflection.attributes = variables_from_json(j.value("attributes", nlohmann::json::array()));
    LightUniforms unused;
    if (j.contains("facts")) facts_from_json(j["facts"], v.facts, unused);
    return v;
}

IsolatedValidation validate_isolated(const ShaderPair& shaders, const IsolationLimits& limits, bool with_driver) {
    IsolatedValidation out;
    out.child = run_isolated(
        [&](int fd) {
            const ValidationResult v = validate_with_glslang(shaders);
            send_progress(fd, dump_json(nlohmann::json{{"event", "validation"}, {"validation", validation_to_json(v)}}));
            if (!with_driver || !v.ok) return 0;
            GlContext::acquire(api_for(v.version));
            const GlProgram program(shaders);
            std::vector<std::string> diagnostics;
            for (const auto& d : program.diagnostics()) diagnostics.push_back(d.format());
            send_progress(fd, dump_json(nlohmann::json{{"event", "driver"},
                                                       {"ok", program.ok()},
                                                       {"diagnostics", diagnostics},
                                                       {"attributes", program.ok() ? program.active_attributes()
                                                                                   : std::vector<std::string>{}}}));
            return 0;
        },
        limits);
    std::string child_error;
    for (const auto& line : out.child.lines) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded()) continue;
        const std::string event = j.value("event", "");
        if (event == "validation" && j.contains("validation")) out.result = validation_from_json(j["validation"]);
        if (event == "driver") {
            out.driver_ok = j.value("ok", false);
            out.driver_diagnostics = j.value("diagnostics", std::vector<std::string>{});
            out.active_attributes = j.value("attributes", std::vector<std::string>{});
        }
        if (event == "error") child_error = j.value("message", "");
    }
    if (out.result && out.child.kind == ChildOutcome::Kind::exited) return out;
    out.result.reset();
    const ChildOutcome& c = out.child;
    // A bad_alloc under RLIMIT_AS is caught and said; an allocation the kernel
    // refuses outside C++ (or the limit hit in a thread) ends as SIGSEGV/SIGABRT.
    if (c.kind == ChildOutcome::Kind::timed_out)
        out.failure = fmt::format("glslang did not finish within --timeout ({}); a macro that expands without bound?",
                                  c.wall_backstop ? c.describe() : fmt::format("{:g} s of CPU time", limits.timeout_s));
    else if (c.exit_code == 71 || child_error.find("out of memory") != std::string::npos)
        out.failure = fmt::format("glslang ran out of memory (--memory-limit {} MiB); a macro that expands without bound?",
                                  limits.address_space_bytes >> 20);
    else
        out.failure = fmt::format("glslang {}{}", c.describe(), child_error.empty() ? "" : ": " + child_error);
    return out;
}

}  // namespace glint
