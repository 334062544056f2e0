#pragma once
// Grades many submissions in parallel, each by a `glint check` child process
// of this same executable in its own process group: a broken, hanging or
// crashing submission becomes a verdict, never a stopped run.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "grade/grade_result.hpp"
#include "grade/submission.hpp"

namespace glint {

struct GradeOptions {
    std::filesystem::path executable = "/proc/self/exe";
    std::string task;
    std::filesystem::path out_dir;      // OUTDIR/<submission>/ gets check.json, output.txt, report/
    int jobs = 2;
    double timeout_s = 10.0;            // passed to each check as --timeout
    std::vector<std::string> extra;     // further check arguments (--root, --meshes, --bind, --memory-limit)
    // A check whose own supervisor should already have stopped it by timeout_s
    // is killed after this long (glint itself stuck); 0: 2 x timeout_s + 60 s.
    double watchdog_s = 0.0;
};

struct GradeProgress {
    size_t done = 0, total = 0;
    std::vector<std::string> running;
    double elapsed_s = 0.0;
};

// The arguments (after argv[0]) of the check for one runnable submission; it
// runs in the submission's folder, so file names in messages are the student's own.
std::vector<std::string> check_arguments(const Submission& s, const GradeOptions& o);

// Results in the order of `submissions`. `progress` is called as children start
// and end, and a few times a second. When `stop` becomes true the running
// checks are killed and the submissions not yet graded are left out.
std::vector<GradeResult> grade_submissions(const std::vector<Submission>& submissions, const GradeOptions& o,
                                           const std::function<void(const GradeProgress&)>& progress,
                                           const std::atomic<bool>* stop = nullptr);

}  // namespace glint
