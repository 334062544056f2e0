#include "gl/gl_program.hpp"

#include <algorithm>
#include <string>

#include <epoxy/gl.h>

namespace glint {

GlApi api_for(const GlslVersion& version) { return version.needs_desktop_gl() ? GlApi::desktop45 : GlApi::gles3; }

namespace {

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log.c_str();
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    return log.c_str();
}

}  // namespace

GlProgram::GlProgram(const ShaderPair& shaders) {
    GLuint stages[2] = {0, 0};
    bool compiled = true;
    for (Stage stage : {Stage::vertex, Stage::fragment}) {
        const ShaderFile& file = shaders[stage];
        GLuint shader = glCreateShader(stage == Stage::vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
        const char* text = file.text.c_str();
        glShaderSource(shader, 1, &text, nullptr);
        glCompileShader(shader);
        GLint status = GL_FALSE;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
        auto diags = parse_info_log(shader_log(shader), &file, "driver");
        if (status != GL_TRUE) {
            compiled = false;
            if (diags.empty()) diags.push_back({"driver", file.name, 0, "error", "the driver rejects this shader", "", ""});
        }
        diagnostics_.insert(diagnostics_.end(), diags.begin(), diags.end());
        stages[stage == Stage::vertex ? 0 : 1] = shader;
    }
    if (compiled) {
        program_ = glCreateProgram();
        glAttachShader(program_, stages[0]);
        glAttachShader(program_, stages[1]);
        glLinkProgram(program_);
        GLint status = GL_FALSE;
        glGetProgramiv(program_, GL_LINK_STATUS, &status);
        linked_ = status == GL_TRUE;
        auto diags = parse_info_log(program_log(program_), nullptr, "driver link");
        if (!linked_ && diags.empty()) diags.push_back({"driver link", "", 0, "error", "the driver does not link this program", "", ""});
        for (auto& d : diags) {
            if (!linked_ && d.severity != "error") d.severity = "error";
            diagnostics_.push_back(d);
        }
    }
    for (GLuint s : stages)
        if (s) glDeleteShader(s);
}

std::vector<std::string> GlProgram::active_attributes() const {
    std::vector<std::string> out;
    if (!ok()) return out;
    GLint count = 0, longest = 0;
    glGetProgramiv(program_, GL_ACTIVE_ATTRIBUTES, &count);
    glGetProgramiv(program_, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, &longest);
    std::string name(size_t(std::max(longest, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveAttrib(program_, GLuint(i), GLsizei(name.size()), &length, &size, &type, name.data());
        out.emplace_back(name.data(), size_t(length));
    }
    return out;
}

GlProgram::~GlProgram() {
    if (program_) glDeleteProgram(program_);
}

}  // namespace glint
