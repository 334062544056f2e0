#pragma once
// Gradescope's autograder results.json, in its documented schema: one test per
// case, status "passed"/"failed", the top-level score the points earned, the
// output the overall verdict and the diagnosis, all as Markdown
// (output_format "md"). Nothing in it names a path: the student sees only
// this file, never the container it was written in.
//
// Without a course file each applicable case is a test worth one point (cases
// that do not apply are left out). With one (report/course_file.hpp) every
// case is a test, worth its share of the task's fixed total, with the
// course's visibility per case and for the whole result.
//
// A rejected shader pair (or one beyond checking), which runs no case, is one
// failed test "shaders" whose output holds the diagnostics, worth nothing
// without a course file and the whole total with one (so the tests' maxima
// always add up to the total a student sees).
#include <nlohmann/json.hpp>

#include "outcome/run_report.hpp"
#include "report/course_file.hpp"

namespace glint {

nlohmann::json to_gradescope_json(const RunReport& report, const CourseFile* course = nullptr);

// The JSON as text; invalid UTF-8 in untrusted strings is replaced, never thrown on.
std::string gradescope_text(const RunReport& report, const CourseFile* course = nullptr);

// results.json for a check that could not run (an input error: no shaders in
// the submission, an unbindable uniform): score 0, the message as the output.
std::string gradescope_input_error_text(const std::string& command, const std::string& task, const std::string& message,
                                        const CourseFile* course = nullptr);

// Markdown for untrusted text: ASCII punctuation backslash-escaped, & < > as
// character references, so that nothing becomes markup or a link.
std::string markdown_text(std::string_view raw);
// A fenced code block that no backtick run in `raw` can close.
std::string markdown_code(std::string_view raw);

}  // namespace glint
