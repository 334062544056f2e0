#pragma once
// Precision as browsers run it. Desktop browsers evaluate mediump and lowp at
// fp32; this Mesa's llvmpipe lowers them to 16 bits, as a phone's GPU does. By
// default glint hands the driver the shader with every mediump and lowp
// qualifier promoted to highp (glslang validates and reflects the student's
// own text); `--precision as-written` hands it over unmodified.
#include <optional>
#include <string>
#include <string_view>

namespace glint {

enum class PrecisionMode { browser, as_written };
std::optional<PrecisionMode> parse_precision_mode(std::string_view name);  // "browser", "as-written"
std::string_view precision_mode_name(PrecisionMode mode);

// Whether the source asks for mediump or lowp anywhere the preprocessor sees
// a token (a precision statement, a qualifier, a macro's body): comments,
// continuations and line ends as shader/glsl_tokens.hpp reads them.
bool asks_for_reduced_precision(const std::string& text);

// Every mediump and lowp token becomes highp (shader/source_rewriter.hpp):
// no line end is added or removed, so every line keeps its number, and
// promoting twice gives what promoting once does.
std::string promote_precision(const std::string& text);

}  // namespace glint
