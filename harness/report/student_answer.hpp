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
    std::string verdict;    // "verdict: FAIL (9 passed, 18 failed)"
    std::string diagnosis;  // "diagnosis: <what is wrong>", or a sentence that no mistake is named; "" when nothing
                            // failed a comparison
    std::vector<std::string> candidates;  // the mistakes that explain it equally, in words (no diagnosis named)
    std::string change;                   // "change: <what in the code to change>"; "" when unknown
    std::string fix;      // the repair search's verified fix or closer edit (fix_text.hpp); "" when none
    std::string seen_in;  // "seen in: 14 of the 18 failing cases: a, b, c and 11 more"

    // The lines in their order (empty ones left out).
    std::vector<std::string> lines() const;
};

StudentAnswer student_answer(const RunReport& r);

// A mistake's words where the catalogue has them, else its name made readable
// ("normal not renormalised"): a kebab-case name is for machines only.
std::string mistake_words(const RunReport& r, const std::string& name);

}  // namespace glint
