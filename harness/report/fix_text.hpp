#pragma once
// The repair search's line for people (issue 20), one function so that it
// can stand wherever the text report's answer puts it:
//   fix: phong.frag:23: `vec3 n = v_normal;` → `vec3 n = normalize(v_normal);` — with this change all 8 cases pass
//   closer: phong.frag:23: `...` → `...` — with this change 5 of 8 cases pass (not yet a fix)
//   fix: none found (the search stopped early: the check's CPU time limit (--timeout) was near)
// "" when the search did not run, or found neither within its work budget.
#include <string>

#include "outcome/run_report.hpp"

namespace glint {

std::string fix_text(const RunReport& r);

}  // namespace glint
