#include "report/text_report.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include "report/outcome_text.hpp"
#include "report/student_answer.hpp"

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

namespace {

// Today's whole account, for --verbose, summary.txt and JUnit's system-out.
// NOLINTNEXTLINE(readability-function-size): the whole account, line by line in the order it prints
void write_verbose_report(std::ostream& out, const RunReport& r, bool colour) {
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
            out << "        figures against the reference" << (names_closest_variant(c) ? "; " + closest_variant_text(c) : "")
                << "\n";
            for (const auto& m : c.explaining)
                out << fmt::format("        explained by: {} (RMSE {:.2f} LSB)\n", m.description, m.rmse);
            if (c.fit) out << "        parameter fit: " << fit_line(*c.fit) << "\n";
        }
        if (!c.reason.empty()) out << "        " << c.reason << "\n";
        for (const auto& w : c.warnings) out << "        " << paint(colour, "33", "warning: ") << w << "\n";
        for (const auto& n : c.notes) out << "        note: " << n << "\n";
        if (c.verdict == Verdict::failed) {
            for (const auto& p : c.metrics.first_failures)
                out << fmt::format("        pixel ({}, {}) {}: expected ({:.1f}, {:.1f}, {:.1f}) got ({:.0f}, {:.0f}, {:.0f}), "
                                   "error {:.1f} LSB\n",
                                   p.x, p.y, p.coverage, p.expected.r, p.expected.g, p.expected.b, p.actual.r, p.actual.g,
                                   p.actual.b, p.error);
        }
    }
    write_accounting_table(out, r);
    const StudentAnswer answer = student_answer(r);
    for (const auto& line : answer.lines()) {
        if (line == answer.verdict) continue;  // the closing line says it
        if (line == answer.diagnosis && r.diagnosis && !r.diagnosis->name.empty())
            out << paint(colour, "33;1", "diagnosis: ") << line.substr(std::string_view("diagnosis: ").size()) << "\n";
        else
            out << line << "\n";
    }
    if (const std::string figures = diagnosis_figures_text(r); !figures.empty()) out << figures << "\n";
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

constexpr size_t kWarningLines = 3;  // the default text's warnings; the rest under --verbose

// A warning's kind: its text with the numbers left out ("raw fragColor: # px with alpha != 1").
std::string warning_kind(std::string_view w) {
    std::string out;
    for (size_t i = 0; i < w.size(); ++i) {
        const bool digit = w[i] >= '0' && w[i] <= '9';
        if (!digit) out += w[i];
        else if (out.empty() || out.back() != '#') out += '#';
    }
    return out;
}

// Each kind of warning once, with the cases it came from: a hard-coded light
// or alpha 0 warns on every case, with a different count of pixels in each.
std::vector<std::string> distinct_warnings(const RunReport& r) {
    std::vector<std::string> out;
    for (const auto& s : r.shaders)
        for (const auto& w : s.warnings) out.push_back(w);
    struct Kind {
        std::string key, first_text, first_case;
        size_t cases = 0;
    };
    std::vector<Kind> kinds;
    for (const auto& c : r.cases)
        for (const auto& w : c.warnings) {
            const std::string key = warning_kind(w);
            auto it = std::find_if(kinds.begin(), kinds.end(), [&](const Kind& k) { return k.key == key; });
            if (it == kinds.end()) kinds.push_back({key, w, c.name, 1});
            else ++it->cases;
        }
    for (const auto& k : kinds)
        out.push_back(k.cases == 1 ? k.first_case + ": " + k.first_text
                                   : fmt::format("{} and {} more cases: {}", k.first_case, k.cases - 1, k.first_text));
    return out;
}

std::string checked_line(const RunReport& r) {
    std::string what;
    for (const auto& s : r.shaders) what += (what.empty() ? "" : "; ") + s.vertex + " + " + s.fragment;
    const std::string task = r.task.empty() ? "" : " --task " + r.task;
    if (what.empty()) return fmt::format("glint {}{}: {} cases", r.command, task, r.cases.size());
    if (r.cases.empty()) return fmt::format("glint {}{}: {}", r.command, task, what);  // rejected before any case
    return fmt::format("glint {}{}: {} against {} case{}", r.command, task, what, r.cases.size(),
                       r.cases.size() == 1 ? "" : "s");
}

// What a student reads: what was checked, the answer, a line per case when a
// case did not pass (a passing check stays within about ten lines).
void write_student_report(std::ostream& out, const RunReport& r, bool colour) {
    out << checked_line(r) << "\n";
    const StudentAnswer answer = student_answer(r);
    const ExitCode code = r.exit_code();
    const char* verdict_paint = code == ExitCode::pass ? "32;1" : code == ExitCode::cannot_check ? "35;1" : "31;1";
    for (const auto& line : answer.lines()) {
        if (line == answer.verdict)
            out << paint(colour, verdict_paint, line) << "\n";
        else if (line == answer.diagnosis && r.diagnosis && !r.diagnosis->name.empty())
            out << paint(colour, "33;1", "diagnosis: ") << line.substr(std::string_view("diagnosis: ").size()) << "\n";
        else
            out << line << "\n";
    }
    // A rejected shader's messages are the answer: every one of them, as the compiler gave them.
    for (const auto& s : r.shaders) {
        if (!s.rejected && s.cannot_check.empty()) continue;
        for (const auto& d : s.diagnostics) out << "  " << d.format() << "\n";
        if (!s.cannot_check.empty()) out << paint(colour, "35;1", "cannot check: ") << s.cannot_check << "\n";
    }
    if (const std::string note = sixteen_bit_text(r); !note.empty()) out << note << "\n";
    const std::vector<std::string> warnings = distinct_warnings(r);
    for (size_t i = 0; i < std::min(warnings.size(), kWarningLines); ++i)
        out << paint(colour, "33", "warning: ") << warnings[i] << "\n";
    if (warnings.size() > kWarningLines)
        out << fmt::format("and {} more warnings (--verbose)\n", warnings.size() - kWarningLines);
    if (!r.ran_cases()) return;

    const bool all_passed = std::all_of(r.cases.begin(), r.cases.end(), [](const CaseOutcome& c) {
        return c.verdict == Verdict::passed || c.verdict == Verdict::not_applicable;
    });
    if (all_passed) {
        // Only the not-applicable cases need a word: why they did not count.
        std::vector<std::string> reasons;
        for (const auto& c : r.cases)
            if (c.verdict == Verdict::not_applicable &&
                std::find(reasons.begin(), reasons.end(), c.reason) == reasons.end())
                reasons.push_back(c.reason);
        for (size_t i = 0; i < std::min<size_t>(reasons.size(), 2); ++i) out << "not applicable: " << reasons[i] << "\n";
        return;
    }
    size_t width = 4;
    for (const auto& c : r.cases) width = std::max(width, c.name.size());
    out << "\n";
    for (const auto& c : r.cases) {
        const std::string verdict = fmt::format("{:<7}", verdict_name(c.verdict));
        const std::string figure = case_figure(c);
        out << "  " << paint(colour, verdict_colour(c.verdict), verdict) << " "
            << (figure.empty() ? c.name : fmt::format("{:<{}}  {}", c.name, width, figure)) << "\n";
    }
    out << "every figure per case: --verbose (or --json FILE, --report DIR)\n";
}

}  // namespace

void write_text_report(std::ostream& out, const RunReport& r, bool colour, bool verbose) {
    if (verbose) write_verbose_report(out, r, colour);
    else write_student_report(out, r, colour);
}

}  // namespace glint
