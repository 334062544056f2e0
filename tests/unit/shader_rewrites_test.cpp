// Precision promotion and the three.js convention on the token rewriter:
// the hostile submissions of issue 22 (findings 3, 5, 7, 8) as pure functions.
#include <string>

#include <gtest/gtest.h>

#include "shader/convention.hpp"
#include "shader/glsl_tokens.hpp"
#include "shader/precision.hpp"
#include "shader/shader_source.hpp"

namespace glint {
namespace {

int lines(const std::string& s) { return count_line_ends(s); }

TEST(PrecisionTokens, CrOnlyLineEndsEndComments) {
    // Finding 5: the comment ended at the CR for the driver, not for the scanner.
    const std::string src = "precision mediump float; // c\rin mediump vec3 v;\rout lowp vec4 o;\r";
    const std::string out = promote_precision(src);
    EXPECT_EQ(out, "precision highp float; // c\rin highp vec3 v;\rout highp vec4 o;\r");
    EXPECT_EQ(lines(out), lines(src));
}

TEST(PrecisionTokens, ContinuationsSpliceWordsAndComments) {
    // Finding 7: `medi\<newline>ump` is mediump to the driver.
    const std::string split = "precision medi\\\nump float;\nuniform lo\\\r\nwp vec3 c;\n";
    const std::string out = promote_precision(split);
    EXPECT_EQ(out, "precision highp\\\n float;\nuniform highp\\\r\n vec3 c;\n");
    EXPECT_EQ(lines(out), lines(split));
    EXPECT_TRUE(asks_for_reduced_precision(split));
    // A // comment continued onto a line starting "/*" opens no block comment.
    const std::string comment = "// note \\\n/* not a block comment\nprecision mediump float; // */\n";
    EXPECT_EQ(promote_precision(comment), "// note \\\n/* not a block comment\nprecision highp float; // */\n");
    // ... and one that continues over a mediump hides it.
    const std::string hidden = "// note \\\nprecision mediump float;\nvec3 a;\n";
    EXPECT_EQ(promote_precision(hidden), hidden);
    EXPECT_FALSE(asks_for_reduced_precision(hidden));
}

TEST(PrecisionTokens, PromotingTwiceIsPromotingOnce) {
    const std::string src = "#define P medi\\\rump\rP float x; /* lowp */ lowp int i;\r\n";
    const std::string once = promote_precision(src);
    EXPECT_EQ(promote_precision(once), once);
    EXPECT_EQ(lines(once), lines(src));
    EXPECT_FALSE(asks_for_reduced_precision(once));
}

const ShaderFile& fragment_of(const ShaderPair& p) { return p.fragment; }

ShaderPair three(const std::string& vert, const std::string& frag) {
    return apply_convention(Convention::three, {{"s.vert", vert}, {"s.frag", frag}});
}

TEST(ThreeJsTokens, LongVersionLineDoesNotOverflowTheStack) {
    // Finding 3: std::regex recursed once per character of the #version line.
    const std::string frag = "#version 300 es" + std::string(30000, ' ') + "x\nvoid main() {}\n";
    const ShaderPair p = three("void main() {}\n", frag);
    EXPECT_EQ(lines(p.fragment.text), p.fragment.prelude_lines + lines(frag));
    EXPECT_EQ(student_line(p.fragment, 1), "");
    EXPECT_EQ(student_line(p.fragment, 2), "void main() {}");
}

TEST(ThreeJsTokens, CrOnlyFileKeepsEverythingButItsVersion) {
    // Finding 5: "[^\n]*" ran over a CR-only file to its end and deleted it.
    const std::string frag = "#version 300 es\rprecision mediump float;\rvoid main() { gl_FragColor = vec4(1.0); }\r";
    const ShaderPair p = three("void main() {}\n", frag);
    const std::string body = p.fragment.text.substr(p.fragment.text.size() - (frag.size() - 15));
    EXPECT_EQ(body, frag.substr(15));
    EXPECT_EQ(detect_version(p.fragment.text).number, 300);
    EXPECT_NE(p.fragment.text.find("#define gl_FragColor"), std::string::npos);
    EXPECT_EQ(student_line(p.fragment, 3), "void main() { gl_FragColor = vec4(1.0); }");
}

TEST(ThreeJsTokens, AVersionAfterTheFirstTokenStaysForTheCompiler) {
    // Finding 8: a #version on the last line was removed silently.
    const std::string frag = "void main() {}\n#version 300 es\n";
    const ShaderPair p = three("void main() {}\n", frag);
    EXPECT_EQ(student_line(p.fragment, 2), "#version 300 es");
    const std::string first = "// a comment\n  #  version 300 es\nvoid main() {}\n";
    EXPECT_EQ(student_line(three("void main() {}\n", first).fragment, 2), "");
}

TEST(ThreeJsTokens, OnlyTheIdentifierAsksForGlFragColor) {
    // Finding 8: a comment mentioning gl_FragColor added a second output.
    const std::string own = "out vec4 colour; // not gl_FragColor\n/* gl_FragColor */ void main() { colour = vec4(1.0); }\n";
    EXPECT_EQ(three("void main() {}\n", own).fragment.text.find("pc_fragColor"), std::string::npos);
    const std::string uses = "#define OUT gl_FragColor\nvoid main() { OUT = vec4(1.0); }\n";
    EXPECT_NE(three("void main() {}\n", uses).fragment.text.find("pc_fragColor"), std::string::npos);
}

TEST(ThreeJsTokens, LineDirectiveNeverBlamesThePrelude) {
    // Finding 8: after `#line 1` glslang numbered the student's lines from 1,
    // which is inside the prelude: the message blamed it and quoted its line.
    const std::string frag = "void main() {\n#line 1\n  x = 1.0;\n}\n";
    const ShaderPair p = three("void main() {}\n", frag);
    const int P = p.fragment.prelude_lines;
    EXPECT_EQ(student_line(p.fragment, 2), "#line " + std::to_string(1 + P));
    // What glslang then reports for "x = 1.0;": line 1+P.
    const auto d = parse_info_log("ERROR: 0:" + std::to_string(1 + P) + ": 'x' : undeclared identifier\n", &p.fragment, "glslang");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].file, "s.frag");
    EXPECT_EQ(d[0].line, 1);
    EXPECT_EQ(d[0].quoted, "");  // line 1 of the student's numbering is not physical line 1
    // A #line that is not a plain number stays; its reports still go to the student.
    const ShaderPair macro = three("void main() {}\n", "#define L 1\n#line L\n  x = 1.0;\n");
    EXPECT_EQ(student_line(macro.fragment, 2), "#line L");
    const auto m = parse_info_log("ERROR: 0:1: 'x' : undeclared identifier\n", &macro.fragment, "glslang");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].file, "s.frag");
    // Without #line a prelude line is still the prelude's.
    const ShaderPair plain = three("void main() {}\n", "void main() {}\n");
    const auto q = parse_info_log("ERROR: 0:2: 'x' : redefinition\n", &plain.fragment, "glslang");
    ASSERT_EQ(q.size(), 1u);
    EXPECT_EQ(q[0].file, "s.frag (the convention's prelude)");
}

TEST(ThreeJsTokens, StudentLinesMapBack) {
    const std::string frag = "#version 300 es\r\nprecision highp float;\r\n#line 7\r\nout vec4 c;\rvoid main() { c = vec4(1.0); }";
    const ShaderPair p = three("void main() {}\n", frag);
    EXPECT_EQ(lines(fragment_of(p).text), p.fragment.prelude_lines + lines(frag));
    EXPECT_EQ(student_line(p.fragment, 2), "precision highp float;");
    EXPECT_EQ(student_line(p.fragment, 5), "void main() { c = vec4(1.0); }");
}

TEST(InfoLog, QuotesComeFromOneIndexOfTheFile) {
    // Finding 2's quotes (its scale: reliability/InfoLogScale.*), from one
    // index per file, right on every line and through quote_student_lines.
    std::string text = "#version 300 es\n", log;
    for (int i = 2; i <= 4001; ++i) {
        text += "#extension GL_EXT_unknown_" + std::to_string(i) + " : warn\n";
        log += "WARNING: 0:" + std::to_string(i) + ": '#extension' : extension not supported\n";
    }
    const ShaderFile file{"s.frag", text};
    const auto d = parse_info_log(log, &file, "glslang");
    ASSERT_EQ(d.size(), 4000u);
    EXPECT_EQ(d.back().line, 4001);
    EXPECT_EQ(d.back().quoted, "#extension GL_EXT_unknown_4001 : warn");
    EXPECT_EQ(d[1233].quoted, "#extension GL_EXT_unknown_1235 : warn");
    std::vector<Diagnostic> driver = d;
    for (auto& x : driver) x.quoted.clear();
    quote_student_lines(driver, {{"s.vert", ""}, file});
    EXPECT_EQ(driver.back().quoted, "#extension GL_EXT_unknown_4001 : warn");
}

TEST(DetectVersion, ReadsTheFirstTokenAsThePreprocessorDoes) {
    EXPECT_EQ(detect_version("// c\r#version 300 es\rvoid main(){}").number, 300);
    EXPECT_EQ(detect_version("#ver\\\nsion 300 \\\nes\n").number, 300);
    EXPECT_TRUE(detect_version("#ver\\\nsion 300 \\\nes\n").es);
    EXPECT_EQ(detect_version("// c \\\n#version 300 es\n").number, 100);  // in the comment
    EXPECT_EQ(detect_version("void main(){}\n#version 300 es\n").number, 100);
}

}  // namespace
}  // namespace glint
