#pragma once
// What the verbs share: each verb's CLI11 subcommand and what runs when it was
// chosen. The check's argument grammar and the running of cases are the check
// layer's (check/check_args.hpp, check/check_run.hpp).
#include <functional>

#include <CLI/CLI.hpp>

#include "check/check_args.hpp"
#include "check/check_run.hpp"
#include "outcome/exit_code.hpp"

namespace glint {

struct Verb {
    CLI::App* command = nullptr;
    std::function<ExitCode()> run;
};

}  // namespace glint
