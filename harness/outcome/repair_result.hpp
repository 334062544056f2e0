#pragma once
// What the repair search (harness/repair/, issue 20) found for a failing
// shader pair: an edit of the student's own line with which every case passes
// (a fix), or the edit that made the most cases pass without all of them
// (closer: never called a fix). Each one was rendered and judged again, in the
// child that judged the student's pair, against the same references.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// One edit, as the student sees it: their file, line and column, and the line before and after.
struct RepairChange {
    std::string edit;  // repair_edit_name, e.g. "normalize-read"
    std::string file;  // the student's file name
    int line = 0, column = 0;
    std::string before, after;  // the whole line, without its terminator, trimmed of its indentation
};

struct RepairCandidate {
    std::vector<RepairChange> changes;  // one, or two for a two-edit repair
    size_t cases_passing = 0, cases_total = 0;
    std::string vertex, fragment;  // the repaired pair's text (--fix-out writes it)
};

// Where a search's time went (issue 20/23's profile), summed over its
// candidates, each phase as wall and as the child's CPU (every thread: the
// driver's render threads too); under load the wall includes the waits, the
// CPU does not. Reported under "timings_ms", which comparisons of verdicts
// (tools that drop timings) ignore.
struct PhaseCost {
    double wall_ms = 0.0, cpu_ms = 0.0;
};
struct RepairCost {
    PhaseCost prepare;    // a candidate made ready: glslang, the driver's compile and link, the binding, the sanitizer's program
    PhaseCost render;     // render_case with the plain program: the scene, the draw, the readback
    PhaseCost sanitized;  // render_case once the candidate has the sanitizer's program: its draws too
    PhaseCost judge;      // judging each render against the memoised reference (and looking it up first)
    double glslang_ms = 0.0, driver_ms = 0.0;  // wall, within prepare
    size_t reused = 0;    // renders whose image was judged before on the same case (not judged again)
};

struct RepairResult {
    std::optional<RepairCandidate> fix;     // every case passes
    std::optional<RepairCandidate> closer;  // no fix: the edit that passes the most cases, more than the student's
    size_t candidates = 0;                  // edits generated (single and two-edit)
    size_t compiled = 0;                    // those both compilers accepted
    size_t renders = 0;                     // case renders the search made
    double ms = 0.0;      // the search's wall time
    double cpu_ms = 0.0;  // its CPU time, all of the child's threads
    std::string stopped;  // why the search ended before trying every candidate; "" when it did not
    // Stopped by a time cap (--timeout's CPU or wall seconds), not by its work
    // budget: the answer may then depend on the machine's load.
    bool capped = false;
    RepairCost cost;
};

}  // namespace glint
