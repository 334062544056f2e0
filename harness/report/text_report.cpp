#include "report/text_report.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include "report/fix_text.hpp"
#include "report/outcome_text.hpp"

namespace glint {

bool colour_wanted(int fd) {
    const char* no_colour = std::getenv("NO_COLOR");
    return ::isatty(fd) && !(no_colour && *no_colour);
}

namespace {

std::string paint(bool colour, const char* code, std::string_view text) {
    return colour ? fmt::format("\033[{}m{}\033[0m", code, text) : std::string(text);
}

const char* verdict_colour(Verdict v) {
    switch (v) {
        case Verdict::passed: return "32";
        case Verdict::failed: return "31;1";
        case Verdict::not_applicable: case Verdict::not_run: return "2";
        case Verdict::error: case Verdict::timed_out: case Verdict::crashed: return "35;1";
    }
    return "0";
}

}  // namespace

void write_accounting_table(std::ostream& out, const RunReport& r) {
    const std::vector<const CaseOutcome*> rows = r.by_total_time();
    if (rows.empty()) return;
    size_t width = 4;
    for (const auto* c : rows) width = std::max(width, c->name.size());
    out << fmt::format("\n  {:<{}}  {:>7}  {:>9}  {:>9}  {:>8}  {:>8}  {:>8}  {:>8}\n", "case", width, "verdict", "max LSB",
                       "RMSE LSB", "failing", "GL ms", "ref ms", "total ms");
    for (const auto* c : rows)
        out << fmt::format("  {:<{}}  {:>7}  {:>9.2f}  {:>9.2f}  {:>7.2f}%  {:>8.2f}  {:>8.2f}  {:>8.2f}\n", c->name, width,
                           verdict_name(c->verdict), c->metrics.max_error, c->metrics.rmse,
                           100.0 * c->metrics.failing_fraction, c->times.render_ms, c->times.reference_ms,
                           c->times.total_ms());
    out << "\n";
}

void write_text_report(std::ostream& out, const RunReport& r, bool colour) {
    out << fmt::format("glint {}{}  [{}]\n", r.command, r.task.empty() ? "" : " --task " + r.task,
                       r.gl.renderer.empty() ? "GL context not reached" : r.gl.renderer + " | " + r.gl.version);
    for (const auto& s : r.shaders) {
        out << fmt::format("shaders {} + {}: GLSL {}, glslang {:.1f} ms, driver compile+link {:.1f} ms{}\n", s.vertex,
                           s.fragment, s.version, s.glslang_ms, s.driver_ms,
                           s.rejected ? paint(colour, "31;1", "  -> shader rejected") : "");
        for (const auto& d : s.diagnostics) out << "  " << d.format() << "\n";
        for (const auto& w : s.warnings) out << "  " << paint(colour, "33", "warning: ") << w << "\n";
        if (!s.cannot_check.empty()) out << "  " << paint(colour, "35;1", "cannot check: ") << s.cannot_check << "\n";
    }
    size_t width = 4;
    for (const auto& c : r.cases) width = std::max(width, c.name.size());
    for (const auto& c : r.cases) {
        const std::string verdict = fmt::format("{:<7}", verdict_name(c.verdict));
        out << "  " << paint(colour, verdict_colour(c.verdict), verdict) << " " << fmt::format("{:<{}}", c.name, width);
        if (c.verdict == Verdict::passed || c.verdict == Verdict::failed) {
            const auto& m = c.metrics;
            out << fmt::format("  max {:5.2f} rmse {:5.2f} p99 {:5.2f} LSB  failing {} ({:.2f}%)  partial {} ({} differ)",
                               m.max_error, m.rmse, m.p99_error, m.failing, 100.0 * m.failing_fraction, m.partial,
                               m.partial_exact_differs);
            if (m.nan_inf) out << fmt::format("  NaN/Inf {}", m.nan_inf);
            out << fmt::format("  | gl {:.1f} ref {:.1f} cmp {:.1f} ms", c.times.render_ms, c.times.reference_ms,
                               c.times.compare_ms);
            if (c.times.diagnose_ms > 0.0) out << fmt::format(" diag {:.1f} ms", c.times.diagnose_ms);
        }
        out << "\n";
        if (c.verdict == Verdict::passed || c.verdict == Verdict::failed)
            out << "        stability: " << stability_text(c.metrics) << "\n";
        if (c.verdict == Verdict::passed && c.variant != "reference")
            out << "        matched accepted variant: " << c.variant << "\n";
        if (c.verdict == Verdict::failed) {
            out << "        figures against the reference; " << closest_variant_text(c) << "\n";
            for (const auto& m : c.explaining)
                out << fmt::format("        explained by: {} (RMSE {:.2f} LSB)\n", m.description, m.rmse);
            if (c.fit) out << "        parameter fit: " << fit_line(*c.fit) << "\n";
        }
        if (!c.reason.empty()) out << "        " << c.reason << "\n";
        for (const auto& w : c.warnings) out << "        " << paint(colour, "33", "warning: ") << w << "\n";
        if (c.verdict == Verdict::failed) {
            for (const auto& p : c.metrics.first_failures)
                out << fmt::format("        pixel ({}, {}) {}: expected ({:.1f}, {:.1f}, {:.1f}) got ({:.0f}, {:.0f}, {:.0f}), "
                                   "error {:.1f} LSB\n",
                                   p.x, p.y, p.coverage, p.expected.r, p.expected.g, p.expected.b, p.actual.r, p.actual.g,
                                   p.actual.b, p.error);
        }
    }
    write_accounting_table(out, r);
    if (const std::string diagnosis = run_diagnosis_text(r); !diagnosis.empty()) {
        const bool named = r.diagnosis && !r.diagnosis->name.empty();
        const std::string prefix = "diagnosis: ";
        if (named) out << paint(colour, "33;1", prefix) << diagnosis.substr(prefix.size()) << "\n";
        else out << diagnosis << "\n";
    }
    if (const std::string fix = fix_text(r); !fix.empty()) out << fix << "\n";
    if (const std::string note = sixteen_bit_text(r); !note.empty()) out << note << "\n";
    size_t failing = 0;
    for (const auto& c : r.cases) failing += is_failure(c.verdict);
    const size_t passed = r.count(Verdict::passed), na = r.count(Verdict::not_applicable);
    const ExitCode code = r.exit_code();
    const std::string_view word = run_verdict_word(r);
    out << fmt::format("{} passed, {} failed", passed, failing);
    if (na) out << fmt::format(", {} not applicable", na);
    out << fmt::format("  ({:.0f} ms)  verdict: {}\n", r.wall_ms, paint(colour, code == ExitCode::pass ? "32;1" : code == ExitCode::cannot_check ? "35;1" : "31;1", word));
}

}  // namespace glint
