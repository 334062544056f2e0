#pragma once
// The names a shader declares as uniforms, active or not. glslang's reflection
// lists only the active ones; the binder asks about the rest to say why a
// shader cannot take a kind of light ("lightPosition is declared but never read").
#include <string>
#include <string_view>
#include <vector>

namespace glint {

// Names in `uniform ... NAME[, NAME2[N]] ;` at file scope, in order, without
// array sizes; uniform blocks (`uniform B { ... }`) contribute nothing. Token
// based: directives and comments are skipped, nothing is expanded.
std::vector<std::string> declared_uniform_names(std::string_view text);

}  // namespace glint
