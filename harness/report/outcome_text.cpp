#include "report/outcome_text.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "report/student_answer.hpp"
#include "util/utf8.hpp"

namespace glint {

std::string run_diagnosis_text(const RunReport& r) {
    return student_answer(r).diagnosis;
}

std::string diagnosis_figures_text(const RunReport& r) {
    if (!r.ran_cases() || !r.diagnosis || r.diagnosis->name.empty()) return "";
    const Diagnosis& d = *r.diagnosis;
    std::string out = fmt::format("diagnosis figures: {}: RMSE {:.2f} LSB against this mistake, {:.2f} LSB against "
                                  "the closest accepted formulation",
                                  d.name, d.rmse, d.closest_variant_rmse);
    if (!d.also_possible.empty()) out += fmt::format("; also explained by: {}", fmt::join(d.also_possible, ", "));
    return out;
}

bool names_closest_variant(const CaseOutcome& c) { return !c.variant.empty() && c.variant != "reference"; }

std::string run_counts_text(const RunReport& r) {
    size_t failing = 0;
    for (const auto& c : r.cases) failing += is_failure(c.verdict);
    std::string out = fmt::format("{} passed, {} failed", r.count(Verdict::passed), failing);
    if (const size_t na = r.count(Verdict::not_applicable)) out += fmt::format(", {} not applicable", na);
    return out;
}

std::string fit_line(const ParameterFit& fit) {
    std::string out;
    for (const auto& p : fit.parameters) {
        if (!out.empty()) out += ", ";
        const std::string_view name = parameter_name(p.parameter);
        out += p.parameter == Parameter::shininess ? fmt::format("{} {:.3g} (case {:.3g})", name, p.fitted, p.expected)
                                                   : fmt::format("{} {:.3f} (case {:.3f})", name, p.fitted, p.expected);
        if (!p.determined) out += " undetermined";
    }
    out += fmt::format("; residual {:.2f} LSB", fit.rmse);
    if (!fit.explains) return out + "; does not explain the image";
    const std::string what = fit.text();
    // Explained with no parameter off: the fitted pixels are the case's own
    // shading, so whatever fails lies where the fit does not look.
    return out + (what.empty() ? "; the fitted pixels show the case's own parameters" : "; explains the image: " + what);
}

std::string closest_variant_text(const CaseOutcome& c) {
    return fmt::format("closest accepted formulation: {} (RMSE {:.2f} LSB, {:.2f}% failing)", c.variant,
                       c.closest_variant_rmse, 100.0 * c.closest_variant_failing_fraction);
}

namespace {

bool compared(const CaseOutcome& c) { return c.verdict == Verdict::passed || c.verdict == Verdict::failed; }

}  // namespace

std::string case_details(const CaseOutcome& c, bool causes) {
    std::string out = fmt::format("verdict: {}\n", verdict_name(c.verdict));
    if (!c.description.empty()) out += "case: " + c.description + "\n";
    if (!c.reason.empty()) out += "reason: " + c.reason + "\n";
    if (compared(c)) {
        const auto& m = c.metrics;
        if (c.verdict == Verdict::passed)
            out += "matched: " + (c.variant.empty() ? std::string("reference") : c.variant) + "\n";
        else if (causes && names_closest_variant(c))
            out += closest_variant_text(c) + "\n";
        if (causes) {
            for (const auto& e : c.explaining)
                out += fmt::format("explained by: {} (RMSE {:.2f} LSB)\n", e.description, e.rmse);
            if (c.fit) out += "parameter fit: " + fit_line(*c.fit) + "\n";
        }
        if (c.verdict == Verdict::failed) out += "error figures below: against the reference formulation\n";
        out += fmt::format("error: max {:.2f}, RMSE {:.2f}, p99 {:.2f} LSB (tolerance {:.2f} LSB)\n", m.max_error,
                           m.rmse, m.p99_error, c.tolerance.lsb);
        out += fmt::format("failing pixels: {} of {} ({:.2f}%), {} fully covered\n", m.failing, m.pixels,
                           100.0 * m.failing_fraction, m.full_failing);
        out += fmt::format("partial-coverage pixels: {} ({} differ from exact coverage)\n", m.partial,
                           m.partial_exact_differs);
        if (m.nan_inf) out += fmt::format("NaN/Inf pixels: {}\n", m.nan_inf);
        out += "stability: " + stability_text(m) + "\n";
        if (c.reference_drift) out += fmt::format("reference drift: {} pixels\n", *c.reference_drift);
        for (const auto& p : m.first_failures)
            out += fmt::format("pixel ({}, {}) {}: expected ({:.1f}, {:.1f}, {:.1f}) got ({:.0f}, {:.0f}, {:.0f}), "
                               "error {:.1f} LSB\n",
                               p.x, p.y, p.coverage, p.expected.r, p.expected.g, p.expected.b, p.actual.r,
                               p.actual.g, p.actual.b, p.error);
        const auto& t = c.times;
        out += fmt::format("timings: render {:.1f} ms, reference {:.1f} ms, compare {:.1f} ms, diagnose {:.1f} ms\n",
                           t.render_ms, t.reference_ms, t.compare_ms, t.diagnose_ms);
    }
    for (const auto& f : c.sanitizer)
        out += fmt::format("sanitizer: {} at {}{} px, {} of them decided by it\n", f.operation, f.file,
                           f.line > 0 ? fmt::format(":{}: ", f.line) : ": ", f.pixels, f.decided);
    for (const auto& w : c.warnings) out += "warning: " + w + "\n";
    for (const auto& n : c.notes) out += "note: " + n + "\n";
    return out;
}

std::string shader_details(const ShaderReport& s) {
    std::string out = fmt::format("shaders {} + {}: GLSL {}{}\n", s.vertex, s.fragment, s.version,
                                  s.rejected ? ", rejected" : "");
    for (const auto& d : s.diagnostics) out += d.format() + "\n";
    for (const auto& w : s.warnings) out += "warning: " + w + "\n";
    return out;
}

std::string first_shader_error(const RunReport& r) {
    for (const auto& s : r.shaders) {
        if (!s.rejected) continue;
        for (const auto& d : s.diagnostics) {
            if (d.severity != "error") continue;
            std::string where = d.file.empty() ? "" : d.line > 0 ? fmt::format("{}:{}: ", d.file, d.line) : d.file + ": ";
            return where + d.message;
        }
        return "shader rejected";
    }
    return "";
}

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

bool allowed(char32_t cp) {
    if (cp == '\t' || cp == '\n' || cp == '\r') return true;
    if (cp < 0x20 || (cp >= 0x7F && cp <= 0x9F)) return false;
    return cp != 0xFFFE && cp != 0xFFFF;
}

}  // namespace

std::string sanitise_text(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (size_t i = 0; i < s.size();) {
        char32_t cp = 0;
        const size_t n = utf8_sequence(s, i, cp);
        if (n == 0) {
            out += kReplacement;
            ++i;
            continue;
        }
        if (allowed(cp))
            out.append(s.substr(i, n));
        else
            out += kReplacement;
        i += n;
    }
    return out;
}

std::string escape_markup(std::string_view s) {
    const std::string clean = sanitise_text(s);
    std::string out;
    out.reserve(clean.size() + clean.size() / 8);
    for (char ch : clean) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += ch;
        }
    }
    return out;
}

}  // namespace glint
