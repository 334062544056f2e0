#pragma once
// The driver's own compile and link of a shader pair. Its verdict counts as much
// as glslang's: the two disagree sometimes (ES link rules glslang does not check).
#include <string>
#include <vector>

#include "gl/egl_context.hpp"
#include "shader/shader_source.hpp"

namespace glint {

class GlProgram {
public:
    // Compiles and links on the current context; check ok() and diagnostics().
    explicit GlProgram(const ShaderPair& shaders);
    ~GlProgram();
    GlProgram(const GlProgram&) = delete;
    GlProgram& operator=(const GlProgram&) = delete;

    bool ok() const { return program_ != 0 && linked_; }
    unsigned id() const { return program_; }
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    // The vertex inputs the linked program kept (glGetActiveAttrib): the
    // driver drops one that only feeds a varying no stage reads, which
    // glslang's reflection still lists.
    std::vector<std::string> active_attributes() const;

private:
    unsigned program_ = 0;
    bool linked_ = false;
    std::vector<Diagnostic> diagnostics_;
};

GlApi api_for(const GlslVersion& version);

}  // namespace glint
