// The lexer against glslang's own preprocessor, and the rewriter's promise:
// token edits that keep every line on its number.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <gtest/gtest.h>

#include "shader/glsl_tokens.hpp"
#include "shader/source_rewriter.hpp"

namespace glint {
namespace {

struct Spelled {
    std::string spelling;
    int line;
    bool operator==(const Spelled&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Spelled& s) { return os << s.line << ":" << s.spelling; }

// What glslang's preprocessor outputs for `text` (it keeps #version,
// #extension, #line and #pragma and puts each token on its source line).
std::string glslang_preprocess(const std::string& text) {
    static const bool initialised = glslang::InitializeProcess();
    EXPECT_TRUE(initialised);
    glslang::TShader shader(EShLangFragment);
    const char* s = text.c_str();
    const int n = int(text.size());
    shader.setStringsWithLengths(&s, &n, 1);
    std::string out;
    glslang::TShader::ForbidIncluder includer;
    EXPECT_TRUE(shader.preprocess(GetDefaultResources(), 100, EEsProfile, false, false, EShMsgDefault, &out, includer))
        << shader.getInfoLog();
    return out;
}

// The tokens a compiler's parser gets: those of the directives the
// preprocessor consumes (#define, #if, ...) are left out.
std::vector<Spelled> parser_tokens(const std::string& text, bool with_lines) {
    const TokenizedSource src = tokenize_glsl(text);
    std::vector<Spelled> out;
    for (const Token& t : src.tokens) {
        if (const Directive* d = src.directive_of(t)) {
            const std::string_view n = d->name;
            if (n != "version" && n != "extension" && n != "pragma" && n != "line") continue;
        }
        out.push_back({std::string(t.spelling), with_lines ? t.line : 0});
    }
    return out;
}

void expect_same_as_glslang(const std::string& text, bool with_lines = true) {
    // glslang's output has no comments, continuations or CRs: any lexer
    // splits it the same way, so the lexer's split of it is the reference.
    const std::string pre = glslang_preprocess(text);
    EXPECT_EQ(parser_tokens(text, with_lines), parser_tokens(pre, with_lines)) << "glslang: " << pre;
    EXPECT_FALSE(parser_tokens(text, false).empty());
}

TEST(GlslTokens, MatchGlslangOnContinuations) {
    expect_same_as_glslang("#version 300 es\nprecision medi\\\nump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    expect_same_as_glslang("#version 300 es\nprecision highp float; out vec4 c;\nvoid ma\\\r\nin() { c = vec4(1\\\n.5); }\n");
}

TEST(GlslTokens, MatchGlslangOnCommentsWithContinuations) {
    expect_same_as_glslang("#version 300 es\n// a comment \\\nprecision mediump float;\nprecision highp float;\n"
                           "out vec4 c; /* b \\\n */ void main() { c = vec4(1.0); }\n");
    expect_same_as_glslang("#version 300 es\nprecision highp float; // \\\n/*\nout vec4 c;\n"
                           "void main() { c = vec4(1.0); } /* * / */ // */\n");
}

TEST(GlslTokens, MatchGlslangOnCrlf) {
    expect_same_as_glslang("#version 300 es\r\nprecision mediump float;\r\n// x\r\nout vec4 c;\r\n"
                           "void main() {\r\n c = vec4(1.0) * 2.0e-1;\r\n}\r\n");
}

TEST(GlslTokens, MatchGlslangOnCrOnlyTokens) {
    // glslang ends comments and directives at a lone CR but numbers its lines
    // by LF only (a CR-only file is all line 1 to it); Mesa and the GLSL ES
    // spec count the CR. The tokens agree; the lines are checked below.
    // (The #version line ends in LF: glslang echoes a directive without
    // separating it from a token after a CR.)
    const std::string text = "#version 300 es\n// mediump\r#define X mediump\rprecision mediump float;\rout vec4 c;"
                             "\rvoid main() { c = vec4(1.0); }\r";
    expect_same_as_glslang(text, false);
    const TokenizedSource src = tokenize_glsl(text);
    ASSERT_GE(src.tokens.size(), 9u);
    EXPECT_EQ(src.tokens[4].spelling, "#");
    EXPECT_EQ(src.tokens[4].line, 3);
    EXPECT_EQ(src.tokens[8].spelling, "precision");
    EXPECT_EQ(src.tokens[8].directive, -1);
    EXPECT_EQ(src.tokens[8].line, 4);
}

TEST(GlslTokens, MatchGlslangOnDirectives) {
    expect_same_as_glslang("#version 300 es\n#extension GL_OES_standard_derivatives : enable\n"
                           "  #  pragma optimize(off)\n#define X 1\n#if X\nprecision highp float;\n#endif\n"
                           "out vec4 c; void main() { c = vec4(0.5, .25, 1e2, 0x1F); c.x += 1.0; c.y *= -c.z; }\n");
    // Directive lines after #line: glslang numbers them logically, so only the tokens.
    expect_same_as_glslang("#version 300 es\nprecision highp float;\n#line 20\nout vec4 c; void main() { c = vec4(1.0); }\n", false);
}

TEST(GlslTokens, SpansPointIntoTheOriginal) {
    const std::string text = "a medi\\\r\nump\r\n  b\rc";
    const TokenizedSource src = tokenize_glsl(text);
    ASSERT_EQ(src.tokens.size(), 4u);
    const Token& m = src.tokens[1];
    EXPECT_EQ(m.spelling, "mediump");
    EXPECT_TRUE(m.spliced);
    EXPECT_EQ(text.substr(m.offset, m.length), "medi\\\r\nump");
    EXPECT_EQ(m.line, 1);
    EXPECT_EQ(m.column, 3);
    EXPECT_FALSE(src.tokens[0].spliced);
    EXPECT_EQ(src.tokens[2].line, 3);
    EXPECT_EQ(src.tokens[2].column, 3);
    EXPECT_EQ(src.tokens[3].line, 4);
}

TEST(GlslTokens, DirectivesRunToTheEndOfTheirSplicedLine) {
    const std::string text = "x # not\n  #define A \\\n  mediump /* \n */ b\nc\n#\n";
    const TokenizedSource src = tokenize_glsl(text);
    ASSERT_EQ(src.directives.size(), 2u);  // a '#' after a token starts none
    const Directive& d = src.directives[0];
    EXPECT_EQ(d.name, "define");
    EXPECT_EQ(d.line, 2);
    EXPECT_EQ(text.substr(d.offset, d.end - d.offset), "#define A \\\n  mediump /* \n */ b");
    EXPECT_EQ(d.end_token - d.first_token, 5u);  // # define A mediump b
    EXPECT_EQ(src.tokens[d.end_token].spelling, "c");
    EXPECT_EQ(src.tokens[d.end_token].directive, -1);
    EXPECT_EQ(src.directives[1].name, "");
    EXPECT_EQ(src.tokens[1].directive, -1);  // the '#' in "x # not"
}

TEST(GlslTokens, LongInputsAreLinearAndFlat) {
    // std::regex overflowed its stack on a 30,000-character directive.
    std::string text = "#version 300 es " + std::string(200000, 'x') + "\n";
    for (int i = 0; i < 100000; ++i) text += "/* c */ a\\\nb // d\r";
    const TokenizedSource src = tokenize_glsl(text);
    EXPECT_EQ(src.tokens.size(), 5u + 100000u);
    EXPECT_EQ(src.tokens.back().spelling, "ab");
    EXPECT_EQ(src.tokens.back().line, 2 + 2 * 99999);
}

TEST(LineIndexTest, CountsEveryKindOfLineEnd) {
    const LineIndex lines("a\nb\r\nc\rd\n\re");
    EXPECT_EQ(lines.count(), 6);
    EXPECT_EQ(lines.line(1), "a");
    EXPECT_EQ(lines.line(2), "b");
    EXPECT_EQ(lines.line(3), "c");
    EXPECT_EQ(lines.line(4), "d");
    EXPECT_EQ(lines.line(5), "");
    EXPECT_EQ(lines.line(6), "e");
    EXPECT_EQ(lines.line(7), "");
    EXPECT_EQ(lines.line(0), "");
    EXPECT_EQ(lines.line_of(0), 1);
    EXPECT_EQ(lines.line_of(4), 2);  // the LF of CRLF
    EXPECT_EQ(lines.line_of(5), 3);
    EXPECT_EQ(count_line_ends("a\nb\r\nc\rd\n\re"), 5);
}

TEST(SourceRewriterTest, EditsKeepEveryLine) {
    const std::string text = "uniform medi\\\nump vec3 c;\r\nvoid f() { g(x); }\n";
    const TokenizedSource src = tokenize_glsl(text);
    SourceRewriter edit(text);
    edit.replace(src.tokens[1], "highp");
    const auto x = std::find_if(src.tokens.begin(), src.tokens.end(), [](const Token& t) { return t.is("x"); });
    edit.wrap(*x, *x, "(", ")");
    edit.insert_before(*x, "0.0 + ");
    edit.insert_after(src.tokens.back(), " // end");
    const std::string out = edit.result();
    EXPECT_EQ(out, "uniform highp\\\n vec3 c;\r\nvoid f() { g((0.0 + x)); } // end\n");
    EXPECT_EQ(count_line_ends(out), count_line_ends(text));
    EXPECT_EQ(tokenize_glsl(out).tokens[1].spelling, "highp");
    EXPECT_EQ(tokenize_glsl(out).tokens[1].line, 1);
}

TEST(SourceRewriterTest, EraseKeepsLineEndsAndDropsContinuations) {
    const std::string text = "#version 300 \\\r\nes /* a\rb */\nrest\n";
    const TokenizedSource src = tokenize_glsl(text);
    ASSERT_EQ(src.directives.size(), 1u);
    SourceRewriter edit(text);
    edit.erase(src.directives[0].offset, src.directives[0].end);
    // Line ends that come together only by the erasure are kept apart (a lone
    // CR and the LF after it would be one line end, and LF CR is one to Mesa).
    EXPECT_EQ(edit.result(), "\r\n \r \nrest\n");
    EXPECT_EQ(count_line_ends(edit.result()), count_line_ends(text));
}

TEST(SourceRewriterTest, ReplacedSplitTokenKeepsItsLoneCrApartFromTheNextLf) {
    const std::string text = "medi\\\rump\nx\n";
    const TokenizedSource src = tokenize_glsl(text);
    SourceRewriter edit(text);
    edit.replace(src.tokens[0], "highp");
    EXPECT_EQ(edit.result(), "highp\\\r \nx\n");
    EXPECT_EQ(count_line_ends(edit.result()), count_line_ends(text));
}

TEST(SourceRewriterTest, RefusesLineEndsAndOverlaps) {
    const std::string text = "a b";
    const TokenizedSource src = tokenize_glsl(text);
    SourceRewriter edit(text);
    EXPECT_THROW(edit.replace(src.tokens[0], "x\ny"), std::invalid_argument);
    EXPECT_THROW(edit.insert_after(src.tokens[0], "\r"), std::invalid_argument);
    EXPECT_THROW(edit.insert_after(src.tokens[0], "\\"), std::invalid_argument);  // would splice two lines
    EXPECT_THROW(edit.wrap(src.tokens[1], src.tokens[0], "(", ")"), std::invalid_argument);
    edit.erase(0, 3);
    edit.replace(src.tokens[1], "c");
    EXPECT_THROW((void)edit.result(), std::invalid_argument);
    SourceRewriter none(text);
    EXPECT_TRUE(none.empty());
    EXPECT_EQ(none.result(), text);
}

}  // namespace
}  // namespace glint
