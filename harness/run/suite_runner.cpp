#include "run/suite_runner.hpp"

#include "run/shader_under_test.hpp"
#include "util/stopwatch.hpp"

namespace glint {
namespace {

// One renderer per context for the life of the process, like the context
// itself: its GL objects (framebuffer, uploaded meshes) belong to that context.
GlRenderer& renderer_for(GlApi api) {
    static GlRenderer* renderers[2] = {nullptr, nullptr};
    GlRenderer*& slot = renderers[api == GlApi::gles3 ? 0 : 1];
    if (!slot) slot = new GlRenderer();
    return *slot;
}

}  // namespace

RunReport run_suite(const std::vector<SuiteGroup>& groups, const RunOptions& options) {
    Stopwatch wall;
    RunReport report;
    for (const auto& g : groups) {
        auto shader = prepare_shader(g.shaders, g.binds);
        report.gl = shader->gl;
        ShaderReport sr{g.shaders.vertex.name, g.shaders.fragment.name, shader->validation.version.str(),
                        shader->rejected(), shader->validation.diagnostics, shader->binding.warnings,
                        shader->glslang_ms, shader->driver_ms};
        sr.diagnostics.insert(sr.diagnostics.end(), shader->driver_diagnostics.begin(), shader->driver_diagnostics.end());
        report.shaders.push_back(std::move(sr));
        if (shader->rejected()) continue;
        GlRenderer& renderer = renderer_for(api_for(shader->validation.version));
        for (const CaseFile* c : g.cases) report.cases.push_back(run_case(*shader, *c, renderer, options));
    }
    report.diagnosis = combined_diagnosis(report.cases);
    report.wall_ms = wall.ms();
    return report;
}

}  // namespace glint
