#pragma once
// Facts about a linked shader pair read from glslang's AST, not from its
// image: a varying the fragment stage reads that the vertex stage never
// writes, and which uniforms the fragment colour depends on at all. Both are
// conservative: every doubt (an l-value glint cannot follow, an interface
// block, a tree too big or too deep) answers "unknown", never a fact, because
// a fact becomes the check's diagnosis and a wrong one is worse than none.
#include <string>
#include <vector>

#include "shader/shader_source.hpp"

namespace glslang {
class TIntermediate;
}

namespace glint {

struct UnwrittenVarying {
    std::string name;
    int line = 0;  // the vertex shader's declaration, in the student's lines; 0 when unknown
};

struct ShaderFacts {
    // The analysis ran to its end on both stages with nothing it could not follow.
    bool analysed = false;
    // Vertex outputs (user varyings) that a function reachable from the
    // fragment shader's main() reads, that the fragment output may depend on,
    // and that the vertex shader never uses as
    // an l-value anywhere (no assignment, ++/--, function argument, out
    // parameter of a built-in): the fragment stage reads an undefined value.
    std::vector<UnwrittenVarying> unwritten_varyings;
    // The fragment shader assigns its output (a user `out`, gl_FragColor or gl_FragData).
    bool output_written = false;
    // Every uniform (of either stage, through varyings) the fragment output may
    // depend on: data flow from assignments, calls, loop and branch conditions,
    // conditional returns and discards, over-approximated. A uniform not listed
    // here certainly does not reach the output.
    std::vector<std::string> output_uniforms;
    // Every uniform the pair declares, active or not (reflection lists only the active ones).
    std::vector<std::string> declared_uniforms;

    bool output_depends_on(const std::string& uniform) const;
};

// `vertex_file`: the vertex stage's text as glslang saw it, for declaration
// lines (glslang's linkage nodes carry none), counted after any prelude.
ShaderFacts analyse_shader_facts(const glslang::TIntermediate& vertex, const glslang::TIntermediate& fragment,
                                 const ShaderFile& vertex_file);

}  // namespace glint
