// libFuzzer: the case file parser (TOML through toml++, then glint's checks).
// Any input must end as a CaseFile or an InputError, never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "case/case_file.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        (void)glint::parse_case_text(text, "/fuzz/cases/lambert/fuzz.toml", "/fuzz/cases");
    } catch (const glint::InputError&) {
    }
    return 0;
}
