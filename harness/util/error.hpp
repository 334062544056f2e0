#pragma once
// The error kinds that decide glint's exit code. Anything a user can get wrong
// (a case file, a flag, a file that is missing) is an InputError: exit 3.
// A report glint cannot write (a full disk, a read-only directory) is an
// OutputError: also exit 3, and never a verdict on the shader.
//
// Their messages quote untrusted text (names from a batch list, a bind
// expression from a project file): control bytes and NULs are escaped when
// the error is made, because what() is a C string that a NUL would cut and
// the terminal that prints it would obey an ESC.
#include <stdexcept>
#include <string>

#include "util/printable.hpp"

namespace glint {

struct InputError : std::runtime_error {
    explicit InputError(const std::string& what) : std::runtime_error(printable(what, true)) {}
    explicit InputError(const char* what) : InputError(std::string(what)) {}
};

struct OutputError : std::runtime_error {
    explicit OutputError(const std::string& what) : std::runtime_error(printable(what, true)) {}
    explicit OutputError(const char* what) : OutputError(std::string(what)) {}
};

}  // namespace glint
