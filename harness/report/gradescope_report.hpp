#pragma once
// Gradescope's autograder results.json: one test per case worth one point
// (cases that do not apply are left out), status "passed"/"failed"; the
// top-level score is the points earned, output the overall verdict and
// diagnosis. A rejected shader pair, which runs no case, is one failed test
// "shaders" worth nothing, whose output holds the diagnostics.
#include <nlohmann/json.hpp>

#include "outcome/run_report.hpp"

namespace glint {

// With `images_dir` (the --report directory) each rendered case's test and the
// overall output say where its result, reference and error images are.
nlohmann::json to_gradescope_json(const RunReport& report, const std::string& images_dir = "");

// The JSON as text; invalid UTF-8 in untrusted strings is replaced, never thrown on.
std::string gradescope_text(const RunReport& report, const std::string& images_dir = "");

// results.json for a check that could not run (an input error: no shaders in
// the submission, an unbindable uniform): score 0, the message as the output.
std::string gradescope_input_error_text(const std::string& command, const std::string& task, const std::string& message);

}  // namespace glint
