#pragma once
// The repair search (issue 20): after a pair FAILED, candidate edits of the
// student's own tokens (repair_candidates.hpp) are compiled, rendered and
// judged once more, in the child that judged the student's pair, under its
// limits, against the references that judgement computed and kept
// (JudgeMemo): no reference is evaluated a second time. A fix is an edit with
// which every case the student's pair was judged on passes, by the same judge,
// tolerance and accepted variants; one that passes more cases than the
// student's but not all is only `closer`.
//
// Why in the same child: the references are the expensive part of a check and
// live in that process; passing them to another would cost more than
// rendering. The child writes its verdicts ("cases_done") before the search
// starts, so a candidate that hangs or exhausts the child's time or memory
// costs the search, never a verdict (run/suite_runner.cpp, collect_group).
#include <optional>

#include "outcome/repair_result.hpp"
#include "run/suite_runner.hpp"

namespace glint {

// The budget counts work, not time, so that the answer (fix, closer or
// none) is the same on an idle machine and a loaded one: a case render (one
// candidate rendered and judged on one case) is the unit. The time caps are
// only the safety net under --timeout: a search they stop says so
// (RepairResult::capped), and its answer may then depend on the load.
// The defaults: 150 renders keep every corpus fix (the latest found needed 155
// renders, its last candidate begun under the budget) at ~6 s of CPU a search.
constexpr size_t kDefaultFixRenders = 150;
constexpr size_t kMaxCompiledEdits = 200;
constexpr size_t kMaxEditPairs = 30;

struct RepairOptions {
    size_t max_renders = kDefaultFixRenders;  // case renders the search makes at most (--fix-budget)
    size_t max_compiled = kMaxCompiledEdits;  // single edits compiled at most
    size_t max_pairs = kMaxEditPairs;         // two-edit repairs tried at most
    size_t screen_cases = 3;                  // failing cases a candidate must pass before it runs on every case
    double cpu_limit_s = 0.0;  // the child's CPU limit (--timeout): the search stops at 80 % of it; 0 = none
    double wall_cap_s = 0.0;   // wall seconds of search at most (--timeout's seconds); 0 = none
    const char* wall_cap_option = "--timeout";  // the option wall_cap_s came from, for the text
};

std::optional<RepairResult> repair_search(const GroupRun& run, const RepairOptions& options = {});

}  // namespace glint
