#pragma once
// JUnit XML for CI dashboards: one <testsuite> per run inside <testsuites>,
// one <testcase> per case (classname = task, name = case name, time in
// seconds); <failure> for failed, timed-out, crashed and not-run cases, <error>
// for a case glint could not run, <skipped> for cases that do not apply. A
// rejected shader pair, which runs no case, is one failing <testcase> "shaders"
// carrying the diagnostics.
#include <string>

#include "outcome/run_report.hpp"

namespace glint {

std::string to_junit_xml(const RunReport& report);

}  // namespace glint
