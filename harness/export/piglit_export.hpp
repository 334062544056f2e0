#pragma once
// A case as a piglit shader_test: the shader pair, the case's mesh as [vertex
// data], the uniforms glint uploads for it (evaluate_uniforms, not a second
// computation), ShaderLabWeb's render state, and probes at a sample of fully
// covered, well-conditioned pixels with the CPU reference's values and glint's
// tolerance. piglit's shader_runner then checks the GL path independently of
// glint's own renderer and comparison.
#include <optional>
#include <string>
#include <vector>

#include "case/case_file.hpp"
#include "scene/binding.hpp"
#include "scene/scene.hpp"
#include "shader/shader_source.hpp"

namespace glint {

struct PiglitExportOptions {
    int max_probes = 48;           // probes per file, spread over the image
    double max_spread_lsb = 1.0;   // a pixel whose fp32 spread exceeds this is not probed
    // The attributes the driver kept (GlProgram::active_attributes): shader_runner
    // fails a [vertex data] column the program has no location for. Unset: every bound one.
    std::optional<std::vector<std::string>> active_attributes;
};

struct PiglitTest {
    std::string text;      // the .shader_test file
    size_t probes = 0;     // 0: no pixel qualified (nothing covered); the file then only draws
};

// `binding` is the pair's resolved binding (resolve_binding on glslang's
// reflection); `scene` the case's scene with its mesh built.
// A shader's text as a shader_runner section holds it: no line of it may
// start with '[', which would open a section of the shader's making (a
// `#define X \` continuation puts "[require]" there legally). One space
// before such a '[' changes no token and no line.
std::string shader_runner_section_text(const std::string& shader);

PiglitTest piglit_shader_test(const ShaderPair& shaders, const GlslVersion& version, const Binding& binding,
                              const CaseFile& c, const Scene& scene, const PiglitExportOptions& options = {});

}  // namespace glint
