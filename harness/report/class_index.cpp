#include "report/class_index.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include <fmt/format.h>

#include "report/outcome_text.hpp"

namespace glint {

std::string url_path(const std::vector<std::string>& segments) {
    std::string out;
    for (const auto& s : segments) {
        if (!out.empty()) out += '/';
        for (unsigned char ch : s) {
            if (std::isalnum(ch) || ch == '-' || ch == '.' || ch == '_' || ch == '~') out += char(ch);
            else out += fmt::format("%{:02X}", unsigned(ch));
        }
    }
    return out;
}

namespace {

std::string esc(std::string_view s) { return escape_markup(s); }

const char* verdict_class(const std::string& v) {
    if (v == "pass") return "pass";
    if (v == "fail" || v == "rejected") return "fail";
    return "other";
}

// Most first, then by name: the same page for the same class however it was graded.
std::vector<std::pair<std::string, size_t>> ranked(const std::map<std::string, size_t>& counts) {
    std::vector<std::pair<std::string, size_t>> v(counts.begin(), counts.end());
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    return v;
}

}  // namespace

std::string class_index_html(const std::string& task, const std::vector<ClassRow>& rows) {
    std::map<std::string, size_t> verdicts, diagnoses, failed;
    bool any_points = false;
    for (const auto& r : rows) {
        ++verdicts[r.verdict];
        if (!r.diagnosis.empty()) ++diagnoses[r.diagnosis];
        for (const auto& c : r.failed_cases) ++failed[c];
        any_points = any_points || r.points.has_value();
    }
    std::string h = fmt::format(R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'">
<title>glint grade: {0}</title>
<style>
body {{ font-family: system-ui, sans-serif; margin: 2em; color: #222; }}
table {{ border-collapse: collapse; margin: 0.5em 0 1.5em; }}
th, td {{ border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }}
td.n {{ text-align: right; font-variant-numeric: tabular-nums; }}
.pass {{ color: #176f2c; font-weight: bold; }} .fail {{ color: #b00020; font-weight: bold; }} .other {{ color: #8a4b00; font-weight: bold; }}
.name {{ font-family: ui-monospace, monospace; white-space: pre-wrap; }}
</style></head><body>
<h1>glint grade <code>--task {0}</code>: {1} submissions</h1>
)",
                                esc(task), rows.size());
    h += "<h2 id=\"verdicts\">Verdicts</h2>\n<table><tr><th>verdict</th><th>submissions</th></tr>\n";
    for (const auto& [v, n] : ranked(verdicts))
        h += fmt::format("<tr><td class=\"{}\">{}</td><td class=\"n\">{}</td></tr>\n", verdict_class(v), esc(v), n);
    h += "</table>\n<h2 id=\"diagnoses\">Diagnoses</h2>\n";
    if (diagnoses.empty()) h += "<p>none</p>\n";
    else {
        h += "<table><tr><th>diagnosis</th><th>submissions</th></tr>\n";
        for (const auto& [d, n] : ranked(diagnoses))
            h += fmt::format("<tr><td>{}</td><td class=\"n\">{}</td></tr>\n", esc(d), n);
        h += "</table>\n";
    }
    h += "<h2 id=\"failed-cases\">Cases most often failed</h2>\n";
    if (failed.empty()) h += "<p>none</p>\n";
    else {
        h += "<table><tr><th>case</th><th>submissions failing it</th></tr>\n";
        const auto top = ranked(failed);
        for (size_t i = 0; i < top.size() && i < 15; ++i)
            h += fmt::format("<tr><td><code>{}</code></td><td class=\"n\">{}</td></tr>\n", esc(top[i].first), top[i].second);
        h += "</table>\n";
    }
    h += "<h2 id=\"submissions\">Submissions</h2>\n<table><tr><th>submission</th><th>verdict</th><th>cases</th>"
         "<th>score</th>";
    if (any_points) h += "<th>points</th>";
    h += "<th>diagnosis</th></tr>\n";
    for (const auto& r : rows) {
        const std::string name = r.href.empty()
                                     ? fmt::format("<span class=\"name\">{}</span>", esc(r.name))
                                     : fmt::format("<a class=\"name\" href=\"{}\">{}</a>", esc(r.href), esc(r.name));
        h += fmt::format("<tr><td>{}</td><td class=\"{}\">{}</td><td class=\"n\">{}/{}</td><td class=\"n\">{:.3f}</td>", name,
                         verdict_class(r.verdict), esc(r.verdict), r.cases_passed, r.cases_total, r.score);
        if (any_points)
            h += r.points ? fmt::format("<td class=\"n\">{:.4g} / {:.4g}</td>", r.points->first, r.points->second)
                          : std::string("<td></td>");
        h += fmt::format("<td>{}</td></tr>\n", esc(r.diagnosis));
    }
    h += "</table>\n</body></html>\n";
    return h;
}

}  // namespace glint
