// Compile-error hints (shader/compile_hints.cpp): "line N may be missing a
// ';'" where glslang blames the next line's first token, and "the files look
// swapped" for a fragment shader given as the vertex shader and the other way
// round. Each positive has its negative: a hint that is wrong misleads a student.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "shader/compile_hints.hpp"
#include "shader/glslang_validator.hpp"

namespace glint {
namespace {

const std::string kVert = "#version 300 es\nin vec3 aPosition;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }\n";

std::vector<Diagnostic> fragment_errors(const std::string& frag) {
    const ValidationResult r = validate_with_glslang({{"shader.vert", kVert}, {"shader.frag", frag}});
    EXPECT_FALSE(r.ok);
    std::vector<Diagnostic> out;
    for (const auto& d : r.diagnostics)
        if (d.severity == "error" && d.file == "shader.frag") out.push_back(d);
    return out;
}

TEST(CompileHints, MissingSemicolonNamesTheLineBefore) {
    const auto errors = fragment_errors(
        "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n    float a = 1.0\n    c = vec4(a);\n}\n");
    ASSERT_FALSE(errors.empty());
    EXPECT_EQ(errors[0].line, 6);
    EXPECT_EQ(errors[0].hint, "line 5 may be missing a ';'");
    EXPECT_NE(errors[0].format().find("\n    hint: line 5 may be missing a ';'"), std::string::npos);
}

TEST(CompileHints, BlankLinesAndCommentsAreSkipped) {
    const auto errors = fragment_errors(
        "#version 300 es\nprecision highp float;\nuniform float k  // the ; is gone\n\n// a comment\nout vec4 c;\n"
        "void main() { c = vec4(k); }\n");
    ASSERT_FALSE(errors.empty());
    EXPECT_EQ(errors[0].line, 6);
    EXPECT_EQ(errors[0].hint, "line 3 may be missing a ';'");
}

TEST(CompileHints, NoHintWhenTheLineBeforeEndsAStatement) {
    // The error's token is first on its line, but the line before ends in ';'.
    const auto after_semicolon = fragment_errors(
        "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n    float a = 1.0;\n    ) c = vec4(a);\n}\n");
    ASSERT_FALSE(after_semicolon.empty());
    for (const auto& d : after_semicolon) EXPECT_EQ(d.hint, "") << d.format();
    // The line before lacks a ';', but the error is in the middle of the next
    // line: a ';' put at the end of the line before does not move it.
    const auto mid_after_paren = fragment_errors("#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n"
                                                 "    float a = 1.0;\n    if (a > 0.0)\n    a = 2.0 c = vec4(a);\n}\n");
    ASSERT_FALSE(mid_after_paren.empty());
    for (const auto& d : mid_after_paren) EXPECT_EQ(d.hint, "") << d.format();
    // The error's token is not first on its line: the ';' missing is on that line.
    const auto mid_line = fragment_errors(
        "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n    float a = 1.0 c = vec4(a);\n}\n");
    ASSERT_FALSE(mid_line.empty());
    for (const auto& d : mid_line) EXPECT_EQ(d.hint, "") << d.format();
    // Not a syntax error at all.
    const auto undeclared = fragment_errors("#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() {\n"
                                            "    c = vec4(1.0)\n    + vec4(missing);\n}\n");
    ASSERT_FALSE(undeclared.empty());
    for (const auto& d : undeclared) EXPECT_EQ(d.hint, "") << d.format();
}

TEST(CompileHints, PreludeLinesAreNotTheStudents) {
    // A convention's two prelude lines: glslang's line 7 is the student's line 5.
    ShaderFile file{"s.frag", "// prelude 1\n// prelude 2\nvoid main() {\n  float a = 1.0\n  a = 2.0;\n}\n", 2};
    std::vector<Diagnostic> d{{"glslang", "s.frag", 3, "error", "syntax error, unexpected IDENTIFIER", "", ""}};
    std::string reparsed;
    add_missing_semicolon_hints(d, file, [&](const std::string& text) {
        reparsed = text;
        return 0;
    });
    EXPECT_EQ(d[0].hint, "line 2 may be missing a ';'");
    EXPECT_EQ(reparsed, "// prelude 1\n// prelude 2\nvoid main() {\n  float a = 1.0;\n  a = 2.0;\n}\n");
    // The ';' put there does not move the error: no hint.
    std::vector<Diagnostic> same{{"glslang", "s.frag", 3, "error", "syntax error, unexpected IDENTIFIER", "", ""}};
    add_missing_semicolon_hints(same, file, [](const std::string&) { return 5; });
    EXPECT_EQ(same[0].hint, "");
    // With #line the reported numbers are not places in the text: no hint.
    ShaderFile renumbered{"s.frag", "#line 10\nvoid main() {\n  float a = 1.0\n  a = 2.0;\n}\n", 0};
    std::vector<Diagnostic> r{{"glslang", "s.frag", 4, "error", "a: syntax error, unexpected IDENTIFIER", "", ""}};
    add_missing_semicolon_hints(r, renumbered, [](const std::string&) { return 0; });
    EXPECT_EQ(r[0].hint, "");
}

const std::string kFragment300 = "#version 300 es\nprecision highp float;\nin vec3 n;\nout vec4 fragColor;\n"
                                 "void main() { fragColor = vec4(n, 1.0); }\n";
const std::string kVertex300 = "#version 300 es\nin vec3 vertexPosition;\nout vec3 n;\n"
                               "void main() { n = vertexPosition; gl_Position = vec4(vertexPosition, 1.0); }\n";

TEST(CompileHints, SwappedFilesAreSaidOnce) {
    const ValidationResult r = validate_with_glslang({{"a/shader.vert", kFragment300}, {"a/shader.frag", kVertex300}});
    ASSERT_FALSE(r.ok);
    int hints = 0;
    for (const auto& d : r.diagnostics)
        if (!d.hint.empty()) {
            ++hints;
            EXPECT_EQ(d.hint, "the files look swapped: a/shader.vert looks like a fragment shader and a/shader.frag "
                              "like a vertex shader");
        }
    EXPECT_EQ(hints, 1);
}

TEST(CompileHints, ARightPairOrOneWrongFileIsNotSwapped) {
    EXPECT_TRUE(validate_with_glslang({{"shader.vert", kVertex300}, {"shader.frag", kFragment300}}).ok);
    // Both files fragment shaders: the vertex one is wrong, but nothing is swapped.
    const ValidationResult both = validate_with_glslang({{"shader.vert", kFragment300}, {"shader.frag", kFragment300}});
    for (const auto& d : both.diagnostics) EXPECT_EQ(d.hint.find("swapped"), std::string::npos) << d.format();
    // A vertex shader may have `out vec4` and a precision statement, and a
    // fragment shader an input named `position`.
    EXPECT_FALSE(looks_like_fragment_shader({"v", "#version 300 es\nprecision highp float;\nin vec3 p;\nout vec4 c;\n"
                                                  "void main() { c = vec4(p, 1.0); gl_Position = c; }\n"}));
    EXPECT_FALSE(looks_like_vertex_shader({"f", kFragment300}));
    EXPECT_TRUE(looks_like_vertex_shader({"f", "attribute vec3 p;\nvoid main() {}\n"}));
    EXPECT_TRUE(looks_like_fragment_shader({"v", "void main() { gl_FragColor = vec4(1.0); }\n"}));
    // Words in comments are no evidence.
    EXPECT_FALSE(looks_like_fragment_shader({"v", "// gl_FragColor\nvoid main() { gl_Position = vec4(1.0); }\n"}));
}

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(CompileHints, NoBundledOrValidCorpusPairLooksSwapped) {
    namespace fs = std::filesystem;
    const fs::path root = GLINT_SOURCE_DIR;
    int pairs = 0;
    const auto check = [&](const fs::path& vert, const fs::path& frag) {
        const ShaderFile v{vert.string(), read(vert)}, f{frag.string(), read(frag)};
        EXPECT_FALSE(looks_like_fragment_shader(v) && looks_like_vertex_shader(f)) << vert;
        EXPECT_FALSE(looks_like_vertex_shader(f) && !looks_like_vertex_shader(v) && looks_like_fragment_shader(v)) << vert;
        ++pairs;
    };
    for (const auto& e : fs::directory_iterator(root / "shaders"))
        if (e.path().extension() == ".vert") check(e.path(), fs::path(e.path()).replace_extension(".frag"));
    for (const auto& task : fs::directory_iterator(root / "tests/corpus"))
        if (fs::exists(task.path() / "valid"))
            for (const auto& e : fs::directory_iterator(task.path() / "valid"))
                check(e.path() / "shader.vert", e.path() / "shader.frag");
    EXPECT_GT(pairs, 100);
}

}  // namespace
}  // namespace glint
