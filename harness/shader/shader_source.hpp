#pragma once
// Shader sources, their GLSL version, and diagnostics that point at the user's
// own file and line.
#include <string>
#include <vector>

namespace glint {

enum class Stage { vertex, fragment };

struct ShaderFile {
    std::string name;  // what messages call it: the path the user gave
    std::string text;
    // Lines a convention put before the student's first (three.js's prelude):
    // messages subtract them, so they point at the student's own lines.
    int prelude_lines = 0;
};

struct ShaderPair {
    ShaderFile vertex;
    ShaderFile fragment;
    const ShaderFile& operator[](Stage s) const { return s == Stage::vertex ? vertex : fragment; }
};

struct GlslVersion {
    int number = 100;
    bool es = true;
    // ES 1.00 and 3.00 run on a GLES 3 context; desktop 330+ on a 4.5 core context.
    bool needs_desktop_gl() const { return !es; }
    std::string str() const;
};

// Reads the #version directive (the first token, after comments and blank
// lines as the preprocessor reads them); 100 when absent, as GLSL ES says.
GlslVersion detect_version(const std::string& text);

struct Diagnostic {
    std::string origin;    // "glslang" or "driver"
    std::string file;      // empty when the message names no file (e.g. a link error)
    int line = 0;
    std::string severity;  // "error" or "warning"
    std::string message;
    std::string quoted;    // the offending source line, when known
    std::string hint;      // what the student may have meant (shader/compile_hints.hpp); "" when nothing is clear

    std::string format() const;  // FILE:LINE: severity: message (origin)\n    | quoted\n    hint: ...
};

// Turns a compiler info log into diagnostics. `file` names the stage's file;
// glslang's "ERROR: 0:12: ..." and Mesa's "0:12(5): error: ..." forms are both understood.
std::vector<Diagnostic> parse_info_log(const std::string& log, const ShaderFile* file, const std::string& origin);

ShaderFile read_shader_file(const std::string& path);

// The text of the student's line `line` (counted after any prelude), trimmed at the end.
std::string student_line(const ShaderFile& file, int line);

// Sets each diagnostic's quote from `compiled`'s files (the student's lines,
// e.g. after a driver saw a promoted text), reading each file once. A file
// with a #line directive has no quotes: its reported numbers are the student's
// own numbering, not places in the text.
void quote_student_lines(std::vector<Diagnostic>& diagnostics, const ShaderPair& compiled);

}  // namespace glint
