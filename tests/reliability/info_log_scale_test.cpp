// Issue 22, finding 2: the info-log parse re-read the whole shader for each
// diagnostic it quoted, so 40,000 `#extension ... : warn` lines took 32 s and a
// 4 MiB shader more than 300 s. Registered on its own with a 60 s TIMEOUT
// (tests/reliability/CMakeLists.txt): quadratic work cannot finish in it.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shader/shader_source.hpp"
#include "util/input_limits.hpp"

namespace glint {
namespace {

TEST(InfoLogScale, FourMiBShaderWithAWarningOnEveryLine) {
    const std::string directive = "#extension GL_EXT_glint_unknown : warn\n";
    const int lines = int((kMaxShaderBytes - 64) / directive.size());
    std::string text = "#version 300 es\n", glslang_log, mesa_log;
    text.reserve(kMaxShaderBytes);
    for (int i = 2; i <= lines + 1; ++i) {
        text += directive;
        glslang_log += "WARNING: 0:" + std::to_string(i) + ": '#extension' : extension not supported: GL_EXT_glint_unknown\n";
        mesa_log += "0:" + std::to_string(i) + "(1): warning: extension `GL_EXT_glint_unknown' unsupported\n";
    }
    ASSERT_LE(text.size(), kMaxShaderBytes);
    const ShaderFile file{"big.frag", text};
    const auto from_glslang = parse_info_log(glslang_log, &file, "glslang");
    auto from_driver = parse_info_log(mesa_log, &file, "driver");
    ASSERT_EQ(from_glslang.size(), size_t(lines));
    ASSERT_EQ(from_driver.size(), size_t(lines));
    EXPECT_EQ(from_glslang.back().line, lines + 1);
    EXPECT_EQ(from_glslang.back().quoted, "#extension GL_EXT_glint_unknown : warn");
    EXPECT_EQ(from_driver.front().quoted, "#extension GL_EXT_glint_unknown : warn");
    for (auto& d : from_driver) d.quoted.clear();
    quote_student_lines(from_driver, {{"big.vert", ""}, file});
    EXPECT_EQ(from_driver.back().quoted, "#extension GL_EXT_glint_unknown : warn");
}

}  // namespace
}  // namespace glint
