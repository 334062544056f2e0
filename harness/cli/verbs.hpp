#pragma once
// One function per verb: each adds its subcommand to the app and returns what
// runs when the user chose it. main.cpp only collects them.
#include <CLI/CLI.hpp>

#include "cli/common_options.hpp"

namespace glint {

Verb add_check_verb(CLI::App& app);
Verb add_run_verb(CLI::App& app);
Verb add_bless_verb(CLI::App& app);
Verb add_grade_verb(CLI::App& app);
Verb add_sweep_verb(CLI::App& app);
Verb add_stability_verb(CLI::App& app);
Verb add_autograder_verb(CLI::App& app);

}  // namespace glint
