#pragma once
#include <ostream>

#include "outcome/run_report.hpp"

namespace glint {

// A person's summary: per case the verdict, metrics and timings; diagnostics
// and warnings; a closing line. Colour only when `colour` (a TTY without NO_COLOR).
void write_text_report(std::ostream& out, const RunReport& report, bool colour);
bool colour_wanted(int fd);
// The closing table: per rendered case verdict, errors and stage times, slowest first.
void write_accounting_table(std::ostream& out, const RunReport& report);

}  // namespace glint
