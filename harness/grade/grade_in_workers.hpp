#pragma once
// glint grade's default: every submission's check prepared in this process and
// their GL work in `jobs` long-lived isolated workers (check/check_batch.hpp), a
// fresh worker after any crash or timeout. Same files and verdicts as
// grade_submissions, which runs one `glint check` process per submission.
#include "grade/grade_runner.hpp"

namespace glint {

std::vector<GradeResult> grade_in_workers(const std::vector<Submission>& submissions, const GradeOptions& o,
                                          const std::function<void(const GradeProgress&)>& progress,
                                          const std::atomic<bool>* stop = nullptr);

}  // namespace glint
