#pragma once
// The two files `glint autograder` writes for Gradescope (and platforms that
// copy its layout): run_autograder, which checks the one submission in
// $AUTOGRADER_ROOT/submission and writes $AUTOGRADER_ROOT/results/results.json
// through `glint check --submission --gradescope` of the glint bundled beside
// it in the zip; and setup.sh, which checks when the image is built that the
// image's C library can run that glint (it installs nothing).
#include <string>
#include <vector>

namespace glint {

struct AutograderSpec {
    std::string task;
    std::vector<std::string> check_args;  // baked into the check: --bind, --param, --timeout, ...
    std::string glint_version;
    std::string c_library_version;        // glibc the bundle's libraries were built for and traced on, "2.36"
    std::string architecture;             // bash's $HOSTTYPE on the build machine, "x86_64"
    std::string loader;                   // the ELF interpreter there, "/lib64/ld-linux-x86-64.so.2"
    bool course = false;                  // course.toml beside run_autograder: every check's --config
};

// POSIX shell single-quoting.
std::string shell_quote(const std::string& s);

std::string run_autograder_script(const AutograderSpec& spec);
std::string setup_script(const AutograderSpec& spec);

}  // namespace glint
