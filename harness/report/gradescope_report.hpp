#pragma once
// Gradescope's autograder results.json: one test per case worth one point
// (cases that do not apply are left out), status "passed"/"failed"; the
// top-level score is the points earned, output the overall verdict and
// diagnosis. A rejected shader pair, which runs no case, is one failed test
// "shaders" worth nothing, whose output holds the diagnostics.
#include <nlohmann/json.hpp>

#include "report/run_report.hpp"

namespace glint {

nlohmann::json to_gradescope_json(const RunReport& report);

// The JSON as text; invalid UTF-8 in untrusted strings is replaced, never thrown on.
std::string gradescope_text(const RunReport& report);

}  // namespace glint
