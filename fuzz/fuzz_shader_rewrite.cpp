// libFuzzer: the token rewriter's promises on any text a student can hand in.
// Precision promotion keeps exactly the input's lines, and promoting twice is
// promoting once; the three.js prelude never crashes and every student line
// maps back (the compiled text is the prelude's lines plus the student's, and
// a line the convention did not touch is the student's line unchanged).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "shader/convention.hpp"
#include "shader/glsl_tokens.hpp"
#include "shader/precision.hpp"
#include "shader/shader_source.hpp"

namespace {

void check(bool ok) {
    if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);

    const std::string once = glint::promote_precision(text);
    check(glint::count_line_ends(once) == glint::count_line_ends(text));
    check(glint::promote_precision(once) == once);
    check(!glint::asks_for_reduced_precision(once));

    const glint::TokenizedSource src = glint::tokenize_glsl(text);
    for (const glint::Token& t : src.tokens) {
        check(t.end() <= text.size() && t.length >= t.spelling.size() && t.line >= 1 && t.column >= 1);
        check(t.spliced || text.compare(t.offset, t.length, t.spelling) == 0);
    }

    const glint::ShaderPair student{{"s.vert", text}, {"s.frag", text}};
    const glint::ShaderPair three = glint::apply_convention(glint::Convention::three, student);
    const glint::LineIndex lines(text);
    // The lines the convention may edit: those of #version and #line directives.
    std::vector<bool> edited(size_t(lines.count()) + 2, false);
    for (const glint::Directive& d : src.directives)
        if (d.name == "version" || d.name == "line")
            for (int l = d.line; l <= lines.line_of(d.end); ++l) edited[size_t(l)] = true;
    for (const glint::ShaderFile* f : {&three.vertex, &three.fragment}) {
        check(f->prelude_lines > 0);
        check(glint::count_line_ends(f->text) == f->prelude_lines + glint::count_line_ends(text));
        const glint::LineIndex compiled(f->text);
        for (int line = 1; line <= lines.count(); ++line) {
            if (!edited[size_t(line)]) check(compiled.line(line + f->prelude_lines) == lines.line(line));
        }
    }
    (void)glint::detect_version(three.fragment.text);
    return 0;
}
