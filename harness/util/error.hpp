#pragma once
// The error kinds that decide glint's exit code. Anything a user can get wrong
// (a case file, a flag, a file that is missing) is an InputError: exit 3.
// A report glint cannot write (a full disk, a read-only directory) is an
// OutputError: also exit 3, and never a verdict on the shader.
#include <stdexcept>
#include <string>

namespace glint {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace glint
