#pragma once
// Grades many submissions in parallel: by default every check is prepared in
// this process and their GL work runs in long-lived isolated workers (a fresh
// one after any crash or timeout); with `per_process`, each by a `glint check`
// child process of this same executable in its own process group. Either way a
// broken, hanging or crashing submission becomes a verdict, never a stopped run.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grade/grade_result.hpp"
#include "check/submission.hpp"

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
    std::string images = "failing";     // --images for each check's report: all | failing
};

struct GradeProgress {
    size_t done = 0, total = 0;
    std::vector<std::string> running;
    double elapsed_s = 0.0;
};

// The arguments (after argv[0]) of the check for one runnable submission; it
// runs in the submission's folder, so file names in messages are the student's own.
std::vector<std::string> check_arguments(const Submission& s, const GradeOptions& o);

// Clears OUT/<submission>/; for a submission that cannot run, its result
// (and output.txt) right away.
std::optional<GradeResult> start_submission(const Submission& s, const GradeOptions& o);

// A check's --json report; nullopt when missing or not JSON.
std::optional<nlohmann::json> read_check_report(const std::filesystem::path& file);

// One `glint check` process per submission. Results in the order of `submissions`. `progress` is called as children start
// and end, and a few times a second. When `stop` becomes true the running
// checks are killed and the submissions not yet graded are left out.
std::vector<GradeResult> grade_submissions(const std::vector<Submission>& submissions, const GradeOptions& o,
                                           const std::function<void(const GradeProgress&)>& progress,
                                           const std::atomic<bool>* stop = nullptr);

}  // namespace glint
