#pragma once
// OUT/index.html of `glint grade`: one self-contained page over a class (no
// script, no network, no file beside it) with the verdicts, how many
// submissions each diagnosis names, the cases most often failed, and a link to
// each submission's own report. Every student-controlled string (folder names,
// diagnoses quoting shader messages) is escaped; nothing on it is a timing, so
// a merged sharded grade writes the same page byte for byte as one run.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace glint {

struct ClassRow {
    std::string name;       // as shown (printable: control bytes already escapes)
    std::string href;       // relative link to its report, "" for none
    std::string verdict;    // grade's verdict word: pass, fail, ...
    size_t cases_passed = 0, cases_total = 0;
    double score = 0;
    std::optional<std::pair<double, double>> points;  // earned, total (with a course file)
    std::string diagnosis;
    std::vector<std::string> failed_cases;
};

std::string class_index_html(const std::string& task, const std::vector<ClassRow>& rows);

// A relative URL for a path of folder and file names (each byte outside
// RFC 3986's unreserved set percent-encoded).
std::string url_path(const std::vector<std::string>& segments);

}  // namespace glint
