#pragma once
#include <ostream>

#include "outcome/run_report.hpp"

namespace glint {

// A person's summary. By default what a student reads: what was checked, the
// verdict, the diagnosis in sentences (student_answer.hpp), a line per case,
// a shader's diagnostics and the warnings that point at a real risk; at most
// about ten lines for a passing check. `verbose` (--verbose): everything known,
// per case metrics, stability, fits, pixels, timings and the accounting table.
// Colour only when `colour` (a TTY without NO_COLOR).
void write_text_report(std::ostream& out, const RunReport& report, bool colour, bool verbose = false);
bool colour_wanted(int fd);
// The closing table: per rendered case verdict, errors and stage times, slowest first.
void write_accounting_table(std::ostream& out, const RunReport& report);

}  // namespace glint
