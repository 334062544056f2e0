#pragma once
// The two files `glint autograder` writes for Gradescope (and platforms that
// copy its layout): run_autograder, which checks the one submission in
// $AUTOGRADER_ROOT/submission and writes $AUTOGRADER_ROOT/results/results.json
// through `glint check --submission --gradescope`; and setup.sh, which
// installs glint's Debian packages and glint itself when the image is built.
#include <string>
#include <vector>

namespace glint {

struct AutograderSpec {
    std::string task;
    std::vector<std::string> check_args;  // baked into the check: --bind, --param, --timeout, ...
    std::string glint_version;
    std::string runtime_packages;         // space-separated Debian package names
    std::string deb_file;                 // the .deb's file name beside setup.sh, or empty
    bool course = false;                  // course.toml beside run_autograder: every check's --config
};

// POSIX shell single-quoting.
std::string shell_quote(const std::string& s);

std::string run_autograder_script(const AutograderSpec& spec);
std::string setup_script(const AutograderSpec& spec);

}  // namespace glint
