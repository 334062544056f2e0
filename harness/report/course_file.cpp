#include "report/course_file.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fnmatch.h>
#include <toml++/toml.h>

#include "scene/task.hpp"
#include "util/error.hpp"
#include "util/input_limits.hpp"

namespace glint {

namespace {

int line_of(const toml::node& n) { return int(n.source().begin.line); }

[[noreturn]] void fail_at(const std::string& file, int line, const std::string& message) {
    throw InputError(fmt::format("{}:{}: {}", file, line, message));
}

bool known_visibility(std::string_view v) {
    return v == "visible" || v == "hidden" || v == "after_due_date" || v == "after_published";
}

const char* kVisibilities = "visible, hidden, after_due_date or after_published";

double positive_points(const std::string& file, const toml::node& n, std::string_view key) {
    const auto v = n.value<double>();
    if (!n.is_number() || !v || !std::isfinite(*v) || *v <= 0)
        fail_at(file, line_of(n), fmt::format("{} must be a positive number of points", key));
    return *v;
}

const toml::table& table_at(const std::string& file, const toml::node& n, std::string_view key) {
    const toml::table* t = n.as_table();
    if (!t) fail_at(file, line_of(n), fmt::format("{} must be a table ([{}])", key, key));
    return *t;
}

// The later line wins, so the rules are kept in the order they were written
// (toml++ keeps a table's keys sorted, not in file order).
template <class T>
void sort_by_line(std::vector<std::pair<CoursePattern, T>>& rules) {
    std::stable_sort(rules.begin(), rules.end(), [](const auto& a, const auto& b) { return a.first.line < b.first.line; });
}

template <class T>
const T* last_match(const std::vector<std::pair<CoursePattern, T>>& rules, std::string_view name) {
    const std::string n(name);
    const T* found = nullptr;
    for (const auto& [p, v] : rules)
        if (::fnmatch(p.glob.c_str(), n.c_str(), 0) == 0) found = &v;
    return found;
}

}  // namespace

double CourseFile::total(std::string_view task) const {
    for (const auto& [t, p] : task_points)
        if (t == task) return p;
    return points;
}

double CourseFile::weight(std::string_view case_name) const {
    const double* w = last_match(weights, case_name);
    return w ? *w : 1.0;
}

std::string CourseFile::case_visibility(std::string_view case_name) const {
    const std::string* v = last_match(visibilities, case_name);
    return v ? *v : "visible";
}

bool CourseFile::counts_case(std::string_view case_name) const {
    if (case_name.rfind("project/", 0) == 0) return false;
    const bool* c = last_match(counts, case_name);
    return c ? *c : true;
}

CourseFile parse_course_text(std::string_view text, const std::string& file) {
    toml::table root;
    try {
        root = toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        fail_at(file, int(e.source().begin.line), std::string(e.description()));
    }
    CourseFile c;
    c.file = file;
    bool have_points = false;
    for (const auto& [key, node] : root) {
        const std::string k(key.str());
        if (k == "points") {
            c.points = positive_points(file, node, "points");
            have_points = true;
        } else if (k == "not_applicable") {
            const auto v = node.value<std::string>();
            if (!node.is_string() || (*v != "spread" && *v != "passed"))
                fail_at(file, line_of(node), "not_applicable must be \"spread\" or \"passed\"");
            c.not_applicable = *v == "passed" ? CourseFile::NotApplicable::passed : CourseFile::NotApplicable::spread;
        } else if (k == "results") {
            for (const auto& [rk, rn] : table_at(file, node, "results")) {
                const std::string r(rk.str());
                if (r != "visibility" && r != "stdout_visibility")
                    fail_at(file, line_of(rn), fmt::format("unknown key results.{} (visibility, stdout_visibility)", r));
                const auto v = rn.value<std::string>();
                if (!rn.is_string() || !known_visibility(*v))
                    fail_at(file, line_of(rn), fmt::format("results.{} must be one of {}", r, kVisibilities));
                (r == "visibility" ? c.visibility : c.stdout_visibility) = *v;
            }
        } else if (k == "task") {
            for (const auto& [tk, tn] : table_at(file, node, "task")) {
                const std::string t(tk.str());
                if (!parse_task(t))
                    fail_at(file, line_of(tn), fmt::format("[task.{}]: not one of lambert, gouraud, phong, blinn-phong, flat", t));
                for (const auto& [pk, pn] : table_at(file, tn, "task." + t)) {
                    if (pk.str() != "points")
                        fail_at(file, line_of(pn), fmt::format("unknown key task.{}.{} (points)", t, pk.str()));
                    c.task_points.emplace_back(t, positive_points(file, pn, "task." + t + ".points"));
                }
            }
        } else if (k == "weight") {
            for (const auto& [pk, pn] : table_at(file, node, "weight")) {
                const auto v = pn.value<double>();
                if (!pn.is_number() || !v || !std::isfinite(*v) || *v < 0)
                    fail_at(file, line_of(pn), fmt::format("weight \"{}\" must be a number >= 0", pk.str()));
                c.weights.push_back({{std::string(pk.str()), line_of(pn)}, *v});
            }
        } else if (k == "visibility") {
            for (const auto& [pk, pn] : table_at(file, node, "visibility")) {
                const auto v = pn.value<std::string>();
                if (!pn.is_string() || !known_visibility(*v))
                    fail_at(file, line_of(pn), fmt::format("visibility \"{}\" must be one of {}", pk.str(), kVisibilities));
                c.visibilities.push_back({{std::string(pk.str()), line_of(pn)}, *v});
            }
        } else if (k == "count") {
            for (const auto& [pk, pn] : table_at(file, node, "count")) {
                if (!pn.is_boolean())
                    fail_at(file, line_of(pn), fmt::format("count \"{}\" must be true or false", pk.str()));
                c.counts.push_back({{std::string(pk.str()), line_of(pn)}, *pn.value<bool>()});
            }
        } else {
            fail_at(file, line_of(node),
                    fmt::format("unknown key {} (points, not_applicable, [results], [task.T], [weight], [visibility], [count])", k));
        }
    }
    if (!have_points && c.task_points.empty())
        fail_at(file, 1, "no points: say the total with points = N (or per task with [task.T] points = N)");
    if (!have_points) c.points = 0;  // a task without its own total is then an error when graded (total())
    sort_by_line(c.weights);
    sort_by_line(c.visibilities);
    sort_by_line(c.counts);
    return c;
}

CourseFile load_course_file(const std::filesystem::path& file) {
    return parse_course_text(read_capped_file(file, kMaxCaseBytes, "course file"), file.string());
}

void check_course_task(const CourseFile& course, std::string_view task) {
    if (course.total(task) <= 0)
        throw InputError(fmt::format("{}:1: no points for task {}: add points = N or [task.{}] points = N", course.file,
                                     task, task));
}

double round_points(double p) {
    const double r = std::round(p * 1e4) / 1e4;
    return r == 0 ? 0.0 : r;  // no -0
}

CourseScore score_cases(const CourseFile& course, std::string_view task, const std::vector<CaseForScore>& cases) {
    CourseScore s;
    s.total = course.total(task);
    using Kind = CaseForScore::Kind;
    const bool spread = course.not_applicable == CourseFile::NotApplicable::spread;
    double all = 0, applicable = 0, earned = 0;
    for (const auto& c : cases) {
        CaseScore cs{c.name, course.counts_case(c.name), 0, 0, course.case_visibility(c.name)};
        if (cs.counted) {
            const double w = course.weight(c.name);
            all += w;
            if (c.kind != Kind::not_applicable) applicable += w;
            if (c.kind == Kind::passed || (!spread && c.kind == Kind::not_applicable)) earned += w;
        }
        s.cases.push_back(std::move(cs));
    }
    const double over = spread ? applicable : all;
    if (over <= 0) return s;
    for (size_t i = 0; i < cases.size(); ++i) {
        CaseScore& cs = s.cases[i];
        if (!cs.counted || (spread && cases[i].kind == Kind::not_applicable)) continue;
        cs.max_points = s.total * course.weight(cases[i].name) / over;
        const bool earns = cases[i].kind == Kind::passed || (!spread && cases[i].kind == Kind::not_applicable);
        cs.points = earns ? cs.max_points : 0;
    }
    // As a ratio, not a sum of shares: passing everything is the total exactly.
    s.earned = earned >= over ? s.total : s.total * earned / over;
    return s;
}

}  // namespace glint
