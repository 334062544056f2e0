#pragma once
// glint's exit codes, the one list: every verb returns one of these, and the
// README's table, main.cpp's --help and the batch/grade classifiers read them here.
namespace glint {

enum class ExitCode : int {
    pass = 0,          // every case passes (cases the shader cannot take are "not applicable")
    fail = 1,          // some case fails (TIMEOUT and CRASH of the shader's child included)
    rejected = 2,      // a shader was rejected by glslang or the driver
    usage = 3,         // usage, input or output error
    internal = 4,      // a bug in glint
    cannot_check = 5,  // the shader samples a texture no --bind gives (no case ran)
    interrupted = 130, // glint grade stopped by SIGINT/SIGTERM (the shell's 128 + SIGINT)
};

constexpr int exit_status(ExitCode c) { return static_cast<int>(c); }

}  // namespace glint
