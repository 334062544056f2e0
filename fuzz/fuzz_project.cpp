// libFuzzer: ShaderLabWeb projects, .json text and .zip archives (told apart
// by content, as glint check --project does). Seeds of both kinds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "project/project_file.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        (void)glint::project_from_bytes(bytes, "fuzz-project");
    } catch (const glint::InputError&) {
    }
    return 0;
}
