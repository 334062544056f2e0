#pragma once
// The lines a student reads first, in every text a person reads (the terminal,
// summary.txt, the HTML page's header): the verdict and, for a failing check,
// the diagnosis in sentences: what is wrong, what in the code to change, which
// cases show it. One place, so that a line added to the answer (a verified
// repair, "fix: ...") shows everywhere at once.
#include <string>
#include <vector>

#include "outcome/run_report.hpp"

namespace glint {

struct StudentAnswer {
    std::string verdict;  // "verdict: FAIL (9 passed, 18 failed)"
    // "diagnosis: <what is wrong>"; mistakes that give the same image in one sentence
    // ("diagnosis: A, or B (these give the same image; ...)"); a sentence that no
    // mistake is named; "" when nothing failed a comparison
    std::string diagnosis;
    std::string change;   // "change: <what in the code to change>" (ties: each change, joined by "or"); "" when unknown
    std::string fix;      // the repair search's verified fix or closer edit (fix_text.hpp); "" when none
    std::string seen_in;  // "seen in: 14 of the 18 failing cases: a, b, c and 11 more"

    // The lines in their order (empty ones left out).
    std::vector<std::string> lines() const;
};

StudentAnswer student_answer(const RunReport& r);

// One case as the answer says it, in the terminal's line per case and in every
// format's per-case headline (JUnit's message, Gradescope's bold line): a
// failing case by one short figure ("3021 px off (18.4%), up to 97 LSB"),
// another verdict by its reason; "" when neither says anything. Never a cause:
// the run's diagnosis says that, once.
std::string case_figure(const CaseOutcome& c);

// "FAIL: 3021 px off (18.4%), up to 97 LSB", "TIMEOUT: timed out after 10.0 s", "pass".
std::string case_answer(const CaseOutcome& c);

// A mistake's words where the catalogue has them, else its name made readable
// ("normal not renormalised"): a kebab-case name is for machines only.
std::string mistake_words(const RunReport& r, const std::string& name);

}  // namespace glint
