// libFuzzer: the compiler info-log parser and #version detection, which see
// text a student's shader controls (identifiers, line numbers, directives).
#include <cstddef>
#include <cstdint>
#include <string>

#include "shader/shader_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const glint::ShaderFile file{"shaderlab.json:Model/base.frag", text};
    (void)glint::parse_info_log(text, &file, "driver");
    (void)glint::parse_info_log(text, nullptr, "glslang link");
    (void)glint::detect_version(text);
    return 0;
}
