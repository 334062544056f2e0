#include "repair/repair_search.hpp"

#include <algorithm>
#include <set>
#include <tuple>
#include <stdexcept>

#include <fmt/format.h>

#include "diagnose/material_parameter.hpp"
#include "repair/repair_candidates.hpp"
#include "run/case_runner.hpp"
#include "run/shader_under_test.hpp"
#include "util/stopwatch.hpp"

namespace glint {
namespace {

// The kinds to try first: what the diagnosis says undoes its mistake, then
// what undoes the fit's deviations, then the rest.
// `diagnosis`: the run's own (GroupRun::diagnosis), never a second one.
std::vector<RepairEdit> kind_order(const std::optional<Diagnosis>& diagnosis, const std::vector<CaseOutcome>& outcomes) {
    std::vector<RepairEdit> order;
    const auto add = [&](RepairEdit e) {
        if (std::find(order.begin(), order.end(), e) == order.end()) order.push_back(e);
    };
    if (diagnosis) {
        for (RepairEdit e : diagnosis->undone_by) add(e);
        for (const auto& [p, ratio] : diagnosis->fit_ratios)
            for (RepairEdit e : words_of(deviation_of(p, ratio)).undone_by) add(e);
    }
    // An undefined operation of the student's own that decides pixels (the
    // sanitizer's finding: pow of a negative base, sqrt or log of one): the
    // clamp that takes its argument out of the undefined range comes next.
    for (const auto& c : outcomes)
        for (const auto& f : c.sanitizer)
            if (f.decided > 0 && (f.operation == "pow" || f.operation == "sqrt" || f.operation == "log"))
                add(RepairEdit::clamp_dot);
    // Then the rest, the families with few places and most fixes in the
    // corpus first; those that multiply (every uniform by every other) last.
    for (RepairEdit e : {RepairEdit::normalize_read, RepairEdit::reverse_difference, RepairEdit::swap_reflect_arguments,
                         RepairEdit::negate_reflect_incident, RepairEdit::inverse_transpose_normal, RepairEdit::clamp_dot,
                         RepairEdit::drop_gamma_pow, RepairEdit::alpha_one, RepairEdit::remove_factor,
                         RepairEdit::literal_to_uniform, RepairEdit::add_ambient, RepairEdit::remove_ambient,
                         RepairEdit::add_factor, RepairEdit::swap_uniform})
        add(e);
    for (int k = 0; k <= int(RepairEdit::drop_gamma_pow); ++k) add(RepairEdit(k));
    return order;
}

struct Trial {
    bool compiled = false;
    size_t screen_passing = 0;
    size_t screen_failing_px = 0;
    size_t student_screen_px = 0;  // the student's failing pixels on the screen cases this candidate was rendered on
    bool full = false;      // ran on every applicable case
    size_t passing = 0;     // of them, when full
    ShaderPair pair;
};

class Search {
public:
    Search(const GroupRun& run, const RepairOptions& options) : run_(run), options_(options) {
        seen_.insert(run.group.shaders.vertex.text + '\0' + run.group.shaders.fragment.text);
        o_ = run.options;
        o_.diagnose = false;  // a candidate's verdict is all the search needs
        o_.keep_images = false;
        o_.on_case_judged = nullptr;
        o_.send_shown_images = false;
        o_.progress_fd = -1;
        o_.repeat = 1;
        o_.after_failing_group = nullptr;
        std::vector<size_t> failing;
        for (size_t k = 0; k < run.outcomes.size(); ++k) {
            const Verdict v = run.outcomes[k].verdict;
            if (v == Verdict::not_applicable) continue;
            applicable_.push_back(k);
            if (v == Verdict::passed) ++student_passing_;
            if (v == Verdict::failed) failing.push_back(k);
        }
        // The failing cases that discriminate most: most failing pixels first,
        // then one with another light type or mesh, so that an edit fixing
        // one branch of the shader is not taken for a fix of all of them.
        std::stable_sort(failing.begin(), failing.end(), [&](size_t a, size_t b) {
            return run.outcomes[a].metrics.failing > run.outcomes[b].metrics.failing;
        });
        const auto differs = [&](size_t k) {
            for (size_t s : screen_) {
                const CaseFile& a = *run.group.cases[s];
                const CaseFile& b = *run.group.cases[k];
                if (a.scene.light.type == b.scene.light.type && a.mesh.kind == b.mesh.kind) return false;
            }
            return true;
        };
        // The second, where one fails, has another light type: the screen stops
        // after it, and a shader's light branches are its usual halves.
        if (!failing.empty()) screen_.push_back(failing.front());
        for (size_t k : failing)
            if (screen_.size() == 1 && options.screen_cases > 1 &&
                run.group.cases[k]->scene.light.type != run.group.cases[screen_[0]]->scene.light.type)
                screen_.push_back(k);
        for (size_t k : failing)
            if (screen_.size() < options.screen_cases && differs(k)) screen_.push_back(k);
        for (size_t k : failing)
            if (screen_.size() < options.screen_cases && std::find(screen_.begin(), screen_.end(), k) == screen_.end())
                screen_.push_back(k);
    }

    // Why the search must stop before the next candidate, if it must; `capped`
    // when a time cap (the safety net) says so rather than the work budget.
    std::optional<std::string> out_of_budget(bool& capped) const {
        if (renders_ >= options_.max_renders)
            return fmt::format("it made its budget of {} case renders (--fix-budget)", options_.max_renders);
        capped = true;
        constexpr double kCpuShare = 0.8;  // of the child's CPU limit: the rest is left for writing the result
        if (options_.cpu_limit_s > 0 && process_cpu_now() - run_.cpu_at_start_s > kCpuShare * options_.cpu_limit_s)
            return "the check's CPU time limit (--timeout) was near";
        if (options_.wall_cap_s > 0 && wall_.ms() > 1000.0 * options_.wall_cap_s)
            return fmt::format("it ran for --timeout's {:g} s of wall time", options_.wall_cap_s);
        capped = false;
        return std::nullopt;
    }

    Trial trial(const std::vector<const CandidateEdit*>& edits) {
        Trial t;
        try {
            t.pair = apply_edits(run_.group.shaders, edits);
        } catch (const std::invalid_argument&) {
            return t;
        }
        // Two edits that make the same text (a read wrapped as a read and as an
        // initialiser) are one candidate; the student's own text is none.
        if (!seen_.insert(t.pair.vertex.text + '\0' + t.pair.fragment.text).second) return t;
        std::unique_ptr<ShaderUnderTest> shader;
        try {
            shader = prepare_shader(t.pair, run_.group.binds, run_.group.options);
        } catch (const std::exception&) {
            return t;  // an input it cannot bind: not a repair
        }
        if (shader->rejected() || !shader->binding.cannot_check_reason().empty()) return t;
        t.compiled = true;
        const auto passes = [&](size_t k) {
            ++renders_;
            try {
                return run_case(*shader, *run_.group.cases[k], run_.renderer, o_, &run_.memos[k]);
            } catch (const std::exception&) {
                CaseOutcome o;
                o.verdict = Verdict::error;
                return o;
            }
        };
        // The screen stops at a failing case from its second one on: the first
        // two are of different light types or meshes where the failures allow,
        // so an edit that repairs one branch of the shader (a two-edit fix's
        // half) still shows it improved something, and a candidate costs two
        // renders, not three.
        for (size_t i = 0; i < screen_.size(); ++i) {
            const size_t k = screen_[i];
            const CaseOutcome o = passes(k);
            t.student_screen_px += run_.outcomes[k].metrics.failing;
            if (o.verdict == Verdict::passed) {
                ++t.screen_passing;
                continue;
            }
            t.screen_failing_px += o.verdict == Verdict::failed ? o.metrics.failing : run_.outcomes[k].metrics.failing * 2;
            if (i >= 1) break;
        }
        if (t.screen_passing < screen_.size()) return t;
        t.full = true;
        t.passing = t.screen_passing;
        for (size_t k : applicable_) {
            if (std::find(screen_.begin(), screen_.end(), k) != screen_.end()) continue;
            if (passes(k).verdict == Verdict::passed) ++t.passing;
        }
        return t;
    }

    RepairCandidate describe(const std::vector<const CandidateEdit*>& edits, const Trial& t) const {
        RepairCandidate c;
        for (const CandidateEdit* e : edits) {
            for (const EditPlace& p : places_of(*e, run_.group.shaders, t.pair))
                c.changes.push_back({std::string(repair_edit_name(e->kind)), run_.group.shaders[e->stage].name, p.line,
                                     p.column, p.before, p.after});
        }
        std::sort(c.changes.begin(), c.changes.end(), [](const RepairChange& a, const RepairChange& b) {
            return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
        });
        c.cases_passing = t.passing;
        c.cases_total = applicable_.size();
        c.vertex = t.pair.vertex.text;
        c.fragment = t.pair.fragment.text;
        return c;
    }

    RepairResult run() {
        RepairResult r;
        std::vector<CandidateEdit> candidates = repair_candidates(run_.group.shaders, run_.shader.validation.reflection);
        const std::vector<RepairEdit> order = kind_order(run_.diagnosis, run_.outcomes);
        const auto rank = [&](RepairEdit e) { return std::find(order.begin(), order.end(), e) - order.begin(); };
        std::stable_sort(candidates.begin(), candidates.end(),
                         [&](const auto& a, const auto& b) { return rank(a.kind) < rank(b.kind); });
        r.candidates = candidates.size();
        struct Improved {
            const CandidateEdit* edit;
            size_t screen_passing, screen_failing_px;
        };
        std::vector<Improved> improved;
        const auto consider_closer = [&](const std::vector<const CandidateEdit*>& edits, const Trial& t) {
            if (!t.full || t.passing <= student_passing_) return;
            if (!r.closer || t.passing > r.closer->cases_passing) r.closer = describe(edits, t);
        };
        size_t compiled = 0;
        for (const CandidateEdit& e : candidates) {
            if (const auto why = out_of_budget(r.capped)) {
                r.stopped = *why;
                break;
            }
            if (compiled >= options_.max_compiled) {
                r.stopped = fmt::format("it compiled its most single edits ({})", options_.max_compiled);
                break;
            }
            const Trial t = trial({&e});
            if (!t.compiled) continue;
            ++compiled;
            if (t.full && t.passing == applicable_.size()) {
                r.fix = describe({&e}, t);
                break;
            }
            consider_closer({&e}, t);
            if (t.screen_passing > 0 || 2 * t.screen_failing_px < t.student_screen_px)
                improved.push_back({&e, t.screen_passing, t.screen_failing_px});
        }
        // Two edits, only among single edits that improved something, best first.
        if (!r.fix && r.stopped.empty()) {
            std::stable_sort(improved.begin(), improved.end(), [](const Improved& a, const Improved& b) {
                return a.screen_passing != b.screen_passing ? a.screen_passing > b.screen_passing
                                                            : a.screen_failing_px < b.screen_failing_px;
            });
            if (improved.size() > 8) improved.resize(8);
            size_t pairs = 0;
            for (size_t a = 0; a < improved.size() && !r.fix && r.stopped.empty(); ++a)
                for (size_t b = a + 1; b < improved.size(); ++b) {
                    if (const auto why = out_of_budget(r.capped)) {
                        r.stopped = *why;
                        break;
                    }
                    if (pairs >= options_.max_pairs) break;
                    ++pairs;
                    ++r.candidates;
                    const std::vector<const CandidateEdit*> edits{improved[a].edit, improved[b].edit};
                    const Trial t = trial(edits);
                    if (!t.compiled) continue;
                    ++compiled;
                    if (t.full && t.passing == applicable_.size()) {
                        r.fix = describe(edits, t);
                        break;
                    }
                    consider_closer(edits, t);
                }
        }
        if (r.fix) r.closer.reset();
        r.compiled = compiled;
        r.renders = renders_;
        r.ms = wall_.ms();
        r.cpu_ms = 1000.0 * (process_cpu_now() - cpu_at_start_);
        return r;
    }

private:
    const GroupRun& run_;
    RepairOptions options_;
    RunOptions o_;
    std::vector<size_t> applicable_, screen_;
    size_t student_passing_ = 0, renders_ = 0;
    std::set<std::string> seen_;
    Stopwatch wall_;
    double cpu_at_start_ = process_cpu_now();
};

}  // namespace

std::optional<RepairResult> repair_search(const GroupRun& run, const RepairOptions& options) {
    Search search(run, options);
    return search.run();
}

}  // namespace glint
