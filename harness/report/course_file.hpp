#pragma once
// A course file (TOML): how a check's cases become points. Without one every
// applicable case is a point, so a project export (its own scene is one more
// case) or a run with meshes is worth more than a shader pair. With one, each
// task has a fixed total, whatever the submission's shape:
//   points = 100                          # every task's total
//   not_applicable = "spread"             # or "passed" (see score_cases)
//   [results]                             # results.json's own visibility (Gradescope's words)
//   visibility = "visible"
//   stdout_visibility = "hidden"
//   [task.phong]                          # one task's total instead of `points`
//   points = 40
//   [weight]                              # relative weight, glob on the case name (default 1)
//   "phong/stiff/*" = 0.5
//   [visibility]                          # visible | hidden | after_due_date | after_published
//   "*/teapot" = "after_due_date"
//   [count]                               # false: shown, worth nothing
//   "phong/light-behind" = false
// Where several patterns of one table match a case, the one written last wins.
// docs/grading-at-scale.md has the full description.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct CoursePattern {
    std::string glob;  // fnmatch(3) without flags: `*` also matches '/'
    int line = 0;      // where it was written: the later line wins
};

struct CourseFile {
    std::string file;  // for messages
    double points = 0;
    std::vector<std::pair<std::string, double>> task_points;
    enum class NotApplicable { spread, passed } not_applicable = NotApplicable::spread;
    std::string visibility = "visible", stdout_visibility = "hidden";
    std::vector<std::pair<CoursePattern, double>> weights;
    std::vector<std::pair<CoursePattern, std::string>> visibilities;
    std::vector<std::pair<CoursePattern, bool>> counts;

    double total(std::string_view task) const;
    double weight(std::string_view case_name) const;
    std::string case_visibility(std::string_view case_name) const;
    // Whether the case is worth points. A project's own scene ("project/...")
    // never is: only some submissions have one, and the total must not depend on it.
    bool counts_case(std::string_view case_name) const;
};

// Throws InputError "FILE:LINE: what is wrong" (exit 3) for TOML syntax, an
// unknown key or table, a wrong type, a visibility Gradescope does not know, a
// total that is not positive, a negative weight, an unknown task.
CourseFile load_course_file(const std::filesystem::path& file);
CourseFile parse_course_text(std::string_view text, const std::string& file);

// Throws InputError when the course file gives `task` no total (only other
// tasks' [task.T] points and no `points`): checked before anything runs.
void check_course_task(const CourseFile& course, std::string_view task);

// One case as the score sees it.
struct CaseForScore {
    std::string name;
    enum class Kind { passed, failed, not_applicable } kind = Kind::failed;
};

struct CaseScore {
    std::string name;
    bool counted = false;
    double points = 0, max_points = 0;
    std::string visibility;
};

struct CourseScore {
    double total = 0;   // the task's total: the same for every submission
    double earned = 0;
    std::vector<CaseScore> cases;  // in the order given
};

// The points of a check whose cases ran. A case's share of the total is its
// weight over the weights of the counted cases. A case the shader cannot take
// (n/a: its light type, or a mesh this machine lacks) changes no total:
// "spread" (default) gives its share to the applicable cases in proportion to
// their weights (so passing every case one can take is the full total, as the
// check's PASS says), "passed" earns it as if passed. Not run, timed out and
// crashed cases are failed. When no counted case applies, nothing is earned.
CourseScore score_cases(const CourseFile& course, std::string_view task, const std::vector<CaseForScore>& cases);

// Points for a results.json or a CSV: at most 4 decimals, no trailing zeros.
double round_points(double p);

}  // namespace glint
