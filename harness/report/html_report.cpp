#include "report/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "report/fix_text.hpp"
#include "report/outcome_text.hpp"
#include "report/student_answer.hpp"
#include "util/atomic_file.hpp"
#include "util/base64.hpp"

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string esc(std::string_view s) { return escape_markup(s); }

// The file's bytes, or nothing when it cannot be read (the figure is then left
// out, as for an image the child never wrote).
std::optional<std::string> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return std::nullopt;
    return bytes;
}

const char* badge_class(Verdict v) {
    switch (v) {
        case Verdict::passed: return "pass";
        case Verdict::failed: return "fail";
        case Verdict::not_applicable: case Verdict::not_run: return "skip";
        case Verdict::error: case Verdict::timed_out: case Verdict::crashed: return "crash";
    }
    return "skip";
}

std::string badge(Verdict v) {
    return fmt::format("<span class=\"badge {}\">{}</span>", badge_class(v), esc(verdict_name(v)));
}

// Failing cases first (those with images and numbers before those the check
// never reached), then passing ones, then those that do not apply.
int rank(Verdict v) {
    switch (v) {
        case Verdict::failed: case Verdict::timed_out: case Verdict::crashed: case Verdict::error: return 0;
        case Verdict::not_run: return 1;
        case Verdict::passed: return 2;
        case Verdict::not_applicable: return 3;
    }
    return 3;
}

bool compared(const CaseOutcome& c) { return c.verdict == Verdict::passed || c.verdict == Verdict::failed; }

std::string anchor_id(const std::string& name, size_t index) {
    std::string id = "case-";
    for (unsigned char ch : name) id += std::isalnum(ch) ? char(std::tolower(ch)) : '-';
    return id + "-" + std::to_string(index);
}

const char* kStyle = R"css(
:root { --pass: #1a7f37; --fail: #cf222e; --crash: #8250df; --skip: #8c959f; --muted: #59636e; --line: #d0d7de; }
* { box-sizing: border-box; }
body { font: 14px/1.45 "DejaVu Sans", "Segoe UI", system-ui, sans-serif; margin: 0; background: #f6f8fa; color: #1f2328; }
header { background: #fff; border-bottom: 1px solid var(--line); padding: 16px 24px; }
main { padding: 8px 24px 32px; max-width: 1280px; }
h1 { font-size: 20px; margin: 0 0 8px; font-weight: 600; }
h2 { font-size: 16px; margin: 24px 0 8px; }
h3 { font-size: 15px; margin: 0; font-weight: 600; }
code, pre, .mono { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 12.5px; }
.badge { display: inline-block; min-width: 52px; text-align: center; padding: 1px 8px; border-radius: 10px;
         font-weight: 600; font-size: 12px; color: #fff; vertical-align: 1px; }
.badge.pass { background: var(--pass); } .badge.fail { background: var(--fail); }
.badge.crash { background: var(--crash); } .badge.skip { background: var(--skip); }
.verdict { font-size: 16px; padding: 2px 14px; margin-left: 8px; }
.diagnosis { font-size: 15px; margin: 8px 0; padding: 8px 12px; background: #fff8c5; border: 1px solid #e4c461;
             border-radius: 6px; }
.advice { font-size: 15px; margin: 8px 0; padding: 8px 12px; background: #eef6ff; border: 1px solid #9cc3ee; border-radius: 6px; }
.diagnosis.none { background: #f6f8fa; border-color: var(--line); }
.fix { margin: 8px 0; padding: 8px 12px; background: #fff; border: 1px solid var(--line); border-radius: 6px; }
.fix pre { margin: 2px 0; font-size: 13px; } .fix .del { background: #ffebe9; } .fix .add { background: #dafbe1; }
.meta { color: var(--muted); margin: 4px 0 0; }
.box { background: #fff; border: 1px solid var(--line); border-radius: 8px; padding: 12px 16px; margin: 12px 0; }
.box.failing { border-left: 4px solid var(--fail); }
.box.broken { border-left: 4px solid var(--crash); }
.diags { list-style: none; padding: 0; margin: 8px 0 0; }
.diags li { margin: 0 0 8px; }
.diags .error { color: var(--fail); font-weight: 600; }
.diags .warning { color: #9a6700; font-weight: 600; }
pre.src { margin: 2px 0 0 16px; padding: 4px 8px; background: #f6f8fa; border: 1px solid var(--line); border-radius: 4px;
          white-space: pre-wrap; overflow-wrap: anywhere; }
table { border-collapse: collapse; background: #fff; }
table.summary { width: 100%; border: 1px solid var(--line); }
th, td { text-align: left; padding: 4px 10px; border-bottom: 1px solid #eaeef2; vertical-align: top; }
th { background: #f6f8fa; font-weight: 600; font-size: 12.5px; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.case-head { display: flex; gap: 10px; align-items: baseline; flex-wrap: wrap; margin-bottom: 8px; }
.case-head .desc { color: var(--muted); }
.case-body { display: flex; gap: 24px; flex-wrap: wrap; align-items: flex-start; }
.images { display: flex; gap: 12px; flex-wrap: wrap; }
figure { margin: 0; }
figure img { display: block; width: 240px; height: auto; image-rendering: pixelated; background: #000;
             border: 1px solid var(--line); }
figcaption { font-size: 12px; color: var(--muted); text-align: center; margin-top: 2px; }
dl.numbers { display: grid; grid-template-columns: max-content minmax(0, 1fr); gap: 3px 14px; margin: 0;
             flex: 1 1 420px; }
dl.numbers dt { color: var(--muted); }
dl.numbers dd { margin: 0; overflow-wrap: anywhere; }
.warn { color: #9a6700; }
details { margin-top: 8px; }
summary { cursor: pointer; color: var(--muted); }
table.pixels { margin-top: 4px; }
table.pixels th, table.pixels td { padding: 1px 10px; font-size: 12px; white-space: nowrap; }
.legend { display: flex; gap: 16px; flex-wrap: wrap; color: var(--muted); font-size: 12.5px; }
.swatch { display: inline-block; width: 12px; height: 12px; border: 1px solid #0003; vertical-align: -1px; margin-right: 4px; }
footer { color: var(--muted); font-size: 12px; margin-top: 24px; }
)css";

void write_diagnostic(std::string& h, const Diagnostic& d) {
    std::string where;
    if (!d.file.empty()) where = d.line > 0 ? fmt::format("{}:{}: ", d.file, d.line) : d.file + ": ";
    const std::string sev = d.severity == "error" ? "error" : "warning";
    h += fmt::format("<li><code>{}<span class=\"{}\">{}</span>: {}</code> <span class=\"meta\">({})</span>", esc(where),
                     sev, esc(d.severity), esc(d.message), esc(d.origin));
    if (!d.quoted.empty()) h += fmt::format("<pre class=\"src\">{:>4} | {}</pre>", d.line, esc(d.quoted));
    // What the student may have meant (shader/compile_hints.hpp), as the terminal shows it under the message.
    if (!d.hint.empty()) h += "<p class=\"hint\">hint: " + esc(d.hint) + "</p>";
    h += "</li>\n";
}

void write_shaders(std::string& h, const RunReport& r) {
    for (const auto& s : r.shaders) {
        h += fmt::format("<section class=\"box{}\">\n<h3>{}Shaders <code>{}</code> + <code>{}</code></h3>\n",
                         s.rejected ? " broken" : "", s.rejected ? "<span class=\"badge crash\">rejected</span> " : "",
                         esc(s.vertex), esc(s.fragment));
        h += fmt::format("<p class=\"meta\">GLSL {} · glslang {:.1f} ms · driver compile+link {:.1f} ms</p>\n",
                         esc(s.version), s.glslang_ms, s.driver_ms);
        if (!s.diagnostics.empty() || !s.warnings.empty()) {
            h += "<ul class=\"diags\">\n";
            for (const auto& d : s.diagnostics) write_diagnostic(h, d);
            for (const auto& w : s.warnings)
                h += "<li><span class=\"warning\">warning</span>: " + esc(w) + "</li>\n";
            h += "</ul>\n";
        }
        h += "</section>\n";
    }
}

void write_summary_table(std::string& h, const std::vector<const CaseOutcome*>& cases,
                         const std::vector<std::string>& ids) {
    h += "<table class=\"summary\">\n<tr><th>verdict</th><th>case</th><th>max</th><th>RMSE</th><th>p99</th>"
         "<th>failing px</th><th>variant / explained by</th></tr>\n";
    for (size_t i = 0; i < cases.size(); ++i) {
        const CaseOutcome& c = *cases[i];
        h += fmt::format("<tr><td>{}</td><td><a href=\"#{}\">{}</a></td>", badge(c.verdict), ids[i], esc(c.name));
        if (compared(c)) {
            const auto& m = c.metrics;
            h += fmt::format("<td class=\"num\">{:.2f}</td><td class=\"num\">{:.2f}</td><td class=\"num\">{:.2f}</td>"
                             "<td class=\"num\">{} ({:.2f}%)</td>",
                             m.max_error, m.rmse, m.p99_error, m.failing, 100.0 * m.failing_fraction);
            std::string note;
            if (c.verdict == Verdict::passed) note = c.variant.empty() ? "reference" : c.variant;
            for (const auto& e : c.explaining) note += (note.empty() ? "" : ", ") + e.description;
            h += "<td>" + esc(note) + "</td>";
        } else {
            h += "<td colspan=\"5\" class=\"meta\">" + esc(c.reason) + "</td>";
        }
        h += "</tr>\n";
    }
    h += "</table>\n";
}

void row(std::string& h, std::string_view term, const std::string& html_value) {
    h += fmt::format("<dt>{}</dt><dd>{}</dd>\n", esc(term), html_value);
}

// NOLINTNEXTLINE(readability-function-size): one case's section, in the order the page shows it
void write_case(std::string& h, const CaseOutcome& c, const std::string& id, const fs::path& dir) {
    h += fmt::format("<section class=\"box{}\" id=\"{}\">\n<div class=\"case-head\">{}<h3>{}</h3>",
                     c.verdict == Verdict::failed ? " failing" : is_failure(c.verdict) ? " broken" : "", id,
                     badge(c.verdict), esc(c.name));
    if (!c.description.empty()) h += "<span class=\"desc\">" + esc(c.description) + "</span>";
    h += "</div>\n<div class=\"case-body\">\n";

    // The images exist only where the isolated child rendered and wrote them.
    // Each is embedded as a data: URI, so the page alone (moved, mailed,
    // attached to a Gradescope result) still shows them.
    static const std::pair<const char*, const char*> kImages[] = {
        {"result.png", "student's shader"}, {"reference.png", "CPU reference"}, {"error.png", "error map"},
        // --cross-check browser, where Chromium and llvmpipe disagree away from edges.
        {"browser.png", "same shader, Chromium WebGL 2"}, {"browser-diff.png", "Chromium vs llvmpipe"}};
    std::string figures;
    if (compared(c)) {
        for (const auto& [file, caption] : kImages) {
            std::error_code ec;
            if (!fs::is_regular_file(dir / c.name / file, ec)) continue;
            const auto png = read_bytes(dir / c.name / file);
            if (!png) continue;
            figures += fmt::format("<figure><img src=\"data:image/png;base64,{}\" alt=\"{}: {}\"><figcaption>{}"
                                   "</figcaption></figure>\n",
                                   encode_base64(*png), esc(c.name), caption, caption);
        }
    }
    if (!figures.empty()) h += "<div class=\"images\">\n" + figures + "</div>\n";

    h += "<dl class=\"numbers\">\n";
    if (!c.reason.empty()) row(h, c.verdict == Verdict::not_applicable ? "not applicable" : "reason", esc(c.reason));
    if (compared(c)) {
        const auto& m = c.metrics;
        if (c.verdict == Verdict::passed) {
            row(h, "matched", esc(c.variant.empty() ? "reference" : c.variant));
        } else {
            if (names_closest_variant(c))
                row(h, "closest accepted", fmt::format("{} <span class=\"meta\">(RMSE {:.2f} LSB, {:.2f}% failing; the "
                                                   "figures below are against the reference)</span>",
                                                   esc(c.variant), c.closest_variant_rmse,
                                                   100.0 * c.closest_variant_failing_fraction));
            std::string explained;
            for (const auto& e : c.explaining)
                explained += fmt::format("<div>{} <span class=\"meta\">({}, RMSE {:.2f} LSB)</span></div>",
                                         esc(e.description), esc(e.name), e.rmse);
            row(h, "explained by", explained.empty() ? "<span class=\"meta\">no known mistake</span>" : explained);
            if (c.fit) row(h, "fitted parameters", esc(fit_line(*c.fit)));
        }
        row(h, "error (LSB)", fmt::format("max <b>{:.2f}</b> · RMSE <b>{:.2f}</b> · p99 <b>{:.2f}</b> "
                                          "<span class=\"meta\">(tolerance {:.2f})</span>",
                                          m.max_error, m.rmse, m.p99_error, c.tolerance.lsb));
        row(h, "failing pixels", fmt::format("<b>{}</b> of {} ({:.2f}%) · {} fully covered", m.failing, m.pixels,
                                             100.0 * m.failing_fraction, m.full_failing));
        row(h, "partial coverage", fmt::format("{} pixels, {} differ from exact coverage", m.partial,
                                               m.partial_exact_differs));
        if (m.nan_inf) row(h, "NaN / Inf", fmt::format("<b>{}</b> pixels", m.nan_inf));
        row(h, "stability", esc(stability_text(m)));
        if (c.reference_drift) row(h, "reference drift", fmt::format("{} pixels", *c.reference_drift));
        const auto& t = c.times;
        std::string timing = fmt::format("render {:.1f} · reference {:.1f} · compare {:.1f}", t.render_ms,
                                         t.reference_ms, t.compare_ms);
        if (t.diagnose_ms > 0.0) timing += fmt::format(" · diagnose {:.1f}", t.diagnose_ms);
        row(h, "timings (ms)", timing);
    }
    for (const auto& f : c.sanitizer)
        row(h, "sanitizer", esc(fmt::format("{} at {}{} px, {} of them decided by it", f.operation, f.file,
                                            f.line > 0 ? fmt::format(":{}: ", f.line) : ": ", f.pixels, f.decided)));
    for (const auto& w : c.warnings) row(h, "warning", "<span class=\"warn\">" + esc(w) + "</span>");
    for (const auto& n : c.notes) row(h, "note", "<span class=\"meta\">" + esc(n) + "</span>");
    h += "</dl>\n</div>\n";
    if (c.verdict == Verdict::failed && !c.metrics.first_failures.empty()) {
        const auto& pixels = c.metrics.first_failures;
        h += fmt::format("<details><summary>first {} failing pixels</summary>\n<table class=\"pixels mono\">"
                         "<tr><th>x, y</th><th>coverage</th><th>expected (0..255)</th><th>got</th><th>error (LSB)</th></tr>\n",
                         pixels.size());
        for (const auto& p : pixels)
            h += fmt::format("<tr><td>{}, {}</td><td>{}</td><td>{:.1f} {:.1f} {:.1f}</td><td>{:.0f} {:.0f} {:.0f}</td>"
                             "<td class=\"num\">{:.1f}</td></tr>\n",
                             p.x, p.y, esc(p.coverage), p.expected.r, p.expected.g, p.expected.b, p.actual.r,
                             p.actual.g, p.actual.b, p.error);
        h += "</table></details>\n";
    }
    h += "</section>\n";
}

}  // namespace

std::string html_report(const RunReport& r, const fs::path& dir) {
    const std::string title = "glint " + r.command + (r.task.empty() ? "" : " --task " + r.task);
    const std::string_view word = run_verdict_word(r);
    const Verdict word_class = r.exit_code() == ExitCode::pass ? Verdict::passed : r.any_rejected() ? Verdict::crashed : Verdict::failed;

    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    // Nothing loads, not even a file beside the page: the images are data:
    // URIs in it. No script runs.
    h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
         "style-src 'unsafe-inline'; script-src 'none'\">\n";
    h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    h += fmt::format("<title>{}: {}</title>\n<style>{}</style>\n</head>\n<body>\n", esc(title), esc(word), kStyle);

    h += fmt::format("<header>\n<h1>{}<span class=\"badge verdict {}\" id=\"verdict\">{}</span></h1>\n", esc(title),
                     badge_class(word_class), esc(word));
    const std::string diagnosis = run_diagnosis_text(r);
    if (r.any_rejected())
        h += "<p class=\"diagnosis\" id=\"diagnosis\">The shaders were rejected, so no case ran: " +
             esc(first_shader_error(r)) + "</p>\n";
    else if (r.any_cannot_check())
        h += "<p class=\"diagnosis\" id=\"diagnosis\">No case ran: " + esc(cannot_check_text(r)) + "</p>\n";
    else if (!diagnosis.empty()) {
        // The student's answer first: what is wrong, what to change, where it shows (student_answer.hpp).
        const StudentAnswer answer = student_answer(r);
        const bool named = r.diagnosis && !r.diagnosis->name.empty();
        h += fmt::format("<p class=\"diagnosis{}\" id=\"diagnosis\">{}</p>\n", named ? "" : " none", esc(diagnosis));
        if (!answer.change.empty()) h += "<p class=\"advice\" id=\"advice\">" + esc(answer.change) + "</p>\n";
        if (!answer.seen_in.empty()) h += "<p class=\"meta\" id=\"seen-in\">" + esc(answer.seen_in) + "</p>\n";
        if (const std::string figures = diagnosis_figures_text(r); !figures.empty())
            h += "<p class=\"meta\" id=\"diagnosis-figures\">" + esc(figures) + "</p>\n";
    }
    // The repair search's verified fix (or closer edit) as a diff of the student's lines.
    if (r.repair && (r.repair->fix || r.repair->closer)) {
        const RepairCandidate& c = r.repair->fix ? *r.repair->fix : *r.repair->closer;
        h += fmt::format("<div class=\"fix\" id=\"{}\"><p>{}</p>\n", r.repair->fix ? "fix" : "closer", esc(fix_text(r)));
        for (const RepairChange& ch : c.changes)
            h += fmt::format("<pre>{}:{}</pre><pre class=\"del\">- {}</pre><pre class=\"add\">+ {}</pre>\n", esc(ch.file),
                             ch.line, esc(ch.before), esc(ch.after));
        h += "</div>\n";
    }
    h += fmt::format("<p class=\"meta\">{} · {:.0f} ms · {}</p>\n", esc(run_counts_text(r)), r.wall_ms,
                     esc(r.gl.renderer.empty() ? "GL context not reached" : r.gl.renderer + " | " + r.gl.version));
    if (const std::string note = sixteen_bit_text(r); !note.empty())
        h += "<p class=\"meta\" id=\"at-16-bits\">" + esc(note) + "</p>\n";
    h += "</header>\n<main>\n";

    write_shaders(h, r);

    std::vector<const CaseOutcome*> cases;
    for (const auto& c : r.cases) cases.push_back(&c);
    std::stable_sort(cases.begin(), cases.end(),
                     [](const CaseOutcome* a, const CaseOutcome* b) { return rank(a->verdict) < rank(b->verdict); });
    std::vector<std::string> ids;
    for (size_t i = 0; i < cases.size(); ++i) ids.push_back(anchor_id(cases[i]->name, i));

    if (!cases.empty()) {
        h += "<h2>Cases</h2>\n";
        write_summary_table(h, cases, ids);
        for (size_t i = 0; i < cases.size(); ++i) write_case(h, *cases[i], ids[i], dir);
        h += "<div class=\"legend\"><span>error map:</span>"
             "<span><span class=\"swatch\" style=\"background:#2a2a2a\"></span>within tolerance (dimmed image)</span>"
             "<span><span class=\"swatch\" style=\"background:#2a2a66\"></span>within tolerance, partial coverage</span>"
             "<span><span class=\"swatch\" style=\"background:linear-gradient(90deg,#ff0000,#ffff00)\"></span>"
             "beyond tolerance, from just over it to 64 LSB and more</span>"
             "<span><span class=\"swatch\" style=\"background:#ff00ff\"></span>NaN / Inf</span></div>\n";
    }
    h += "<footer>Errors in LSB (1/255 of the 8-bit canvas). Written by glint.</footer>\n</main>\n</body>\n</html>\n";
    return h;
}

void write_html_report(const fs::path& dir, const RunReport& report) {
    write_file_atomically(dir / "index.html", html_report(report, dir));
}

}  // namespace glint
